#include "fix_wall_walton_braun.h"

#include "atom.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>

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

FixWallWaltonBraun::FixWallWaltonBraun(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, RECORD * count_planes(narg, arg)), force_reduced(false)
{
  if (narg < 6)
    error->all(FLERR, "Illegal fix wall/walton-braun command: expected k_L e mu [kt k_S] "
                      "plane px py pz nx ny nz [plane ...]");
  double k_load = utils::numeric(FLERR, arg[3], false, lmp);
  double e = utils::numeric(FLERR, arg[4], false, lmp);
  double mu = utils::numeric(FLERR, arg[5], false, lmp);
  double k_shear = k_load;
  int iarg = 6;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "kt") == 0) {
      if (iarg + 1 >= narg) error->all(FLERR, "fix wall/walton-braun: kt needs a value");
      k_shear = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "plane") == 0) {
      if (iarg + 6 >= narg)
        error->all(FLERR, "fix wall/walton-braun: plane needs px py pz nx ny nz");
      Plane p;
      for (int k = 0; k < 3; k++) {
        p.point[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
        p.normal[k] = utils::numeric(FLERR, arg[iarg + 4 + k], false, lmp);
      }
      double len = std::sqrt(p.normal[0] * p.normal[0] + p.normal[1] * p.normal[1] +
                             p.normal[2] * p.normal[2]);
      if (!(len > 0)) error->all(FLERR, "fix wall/walton-braun: plane {} has a zero normal",
                                 planes.size() + 1);
      for (double &c : p.normal) c /= len;
      planes.push_back(p);
      iarg += 7;
    } else {
      error->all(FLERR, "fix wall/walton-braun: unknown keyword {} (use kt or plane)", arg[iarg]);
    }
  }
  if (planes.empty()) error->all(FLERR, "fix wall/walton-braun: give at least one plane");
  if (k_load <= 0) error->all(FLERR, "fix wall/walton-braun: k_L must be > 0, got {}", k_load);
  if (e <= 0 || e > 1) error->all(FLERR, "fix wall/walton-braun: e must be in (0, 1], got {}", e);
  if (mu < 0) error->all(FLERR, "fix wall/walton-braun: mu must be >= 0, got {}", mu);
  if (k_shear <= 0) error->all(FLERR, "fix wall/walton-braun: kt must be > 0, got {}", k_shear);
  law = WaltonBraun::make_params(k_load, e, k_shear, mu);

  vector_flag = 1;
  size_vector = 3 * static_cast<int>(planes.size());
  global_freq = 1;
  extvector = 1;
  local_force.assign(size_vector, 0.0);
  total_force.assign(size_vector, 0.0);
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
      double fn = WaltonBraun::normal_force(law, radius[i] - d, rec[DMAX]);
      double w[3] = {radius[i] * omega[i][0], radius[i] * omega[i][1], radius[i] * omega[i][2]};
      double vr[3] = {v[i][0] - (w[1] * n[2] - w[2] * n[1]), v[i][1] - (w[2] * n[0] - w[0] * n[2]),
                      v[i][2] - (w[0] * n[1] - w[1] * n[0])};
      double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
      double *xi = rec + XI;
      if (!update->setupflag) {    // setup re-evaluates the step the history holds
        WaltonBraun::rotate_into_plane(xi, n);
        for (int k = 0; k < 3; k++) xi[k] += (vr[k] - vn * n[k]) * dt;
      }
      double ft[3];
      WaltonBraun::tangential_force(law, fn, xi, ft);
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
