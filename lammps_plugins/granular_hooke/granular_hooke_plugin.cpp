/* Registers pair_style granular/hooke with LAMMPS. */

#include "plugin_api.h"
#include "lammps_version.h"
#include "pair_granular_hooke.h"

using namespace LAMMPS_NS;

static Pair *pair_creator(LAMMPS *lmp)
{
  return new PairGranularHooke(lmp);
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
}
