/* The Chiou/Pudasaini chute bed of study 001 (seeds/001_86bcd73ff6da0025.txt,
 * section 3.2) as one smooth curve in the x-z plane: an incline at angle theta
 * from the top corner (x0, z0), length L1; a circular transition of arc
 * length LA tangent to it (radius R = LA / theta); a horizontal run-out from
 * the lower tangent point on, without end. The incline also continues above
 * the top corner without end (a back wall closes the chute there).
 *
 * The region above the curve is convex and the curve is C1, so every point
 * has one nearest bed point, found by which piece's normal fan holds it:
 * upstream of the normal through the upper tangent point P1: the incline;
 * downstream of the vertical through the arc's axis C: the run-out; in
 * between (a wedge below C, apex C): the arc.
 * No LAMMPS types: tests/plugins/regions run it natively. */

#ifndef GRANULAR_AVALANCHES_CHUTE_BED_PROFILE_H
#define GRANULAR_AVALANCHES_CHUTE_BED_PROFILE_H

#include <cmath>

namespace ChuteBed {

enum Piece { INCLINE = 0, ARC = 1, RUNOUT = 2 };

struct Nearest {
  double distance;    // signed: > 0 above the bed (inside the flow domain)
  double nx, nz;      // unit normal of the bed at the nearest point, pointing up (into the domain)
  int piece;
};

struct Profile {
  double sin_t = 0, cos_t = 1;    // incline: down-slope d = (cos, -sin), bed normal n = (sin, cos)
  double p1x, p1z;        // upper tangent point (end of the incline)
  double radius;          // arc radius R = LA / theta
  double cx, cz;          // the arc's axis, C = P1 + R n
  double z_runout;        // the run-out's height, cz - R

  Profile() = default;
  // theta in radians, 0 < theta < pi/2; L1 >= 0; LA > 0
  Profile(double x0, double z0, double theta, double L1, double LA)
  {
    sin_t = std::sin(theta);
    cos_t = std::cos(theta);
    p1x = x0 + L1 * cos_t;
    p1z = z0 - L1 * sin_t;
    radius = LA / theta;
    cx = p1x + radius * sin_t;
    cz = p1z + radius * cos_t;
    z_runout = cz - radius;
  }

  Nearest nearest(double px, double pz) const
  {
    const double ex = px - p1x, ez = pz - p1z;
    if (ex * cos_t - ez * sin_t <= 0.0) return {ex * sin_t + ez * cos_t, sin_t, cos_t, INCLINE};
    if (px >= cx) return {pz - z_runout, 0.0, 1.0, RUNOUT};
    // between the fans: the wedge below C (it holds no point above C)
    const double ax = px - cx, az = pz - cz;
    const double r = std::sqrt(ax * ax + az * az);
    return {radius - r, -ax / r, -az / r, ARC};
  }
};

}    // namespace ChuteBed

#endif
