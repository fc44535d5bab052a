/* Registers compute wall/gran/force with LAMMPS. */

#include "compute_wall_gran_force.h"
#include "plugin_api.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  granular_avalanches::register_style<LAMMPS_NS::ComputeWallGranForce>(
      regfunc, lmp, handle, "wall/gran/force",
      "force of the balls on granular walls, one pass per wall " GRANULAR_AVALANCHES_VERSION);
}
