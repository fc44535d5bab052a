/* Registers the static regions region chute/bed and region block/rotated. */

#include "lammps_version.h"
#include "plugin_api.h"
#include "region_block_rotated.h"
#include "region_chute_bed.h"

using namespace LAMMPS_NS;

static Region *chute_bed_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new RegChuteBed(lmp, argc, argv);
}

static Region *block_rotated_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new RegBlockRotated(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.handle = handle;
  plugin.style = "region";

  plugin.name = "chute/bed";
  plugin.info = "study-001 chute bed: incline, arc, run-out as one region " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v2 = (lammpsplugin_factory2 *) &chute_bed_creator;
  (*reg)(&plugin, lmp);

  plugin.name = "block/rotated";
  plugin.info = "block turned once about an axis (static region rotate) " GRANULAR_AVALANCHES_VERSION;
  plugin.creator.v2 = (lammpsplugin_factory2 *) &block_rotated_creator;
  (*reg)(&plugin, lmp);
}
