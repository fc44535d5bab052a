/* Registers fix wall/reach. */

#include "fix_wall_reach.h"
#include "lammps_version.h"
#include "plugin_api.h"

using namespace LAMMPS_NS;

static Fix *wall_reach_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallReach(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "fix";
  plugin.name = "wall/reach";
  plugin.info = "groups of the atoms within reach of fixed walls, rebuilt with the neighbour lists " GRANULAR_AVALANCHES_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_reach_creator;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}
