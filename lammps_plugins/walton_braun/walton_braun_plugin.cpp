/* Registers pair_style gran/walton-braun, fix wall/walton-braun and the
 * pair style's history store (fix walton-braun/history) with LAMMPS. */

#include "plugin_api.h"
#include "fix_peratom_store.h"
#include "fix_wall_walton_braun.h"
#include "lammps_version.h"
#include "pair_gran_walton_braun.h"

using namespace LAMMPS_NS;

static Pair *pair_creator(LAMMPS *lmp)
{
  return new PairGranWaltonBraun(lmp);
}

static Fix *wall_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallWaltonBraun(lmp, argc, argv);
}

static Fix *history_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixPerAtomStore(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "gran/walton-braun";
  plugin.info = "Walton-Braun hysteretic contact (study 003) " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator;
  (*reg)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "wall/walton-braun";
  plugin.info = "flat walls with the Walton-Braun contact " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_creator;
  (*reg)(&plugin, lmp);

  plugin.name = "walton-braun/history";
  plugin.info = "per-contact history of pair gran/walton-braun (internal) " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v2 = (lammpsplugin_factory2 *) &history_creator;
  (*reg)(&plugin, lmp);
}
