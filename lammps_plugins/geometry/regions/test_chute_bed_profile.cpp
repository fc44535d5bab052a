// Stand-alone checks of chute_bed_profile.h: the nearest bed point of study
// 001's chute (section 3.2) against closed forms, on common/native_test.h.

#include "chute_bed_profile.h"
#include "native_test.h"

#include <cmath>

using ChuteBed::Nearest;
using ChuteBed::Profile;
using NativeTest::check;
using NativeTest::close;

int main()
{
  // the deck's chute at 40 deg: top corner (0, ztop), L1 1.56 m, LA 0.37 m
  const double th = 40.0 * M_PI / 180.0, L1 = 1.56, LA = 0.37;
  const double R = LA / th, z1 = R * (1 - std::cos(th)), ztop = z1 + L1 * std::sin(th);
  const double x1 = L1 * std::cos(th), x2 = x1 + R * std::sin(th);
  const Profile bed(0.0, ztop, th, L1, LA);
  check(close(bed.radius, R, 1e-15), "arc radius LA / theta");
  check(close(bed.z_runout, 0.0, 0.0, 1e-14), "run-out at z = 0 for the deck's top corner");
  check(close(bed.cx, x2, 1e-15), "arc axis above the lower tangent point");

  // a point 3 mm above the incline's middle, along its normal
  const double s = 0.8, h = 0.003;
  Nearest a = bed.nearest(s * std::cos(th) + h * std::sin(th), ztop - s * std::sin(th) + h * std::cos(th));
  check(a.piece == ChuteBed::INCLINE && close(a.distance, h, 1e-12), "incline: distance along the normal");
  check(close(a.nx, std::sin(th), 1e-15) && close(a.nz, std::cos(th), 1e-15), "incline: normal (sin, cos)");

  // 3 mm above the arc at half its angle: distance R - |p - C|, normal towards the axis
  const double psi = -th / 2;    // angle from straight down, upstream negative
  Nearest b = bed.nearest(x2 + (R - h) * std::sin(psi), R - (R - h) * std::cos(psi));
  check(b.piece == ChuteBed::ARC && close(b.distance, h, 1e-9), "arc: distance R - |p - C|");
  check(close(b.nx, -std::sin(psi), 1e-12) && close(b.nz, std::cos(psi), 1e-12), "arc: normal towards the axis");

  // below the run-out (a ball on the wrong side): negative distance
  Nearest c = bed.nearest(x2 + 1.0, -0.002);
  check(c.piece == ChuteBed::RUNOUT && close(c.distance, -0.002, 1e-15), "run-out: below gives -distance");

  // C1 at both tangent points: the distance is continuous across each fan's edge
  const double eps = 1e-9;
  Nearest up = bed.nearest(x1 + h * std::sin(th) - eps * std::cos(th), z1 + h * std::cos(th) + eps * std::sin(th));
  Nearest dn = bed.nearest(x1 + h * std::sin(th) + eps * std::cos(th), z1 + h * std::cos(th) - eps * std::sin(th));
  check(up.piece == ChuteBed::INCLINE && dn.piece == ChuteBed::ARC && close(up.distance, dn.distance, 0.0, 1e-12),
        "upper tangent point: incline and arc meet with one distance");
  Nearest before = bed.nearest(x2 - eps, h), after = bed.nearest(x2 + eps, h);
  check(before.piece == ChuteBed::ARC && after.piece == ChuteBed::RUNOUT &&
            close(before.distance, after.distance, 0.0, 1e-12) && close(before.nz, 1.0, 1e-9),
        "lower tangent point: arc and run-out meet with one distance and normal");

  // the arc's wedge ends at its axis: a point just above C belongs to a plane piece
  Nearest above = bed.nearest(x2 - 1e-6, R + 1e-6);
  check(above.piece != ChuteBed::ARC, "above the arc's axis: no arc contact");

  // the upper incline continues above the top corner
  Nearest top = bed.nearest(-0.5 * std::cos(th) + h * std::sin(th), ztop + 0.5 * std::sin(th) + h * std::cos(th));
  check(top.piece == ChuteBed::INCLINE && close(top.distance, h, 1e-12), "incline continues above the top corner");
  return NativeTest::finish();
}
