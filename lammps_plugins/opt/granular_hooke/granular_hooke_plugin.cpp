/* Registers pair_style granular/hooke and fix wall/gran/hooke with LAMMPS. */

#include "fix_wall_gran_hooke.h"
#include "pair_granular_hooke.h"
#include "plugin_api.h"

using granular_avalanches::register_style;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_style<LAMMPS_NS::PairGranularHooke>(
      regfunc, lmp, handle, "granular/hooke",
      "pair granular's hooke + linear_history model, inlined " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixWallGranHooke>(
      regfunc, lmp, handle, "wall/gran/hooke",
      "fix wall/gran(/region)'s planes and regions for the same model, inlined " GRANULAR_AVALANCHES_VERSION);
}
