/* Registers fix rotne/prager with LAMMPS. */

#include "fix_rotne_prager.h"
#include "plugin_api.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  granular_avalanches::register_style<LAMMPS_NS::FixRotnePrager>(
      regfunc, lmp, handle, "rotne/prager",
      "overdamped Rotne-Prager-Yamakawa dynamics (study 000) " GRANULAR_AVALANCHES_VERSION);
}
