/* Registers fix wall/reach with LAMMPS. */

#include "fix_wall_reach.h"
#include "plugin_api.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  granular_avalanches::register_style<LAMMPS_NS::FixWallReach>(
      regfunc, lmp, handle, "wall/reach",
      "groups of the atoms within reach of fixed walls, rebuilt with the neighbour lists "
      GRANULAR_AVALANCHES_VERSION);
}
