/* Registers fix rotation/retard with the LAMMPS plugin loader. */

#include "plugin_api.h"
#include "fix_rotation_retard.h"
#include "lammps_version.h"

using namespace LAMMPS_NS;

static Fix *rotation_retard_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRotationRetard(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "fix";
  plugin.name = "rotation/retard";
  plugin.info = "contact-count rotation retarder (study 001, eqs. 2-3) " GRANULAR_AVALANCHES_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &rotation_retard_creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
}
