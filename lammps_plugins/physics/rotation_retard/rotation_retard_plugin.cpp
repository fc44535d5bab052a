/* Registers fix rotation/retard with LAMMPS. */

#include "fix_rotation_retard.h"
#include "plugin_api.h"

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  granular_avalanches::register_style<LAMMPS_NS::FixRotationRetard>(
      regfunc, lmp, handle, "rotation/retard",
      "contact-count rotation retarder (study 001, eqs. 2-3) " GRANULAR_AVALANCHES_VERSION);
}
