/* Registers compute wall/gran/force. */

#include "compute_wall_gran_force.h"
#include "lammps_version.h"
#include "plugin_api.h"

using namespace LAMMPS_NS;

static Compute *wall_gran_force_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeWallGranForce(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "compute";
  plugin.name = "wall/gran/force";
  plugin.info = "force of the balls on granular walls, one pass per wall " GRANULAR_AVALANCHES_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_gran_force_creator;
  plugin.handle = handle;
  (*reg)(&plugin, lmp);
}
