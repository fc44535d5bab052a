/* Registers fix rotne/prager with the LAMMPS plugin loader. */

#include "plugin_api.h"
#include "fix_rotne_prager.h"
#include "lammps_version.h"

using namespace LAMMPS_NS;

static Fix *rotne_prager_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixRotnePrager(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = "fix";
  plugin.name = "rotne/prager";
  plugin.info = "overdamped Rotne-Prager-Yamakawa dynamics (study 000) " GRANULAR_AVALANCHES_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &rotne_prager_creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
}
