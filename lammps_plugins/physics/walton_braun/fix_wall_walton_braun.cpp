#include "fix_wall_walton_braun.h"

#include "atom.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include "contact_kinematics.h"
#include "walton_braun_args.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix ID group wall/walton-braun k_L e mu [kt k_S] plane px py pz nx ny nz [plane ...]
int FixWallWaltonBraun::count_planes(int narg, char **arg)
{
  int n = 0;
  for (int i = 3; i < narg; i++)
    if (strcmp(arg[i], "plane") == 0) n++;
  return n > 0 ? n : 1;    // width must be >= 1; a missing plane is reported below
}

static StoreLayout wall_layout(int narg, char **arg)
{
  StoreLayout layout;
  layout.width = FixWallWaltonBraun::RECORD * FixWallWaltonBraun::count_planes(narg, arg);
  layout.restart_columns = StoreLayout::all_columns(layout.width);
  return layout;
}

FixWallWaltonBraun::FixWallWaltonBraun(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, wall_layout(narg, arg)), force_reduced(false)
{
  const std::string style = "fix wall/walton-braun";
  if (narg < 6)
    error->all(FLERR, "Illegal fix wall/walton-braun command: expected k_L e mu [kt k_S] "
                      "plane px py pz nx ny nz [plane ...]");
  WaltonBraun::Coefficients c = WaltonBraun::read_coefficients(error, style, arg + 3);
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kt") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "{}: kt needs a value", style);
      c.k_shear = PluginArgs::number(error, style + ": kt", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "plane") == 0) {
      if (iarg + 6 >= narg) error->all(FLERR, "{}: plane needs px py pz nx ny nz", style);
      Plane p;
      const char *names[6] = {"px", "py", "pz", "nx", "ny", "nz"};
      for (int k = 0; k < 3; k++) {
        p.point[k] = PluginArgs::number(error, fmt::format("{}: plane {}", style, names[k]), arg[iarg + 1 + k]);
        p.normal[k] = PluginArgs::number(error, fmt::format("{}: plane {}", style, names[3 + k]), arg[iarg + 4 + k]);
      }
      double len = std::sqrt(p.normal[0] * p.normal[0] + p.normal[1] * p.normal[1] +
                             p.normal[2] * p.normal[2]);
      if (!(len > 0)) error->all(FLERR, "{}: plane {} has a zero normal", style, planes.size() + 1);
      for (double &component : p.normal) component /= len;
      planes.push_back(p);
      iarg += 7;
    } else {
      error->all(FLERR, "{}: unknown keyword {} (use kt or plane)", style, arg[iarg]);
    }
  }
  if (planes.empty()) error->all(FLERR, "{}: give at least one plane", style);
  law = WaltonBraun::checked_params(error, style, c);

  vector_flag = 1;
  size_vector = 3 * static_cast<int>(planes.size());
  global_freq = 1;
  extvector = 1;
  local_force.assign(size_vector, 0.0);
  total_force.assign(size_vector, 0.0);
  allocate();
}

int FixWallWaltonBraun::setmask()
{
  return POST_FORCE;
}

void FixWallWaltonBraun::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix wall/walton-braun requires atom style sphere");
}

void FixWallWaltonBraun::setup(int vflag)
{
  post_force(vflag);
}

void FixWallWaltonBraun::post_force(int)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega,
         **torque = atom->torque;
  double *radius = atom->radius;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  double dt = update->dt;
  std::fill(local_force.begin(), local_force.end(), 0.0);
  force_reduced = false;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (std::size_t p = 0; p < planes.size(); p++) {
      double *rec = store[i] + RECORD * p;
      const Plane &pl = planes[p];
      const double *n = pl.normal;
      double d = (x[i][0] - pl.point[0]) * n[0] + (x[i][1] - pl.point[1]) * n[1] +
          (x[i][2] - pl.point[2]) * n[2];
      if (d >= radius[i] || d <= 0.0) {    // no contact (or the centre went through)
        rec[DMAX] = rec[XI] = rec[XI + 1] = rec[XI + 2] = 0.0;
        continue;
      }
      // a resting plane: the contact point's velocity is the ball's own
      double w[3] = {radius[i] * omega[i][0], radius[i] * omega[i][1], radius[i] * omega[i][2]};
      double u[3], ft[3];
      Contact::contact_point_velocity(v[i], w, n, u);
      // setup re-evaluates the step the history holds
      double fn = WaltonBraun::contact_step(law, radius[i] - d, n, u, dt, !update->setupflag, rec[DMAX],
                                            rec + XI, ft);
      double force[3] = {fn * n[0] + ft[0], fn * n[1] + ft[1], fn * n[2] + ft[2]};
      for (int k = 0; k < 3; k++) {
        f[i][k] += force[k];
        local_force[3 * p + k] -= force[k];
      }
      torque[i][0] -= radius[i] * (n[1] * ft[2] - n[2] * ft[1]);
      torque[i][1] -= radius[i] * (n[2] * ft[0] - n[0] * ft[2]);
      torque[i][2] -= radius[i] * (n[0] * ft[1] - n[1] * ft[0]);
    }
  }
}

double FixWallWaltonBraun::compute_vector(int n)
{
  if (!force_reduced) {
    MPI_Allreduce(local_force.data(), total_force.data(), size_vector, MPI_DOUBLE, MPI_SUM, world);
    force_reduced = true;
  }
  return total_force[n];
}
