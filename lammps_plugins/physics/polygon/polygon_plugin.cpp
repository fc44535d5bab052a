/* Registers study 002's polygonal DEM with LAMMPS: pair_style polygon/area,
 * fix polygon/shape, fix nve/polygon, fix polygon/orbit and the pair style's history store
 * (fix polygon/area/history). */

#include "fix_nve_polygon.h"
#include "fix_polygon_orbit.h"
#include "fix_peratom_store.h"
#include "fix_polygon_shape.h"
#include "pair_polygon_area.h"
#include "plugin_api.h"

using granular_avalanches::register_style;

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  register_style<LAMMPS_NS::PairPolygonArea>(regfunc, lmp, handle, "polygon/area",
                                             "polygon overlap-area contact (study 002) " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixPolygonShape>(regfunc, lmp, handle, "polygon/shape",
                                             "rigid polygon outlines per atom (study 002) " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixNVEPolygon>(regfunc, lmp, handle, "nve/polygon",
                                           "2-d rigid polygon integrator (study 002) " GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixPolygonOrbit>(regfunc, lmp, handle, "polygon/orbit",
                                             "polygon particles turned with a moving ring (study 002's drum) "
                                             GRANULAR_AVALANCHES_VERSION);
  register_style<LAMMPS_NS::FixPerAtomStore>(
      regfunc, lmp, handle, "polygon/area/history",
      "per-contact history of pair polygon/area (internal) " GRANULAR_AVALANCHES_VERSION);
}
