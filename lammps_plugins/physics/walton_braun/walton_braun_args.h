/* The Walton-Braun law's parameters as the pair style and the wall fix both
 * read them (k_L e mu, then kt k_S), with one set of checks and messages. */

#ifndef GRANULAR_AVALANCHES_WALTON_BRAUN_ARGS_H
#define GRANULAR_AVALANCHES_WALTON_BRAUN_ARGS_H

#include "plugin_args.h"
#include "walton_braun_law.h"

#include <string>

namespace WaltonBraun {

struct Coefficients {
  double k_load, restitution, k_shear, mu;
};

// k_L e mu from arg[0..2]; k_S defaults to k_L (set it with kt afterwards).
inline Coefficients read_coefficients(LAMMPS_NS::Error *error, const std::string &style, char **arg)
{
  Coefficients c;
  c.k_load = PluginArgs::number(error, style + ": k_L", arg[0]);
  c.restitution = PluginArgs::number(error, style + ": e", arg[1]);
  c.mu = PluginArgs::number(error, style + ": mu", arg[2]);
  c.k_shear = c.k_load;
  return c;
}

inline Params checked_params(LAMMPS_NS::Error *error, const std::string &style, const Coefficients &c)
{
  if (!(c.k_load > 0)) error->all(FLERR, "{}: k_L must be > 0, got {}", style, c.k_load);
  if (!(c.restitution > 0 && c.restitution <= 1))
    error->all(FLERR, "{}: e must be in (0, 1], got {}", style, c.restitution);
  if (!(c.mu >= 0)) error->all(FLERR, "{}: mu must be >= 0, got {}", style, c.mu);
  if (!(c.k_shear > 0)) error->all(FLERR, "{}: kt must be > 0, got {}", style, c.k_shear);
  return make_params(c.k_load, c.restitution, c.k_shear, c.mu);
}

}    // namespace WaltonBraun

#endif
