/* Registers the /opt twins of stock GRANULAR styles with LAMMPS: pair_style
 * granular/opt, fix wall/gran/opt and fix wall/gran/region/opt. `suffix opt`
 * (or lmp -sf opt) makes LAMMPS pick them for the stock names. */

#include "fix_wall_gran_opt.h"
#include "pair_granular_opt.h"
#include "plugin_api.h"

using granular_avalanches::register_style;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_style<LAMMPS_NS::PairGranularOpt>(
      regfunc, lmp, handle, "granular/opt",
      "pair granular's hooke + linear_history model, inlined " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixWallGranOpt>(
      regfunc, lmp, handle, "wall/gran/opt",
      "fix wall/gran's plane walls for the same model, inlined " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixWallGranOpt>(
      regfunc, lmp, handle, "wall/gran/region/opt",
      "fix wall/gran/region's fixed region walls for the same model, inlined " GRANULAR_AVALANCHES_VERSION);
}
