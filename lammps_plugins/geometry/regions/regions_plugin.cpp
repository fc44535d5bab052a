/* Registers the static regions region chute/bed and region block/rotated. */

#include "plugin_api.h"
#include "region_block_rotated.h"
#include "region_chute_bed.h"

using granular_avalanches::register_style;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_style<LAMMPS_NS::RegChuteBed>(
      regfunc, lmp, handle, "chute/bed",
      "study-001 chute bed: incline, arc, run-out as one region " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::RegBlockRotated>(
      regfunc, lmp, handle, "block/rotated",
      "block turned once about an axis (static region rotate) " GRANULAR_AVALANCHES_VERSION);
}
