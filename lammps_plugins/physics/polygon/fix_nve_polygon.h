/* fix nve/polygon: velocity Verlet for the rigid polygon particles of
 * fix polygon/shape, in 2-d: the centre of mass as fix nve does it, and the
 * spin omega_z with the particle's own moment of inertia (not a disc's), its
 * angle theta turned by omega_z dt. See doc/pair_polygon_area.rst.
 *
 *   fix ID group nve/polygon
 */

#ifndef GRANULAR_AVALANCHES_FIX_NVE_POLYGON_H
#define GRANULAR_AVALANCHES_FIX_NVE_POLYGON_H

#include "fix.h"

namespace LAMMPS_NS {

class FixNVEPolygon : public Fix {
 public:
  FixNVEPolygon(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;

 private:
  double dtv, dtf;
  class FixPolygonShape *shape;
  void kick(int);
};

}    // namespace LAMMPS_NS

#endif
