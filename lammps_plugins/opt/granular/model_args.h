/* The contact model's arguments, shared by pair_coeff of pair granular/opt
 * and fix wall/gran/opt: pair granular's and fix wall/gran's own syntax
 * for the subset contact_law.h computes,
 *
 *   hooke kn e  damping coeff_restitution|mass_velocity
 *               tangential linear_history kt xt mu
 *
 * (damping and tangential in either order, both required), with errors that
 * name the style and the keyword. */

#ifndef GRANULAR_AVALANCHES_MODEL_ARGS_H
#define GRANULAR_AVALANCHES_MODEL_ARGS_H

#include "contact_law.h"
#include "plugin_args.h"

#include "error.h"

#include <cstring>
#include <string>

namespace HookeArgs {

// The numbers as written (restart files keep these), in this order.
enum { KN, E_OR_GAMMA, KT, XT, MU, NGIVEN };

struct Model {
  double numbers[NGIVEN];
  int damping = -1;
  int next = 0;    // the first argument after the model
};

// arg[first] is "hooke" (the caller checks); the model's keywords follow.
// A word that is neither damping nor tangential ends the model where
// `more_follow` (a fix's wall arguments come next), and is an error otherwise.
inline Model parse(LAMMPS_NS::Error *error, const std::string &what, int narg, char **arg, int first,
                   bool more_follow)
{
  Model m;
  m.numbers[KN] = PluginArgs::number(error, what + ": hooke kn", arg[first + 1]);
  m.numbers[E_OR_GAMMA] = PluginArgs::number(error, what + ": hooke damping coefficient", arg[first + 2]);
  bool tangential = false;
  int iarg = first + 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damping") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: damping needs a model", what);
      if (m.damping >= 0) error->all(FLERR, "{}: damping given twice", what);
      if (strcmp(arg[iarg + 1], "coeff_restitution") == 0)
        m.damping = HookeContact::COEFF_RESTITUTION;
      else if (strcmp(arg[iarg + 1], "mass_velocity") == 0)
        m.damping = HookeContact::MASS_VELOCITY;
      else
        error->all(FLERR, "{}: damping must be coeff_restitution or mass_velocity, got '{}' (the "
                   "stock style has the others: `suffix off` or -var accel off)", what, arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "tangential") == 0) {
      if (tangential) error->all(FLERR, "{}: tangential given twice", what);
      if (iarg + 4 >= narg || strcmp(arg[iarg + 1], "linear_history") != 0)
        error->all(FLERR, "{}: tangential must be linear_history kt xt mu (the stock style has "
                   "the others: `suffix off` or -var accel off)", what);
      m.numbers[KT] = PluginArgs::number(error, what + ": linear_history kt", arg[iarg + 2]);
      m.numbers[XT] = PluginArgs::number(error, what + ": linear_history xt", arg[iarg + 3]);
      m.numbers[MU] = PluginArgs::number(error, what + ": linear_history mu", arg[iarg + 4]);
      tangential = true;
      iarg += 5;
    } else if (more_follow) {
      break;
    } else {
      error->all(FLERR, "{}: keyword '{}' is not supported (only damping and tangential; the "
                 "stock style has rolling, twisting, heat, cutoffs and limit_damping: "
                 "`suffix off` or -var accel off)",
                 what, arg[iarg]);
    }
  }
  m.next = iarg;
  if (m.damping < 0)
    error->all(FLERR, "{}: damping coeff_restitution or damping mass_velocity is required (pair "
               "granular's default, viscoelastic, is not supported)", what);
  if (!tangential) error->all(FLERR, "{}: tangential linear_history kt xt mu is required", what);
  if (m.numbers[KN] < 0.0) error->all(FLERR, "{}: hooke kn must be >= 0, got {}", what, arg[first + 1]);
  if (m.damping == HookeContact::COEFF_RESTITUTION &&
      !(m.numbers[E_OR_GAMMA] > 0.0 && m.numbers[E_OR_GAMMA] <= 1.0))
    error->all(FLERR, "{}: the coefficient of restitution must be in (0, 1], got {}", what,
               arg[first + 2]);
  if (m.numbers[E_OR_GAMMA] < 0.0)
    error->all(FLERR, "{}: hooke damping coefficient must be >= 0, got {}", what, arg[first + 2]);
  if (m.numbers[KT] <= 0.0) error->all(FLERR, "{}: linear_history kt must be > 0", what);
  if (m.numbers[XT] < 0.0 || m.numbers[MU] < 0.0)
    error->all(FLERR, "{}: linear_history xt and mu must be >= 0", what);
  return m;
}

// The law's coefficients from the numbers as written.
inline HookeContact::Coeffs coeffs(const double *numbers, int damping)
{
  HookeContact::Coeffs c;
  c.kn = numbers[KN];
  c.damping = damping;
  c.damp = damping == HookeContact::COEFF_RESTITUTION
      ? HookeContact::restitution_damping(numbers[E_OR_GAMMA])
      : numbers[E_OR_GAMMA];
  c.kt = numbers[KT];
  c.xt = numbers[XT];
  c.mu = numbers[MU];
  return c;
}

}    // namespace HookeArgs

#endif
