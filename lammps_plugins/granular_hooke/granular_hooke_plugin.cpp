/* Registers pair_style granular/hooke and fix wall/gran/hooke with LAMMPS. */

#include "plugin_api.h"
#include "lammps_version.h"
#include "fix_wall_gran_hooke.h"
#include "pair_granular_hooke.h"

using namespace LAMMPS_NS;

static Pair *pair_creator(LAMMPS *lmp)
{
  return new PairGranularHooke(lmp);
}

static Fix *wall_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallGranHooke(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.handle = handle;
  plugin.style = "pair";
  plugin.name = "granular/hooke";
  plugin.info = "pair granular's hooke + linear_history model, inlined " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator;
  (*reg)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/gran/hooke";
  plugin.info = "fix wall/gran(/region)'s planes and regions for the same model, inlined " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v1 = nullptr;
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_creator;
  (*reg)(&plugin, lmp);
}
