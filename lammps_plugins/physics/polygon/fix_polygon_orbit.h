/* fix polygon/orbit: the angle of polygon particles that a fix move carries
 * round a centre as one rigid ring (the drum of study 002, turned by
 * decks/include/drum_stage.in): theta = atan2(y - cy, x - cx) on every step,
 * from the positions the move gave, so the outlines turn exactly with the
 * ring. The particles' outlines are given in the frame of that polar angle
 * (fix polygon/shape's `theta`). See doc/pair_polygon_area.rst.
 *
 *   fix ID group polygon/orbit cx cy
 */

#ifndef GRANULAR_AVALANCHES_FIX_POLYGON_ORBIT_H
#define GRANULAR_AVALANCHES_FIX_POLYGON_ORBIT_H

#include "fix.h"

namespace LAMMPS_NS {

class FixPolygonOrbit : public Fix {
 public:
  FixPolygonOrbit(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void post_integrate() override;

 private:
  double cx, cy;
  class FixPolygonShape *shape;
  void turn();
};

}    // namespace LAMMPS_NS

#endif
