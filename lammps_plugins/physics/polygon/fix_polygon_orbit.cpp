#include "fix_polygon_orbit.h"

#include "atom.h"
#include "error.h"
#include "fix_polygon_shape.h"
#include "modify.h"

#include "plugin_args.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace FixConst;

FixPolygonOrbit::FixPolygonOrbit(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), cx(0.0), cy(0.0), shape(nullptr)
{
  if (narg != 5) error->all(FLERR, "Illegal fix polygon/orbit command: expected ID group polygon/orbit cx cy");
  cx = PluginArgs::number(error, "Fix polygon/orbit: cx", arg[3]);
  cy = PluginArgs::number(error, "Fix polygon/orbit: cy", arg[4]);
}

int FixPolygonOrbit::setmask()
{
  return POST_INTEGRATE | PRE_FORCE;
}

void FixPolygonOrbit::init()
{
  shape = FixPolygonShape::find(modify, error, "Fix polygon/orbit");
}

void FixPolygonOrbit::setup_pre_force(int)
{
  turn();
}

void FixPolygonOrbit::post_integrate()
{
  turn();
}

void FixPolygonOrbit::turn()
{
  double **x = atom->x;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) shape->theta(i) = std::atan2(x[i][1] - cy, x[i][0] - cx);
}
