#include "fix_nve_polygon.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_polygon_shape.h"
#include "force.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixNVEPolygon::FixNVEPolygon(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), shape(nullptr)
{
  if (narg != 3) error->all(FLERR, "Illegal fix nve/polygon command: expected ID group nve/polygon");
  time_integrate = 1;
}

int FixNVEPolygon::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixNVEPolygon::init()
{
  if (domain->dimension != 2) error->all(FLERR, "Fix nve/polygon needs a 2-d simulation (dimension 2)");
  shape = FixPolygonShape::find(modify, error, "Fix nve/polygon");
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// half a step of velocity Verlet's kick: v and omega_z by dt/2 of force and torque
void FixNVEPolygon::kick(int i)
{
  double **v = atom->v, **f = atom->f;
  const double dtfm = dtf / atom->rmass[i];
  v[i][0] += dtfm * f[i][0];
  v[i][1] += dtfm * f[i][1];
  atom->omega[i][2] += dtf * atom->torque[i][2] / shape->inertia(i);
}

void FixNVEPolygon::initial_integrate(int)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    kick(i);
    x[i][0] += dtv * v[i][0];
    x[i][1] += dtv * v[i][1];
    shape->theta(i) += dtv * omega[i][2];
  }
}

void FixNVEPolygon::final_integrate()
{
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) kick(i);
}
