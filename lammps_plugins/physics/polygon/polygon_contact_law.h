/* Study 002's contact between two convex polygon parts of different particles
 * (seeds/002_*.txt, section 2.1, eqs. 1-2, Table 1), free of LAMMPS so that
 * it can be tested alone. Geometry: polygon_overlap.h.
 *
 * Normal. A is the overlap's area, P its centroid, S1 and S2 the crossings
 * of the outlines; t = (S2 - S1)/|S2 - S1| and n is t turned by 90 degrees,
 * the sign chosen so that n points from part 1's centroid towards part 2's.
 * r_k = P - X_k from each particle's centre of mass, and the characteristic
 * length l = 4 |r1| |r2| / (|r1| + |r2|).
 *   F_el   = Y A / l                                     (eq. 1)
 *   F_diss = gamma sqrt(m Y) (dA/dt) / l                  (eq. 2)
 * with m the reduced mass. The seed prints A/l in eq. 2; the linear
 * oscillator it cites damps the rate of the deformation, so dA/dt is read.
 * For rigid outlines dA/dt is exact from the kinematics: the overlap gains
 * area across its chord S1 S2 at the relative normal speed there, and the
 * velocity of a rigid body is affine in position, so
 *   dA/dt = |S2 - S1| (v_1(M) - v_2(M)) . n,   M the chord's midpoint,
 * with no history and no start-up spike. F_n = max(0, F_el + F_diss): the
 * cutoff the seed asks for, so the normal force is never attractive.
 *
 * Tangential. The seed uses a DAE formulation of static friction (its
 * ref. [13]); this is the stand-in issue 36 allows: a spring on the
 * accumulated tangential slip xi at P with a dashpot on the slip speed v_t,
 * F_t = -k_t xi - c_t v_t, capped by Coulomb, |F_t| <= mu F_n, xi held at
 * the cap while sliding. k_t follows the contact's normal stiffness,
 * dF_el/d(overlap depth) = Y |S2 - S1| / l: k_t = kt_ratio Y |S2 - S1| / l.
 * kt_ratio 1/3 makes the tangential oscillation of a disc contact as fast
 * as the normal one (k_t / k_n = I / (I + m r^2) with I = m r^2 / 2), so
 * the time step bound of the normal spring covers it. The dashpot has the
 * normal one's damping ratio, c_t = gamma sqrt(m k_t): an undamped spring
 * would leave a resting particle rocking for ever on its contacts (the DAE
 * friction of the seed has no such spring). Both are parameters.
 *
 * 2-D: z is out of the plane, omega is the z spin, torques are z scalars.
 * The force returned acts on particle 2 at P; particle 1 gets its negative.
 */

#ifndef GRANULAR_AVALANCHES_POLYGON_CONTACT_LAW_H
#define GRANULAR_AVALANCHES_POLYGON_CONTACT_LAW_H

#include "polygon_overlap.h"

#include <cmath>

