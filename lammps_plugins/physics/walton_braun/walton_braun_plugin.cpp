/* Registers pair_style gran/walton-braun, fix wall/walton-braun and the
 * pair style's history store (fix walton-braun/history) with LAMMPS. */

#include "fix_peratom_store.h"
#include "fix_wall_walton_braun.h"
#include "pair_gran_walton_braun.h"
#include "plugin_api.h"

using granular_avalanches::register_style;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_style<LAMMPS_NS::PairGranWaltonBraun>(
      regfunc, lmp, handle, "gran/walton-braun",
      "Walton-Braun hysteretic contact (study 003) " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixWallWaltonBraun>(regfunc, lmp, handle, "wall/walton-braun",
                                                "flat walls with the Walton-Braun contact " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixPerAtomStore>(
      regfunc, lmp, handle, "walton-braun/history",
      "per-contact history of pair gran/walton-braun (internal) " GRANULAR_AVALANCHES_VERSION);
}