namespace PolygonContact {

struct Params {
  double youngs;      // Y, the 2-D Young's modulus [N/m] (Table 1: 1e9)
  double gamma;       // damping constant of eq. 2
  double mu;          // Coulomb friction (Table 1: 0.5)
  double kt_ratio;    // tangential spring / normal stiffness (1/3, above)
  ClipOrder clip = ClipOrder::ordered;    // the overlap's clipping order (polygon_overlap.h)
};

struct Body {
  Vec2 com;           // the particle's centre of mass
  Vec2 velocity;
  double omega;       // spin about z
};

struct ContactForce {
  bool touching = false;
  Vec2 force{0.0, 0.0};    // on particle 2, at `point`
  Vec2 point{0.0, 0.0};    // P, the overlap's centroid
  Vec2 normal{0.0, 0.0};
  double area = 0.0, area_rate = 0.0, length = 0.0, chord = 0.0;
  double f_normal = 0.0, f_tangential = 0.0;
  double torque1 = 0.0, torque2 = 0.0;    // z torques about each particle's centre of mass
};

// velocity of a rigid body's material point at x
inline Vec2 velocity_at(const Body &b, Vec2 x)
{
  const Vec2 r = x - b.com;
  return {b.velocity.x - b.omega * r.y, b.velocity.y + b.omega * r.x};
}

// The normal of the contact: perpendicular to the chord S1 S2, pointing from
// c1 towards c2. With fewer than two crossings (one part inside the other,
// which a time step that resolves contacts never reaches) the line of centres.
inline Vec2 contact_normal(const Overlap &o, Vec2 c1, Vec2 c2)
{
  const Vec2 d = c2 - c1;
  const Vec2 chord = o.s2 - o.s1;
  const double w = norm(chord);
  Vec2 n;
  if (o.crossings >= 2 && w > 0.0) {
    n = {-chord.y / w, chord.x / w};
  } else {
    const double dn = norm(d);
    n = dn > 0.0 ? (1.0 / dn) * d : Vec2{1.0, 0.0};
  }
  return dot(n, d) < 0.0 ? -1.0 * n : n;
}

// The force between part p1 (of particle b1) and part p2 (of b2), with the
// tangential slip xi (the contact's history, 0 when it begins) advanced by dt.
// m_reduced = m1 m2 / (m1 + m2) of the particles. The parts' centroids orient the normal.
inline ContactForce contact(const Params &prm, const PreparedPolygon &p1, const PreparedPolygon &p2,
                            const Body &b1, const Body &b2, double m_reduced, double dt, double &xi)
{
  ContactForce f;
  const Overlap o = overlap(p1, p2, prm.clip);
  if (o.n == 0 || o.area <= 0.0) {
    xi = 0.0;
    return f;
  }
  const Vec2 n = contact_normal(o, p1.centroid, p2.centroid);
  const Vec2 t{-n.y, n.x};
  const Vec2 P = o.centroid;
  const double r1 = norm(P - b1.com), r2 = norm(P - b2.com);
  const double l = 4.0 * r1 * r2 / (r1 + r2);
  const double w = o.crossings >= 2 ? norm(o.s2 - o.s1) : 0.0;
  const Vec2 mid = 0.5 * (o.s1 + o.s2);
  const double rate = w * dot(velocity_at(b1, mid) - velocity_at(b2, mid), n);

  f.touching = true;
  f.point = P;
  f.normal = n;
  f.area = o.area;
  f.area_rate = rate;
  f.length = l;
  f.chord = w;
  const double fn = (prm.youngs * o.area + prm.gamma * std::sqrt(m_reduced * prm.youngs) * rate) / l;
  f.f_normal = fn > 0.0 ? fn : 0.0;

  // slip of 2 against 1 at P along t; the spring and its dashpot push it back
  const double kt = prm.kt_ratio * prm.youngs * w / l;
  const double ct = prm.gamma * std::sqrt(m_reduced * kt);
  const double vt = dot(velocity_at(b2, P) - velocity_at(b1, P), t);
  xi += vt * dt;
  double ft = -kt * xi - ct * vt;
  const double cap = prm.mu * f.f_normal;
  if (std::fabs(ft) > cap) {
    ft = ft > 0.0 ? cap : -cap;
    xi = kt > 0.0 ? -(ft + ct * vt) / kt : 0.0;
  }
  f.f_tangential = ft;
  f.force = f.f_normal * n + ft * t;
  f.torque2 = cross(P - b2.com, f.force);
  f.torque1 = cross(P - b1.com, -1.0 * f.force);
  return f;
}

inline ContactForce contact(const Params &prm, const Polygon &p1, const Polygon &p2, const Body &b1, const Body &b2,
                            double m_reduced, double dt, double &xi)
{
  return contact(prm, prepared(p1), prepared(p2), b1, b2, m_reduced, dt, xi);
}

}    // namespace PolygonContact

#endif
