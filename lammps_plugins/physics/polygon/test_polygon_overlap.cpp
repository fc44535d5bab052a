// Stand-alone checks of polygon_overlap.h and polygon_contact_law.h.
//
// Geometry, against references that share no code with the clipper:
//  - closed forms (overlapping squares, a polygon inside another, disjoint);
//  - a triangulation: the overlap's area and first moments as the sum, over
//    the fan triangles of each outline's pieces inside the other polygon
//    (found by Cyrus-Beck clipping of each edge as a segment), of the
//    signed triangles they make with the origin (Green's theorem);
//  - the crossings against every edge pair's segment intersection;
//  - a vertex exactly on an edge, and edges 1e-9 rad from parallel.
// Contact law, against closed forms: F = Y A / l, the kinematic dA/dt
// against a finite difference of the area, no attraction, the Coulomb cap,
// torque-free head-on contact, and a head-on collision's restitution.

#include "native_test.h"
#include "polygon_contact_law.h"
#include "test_polygon_shapes.h"

#include <cmath>
#include <string>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <random>
#include <vector>

using namespace PolygonContact;
using NativeTest::check;
using NativeTest::close;

static Polygon box(double x0, double y0, double x1, double y1)
{
  Polygon p;
  p.n = 4;
  p.v[0] = {x0, y0};
  p.v[1] = {x1, y0};
  p.v[2] = {x1, y1};
  p.v[3] = {x0, y1};
  return p;
}

// study 002's irregular convex particles (section 2.2): corners at random
// angles on a circle (a minimum gap between them), stretched into an
// ellipse up to 1.5 times longer than wide, turned and moved
static Polygon irregular(std::mt19937_64 &rng, int n, double radius, Vec2 centre)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> angles;
  const double gap = 0.5 * 2.0 * M_PI / n;
  while ((int) angles.size() < n) {
    const double a = 2.0 * M_PI * u(rng);
    bool ok = true;
    for (double b : angles) {
      double d = std::fabs(a - b);
      d = std::fmin(d, 2.0 * M_PI - d);
      if (d < gap) ok = false;
    }
    if (ok) angles.push_back(a);
  }
  std::sort(angles.begin(), angles.end());
  const double stretch = 1.0 + 0.5 * u(rng), turn = 2.0 * M_PI * u(rng);
  Polygon p;
  p.n = n;
  for (int i = 0; i < n; i++) {
    const double x = stretch * radius * std::cos(angles[i]), y = radius * std::sin(angles[i]);
    p.v[i] = {centre.x + x * std::cos(turn) - y * std::sin(turn), centre.y + x * std::sin(turn) + y * std::cos(turn)};
  }
  return p;
}

// the part of segment a-b inside convex q (Cyrus-Beck); false when none
static bool clip_segment(Vec2 a, Vec2 b, const Polygon &q, Vec2 &c, Vec2 &d)
{
  double t0 = 0.0, t1 = 1.0;
  const Vec2 ab = b - a;
  for (int e = 0; e < q.n; e++) {
    const Vec2 p0 = q.v[e], p1 = q.v[(e + 1) % q.n];
    const Vec2 edge = p1 - p0;
    const double num = cross(edge, a - p0), den = cross(edge, ab);    // inside: cross >= 0
    if (den == 0.0) {
      if (num < 0.0) return false;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0) t0 = std::fmax(t0, t);
    else t1 = std::fmin(t1, t);
    if (t0 > t1) return false;
  }
  c = a + t0 * ab;
  d = a + t1 * ab;
  return t1 > t0;
}

// area and centroid of p n q by a triangulation of its boundary: each piece
// c-d of an outline inside the other makes the triangle (o, c, d), o being
// p's first corner (near the overlap, so that the sums keep their digits)
static void reference_overlap(const Polygon &p, const Polygon &q, double &area, Vec2 &centroid)
{
  const Vec2 o = p.v[0];
  double a2 = 0.0, mx = 0.0, my = 0.0;
  for (int pass = 0; pass < 2; pass++) {
    const Polygon &s = pass == 0 ? p : q, &other = pass == 0 ? q : p;
    for (int i = 0; i < s.n; i++) {
      Vec2 c, d;
      if (!clip_segment(s.v[i], s.v[(i + 1) % s.n], other, c, d)) continue;
      c = c - o;
      d = d - o;
      const double k = cross(c, d);
      a2 += k;
      mx += (c.x + d.x) * k;
      my += (c.y + d.y) * k;
    }
  }
  area = 0.5 * a2;
  centroid = a2 > 0.0 ? o + Vec2{mx / (3.0 * a2), my / (3.0 * a2)} : o;
}

// every crossing of the outlines, edge pair by edge pair
static std::vector<Vec2> reference_crossings(const Polygon &p, const Polygon &q)
{
  std::vector<Vec2> found;
  for (int i = 0; i < p.n; i++)
    for (int j = 0; j < q.n; j++) {
      const Vec2 a = p.v[i], b = p.v[(i + 1) % p.n], c = q.v[j], d = q.v[(j + 1) % q.n];
      const double den = cross(b - a, d - c);
      if (den == 0.0) continue;
      const double s = cross(c - a, d - c) / den, u = cross(c - a, b - a) / den;
      if (s >= 0.0 && s < 1.0 && u >= 0.0 && u < 1.0) found.push_back(a + s * (b - a));
    }
  return found;
}

static double nearest(const std::vector<Vec2> &set, Vec2 x)
{
  double best = INFINITY;
  for (Vec2 y : set) best = std::fmin(best, norm(y - x));
  return best;
}

static double polygon_area(const Polygon &p)
{
  double a;
  Vec2 c;
  area_centroid(p.v, p.n, a, c);
  return a;
}

int main()
{
  // --- closed forms
  {
    const Overlap o = overlap(box(0, 0, 2, 1), box(1.5, 0.25, 3, 2));
    check(close(o.area, 0.5 * 0.75, 1e-14), "squares: the overlap's area is the rectangle's");
    check(close(o.centroid.x, 1.75, 1e-14) && close(o.centroid.y, 0.625, 1e-14),
          "squares: the overlap's centroid is the rectangle's centre");
    const bool corners = (norm(o.s1 - Vec2{2, 0.25}) < 1e-14 && norm(o.s2 - Vec2{1.5, 1}) < 1e-14) ||
                         (norm(o.s2 - Vec2{2, 0.25}) < 1e-14 && norm(o.s1 - Vec2{1.5, 1}) < 1e-14);
    check(o.crossings == 2 && corners, "squares: the outlines cross at (2, 0.25) and (1.5, 1)");
  }
  {
    const Polygon big = regular(32, 1.0, {0, 0}, 0.1), small = regular(5, 0.3, {0.2, -0.1}, 0.7);
    const Overlap a = overlap(small, big), b = overlap(big, small);
    check(close(a.area, polygon_area(small), 1e-13) && close(b.area, polygon_area(small), 1e-13) &&
              a.crossings == 0 && b.crossings == 0,
          "a polygon inside another: the overlap is the inner one, no crossing");
  }
  check(overlap(box(0, 0, 1, 1), box(1.5, 0, 2.5, 1)).n == 0, "disjoint squares: no overlap");
  check(overlap(box(0, 0, 1, 1), box(1.0, 0, 2.0, 1)).area == 0.0, "squares sharing an edge: zero area");

  // --- random study-002 shapes against the triangulation and the edge pairs, in both clipping orders
  for (ClipOrder order : {ClipOrder::ordered, ClipOrder::facing}) {
    const std::string shapes = order == ClipOrder::ordered ? "random shapes, from edge 0: " : "random shapes, from the facing edge: ";
    std::mt19937_64 rng(20261224);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst_area = 0.0, worst_centroid = 0.0, worst_crossing = 0.0, worst_symmetry = 0.0;
    int counted = 0, count_mismatch = 0, chord_mismatch = 0;
    for (int trial = 0; trial < 2000; trial++) {
      const int n1 = 3 + (int) (u(rng) * 8), n2 = 3 + (int) (u(rng) * 8);
      const Polygon p = irregular(rng, n1, 1.0, {0, 0});
      const double d = 0.8 + 1.4 * u(rng), a = 2.0 * M_PI * u(rng);
      const Polygon q = irregular(rng, n2, 0.5 + u(rng), {d * std::cos(a) + 1e3, d * std::sin(a) - 2e3});
      Polygon pm = p;    // far from the origin too: the sums about the first vertex keep their digits
      for (int i = 0; i < pm.n; i++) pm.v[i] = pm.v[i] + Vec2{1e3, -2e3};
      const Overlap o = overlap(pm, q, order), r = overlap(q, pm, order);
      double area;
      Vec2 centroid;
      reference_overlap(pm, q, area, centroid);
      if (area <= 1e-12) {
        if (o.area > 1e-12) worst_area = INFINITY;
        continue;
      }
      counted++;
      if (std::fabs(o.area - area) / area > 1e-6 && std::getenv("DEBUG_OVERLAP")) {
        std::printf("trial %d: clip %.12g ref %.12g n %d crossings %d\n", trial, o.area, area, o.n, o.crossings);
        for (int i = 0; i < pm.n; i++) std::printf(" p %.17g %.17g\n", pm.v[i].x, pm.v[i].y);
        for (int i = 0; i < q.n; i++) std::printf(" q %.17g %.17g\n", q.v[i].x, q.v[i].y);
      }
      // relative to the area, or to the shapes' size (1) squared for slivers
      worst_area = std::fmax(worst_area, std::fabs(o.area - area) / std::fmax(area, 1e-3));
      worst_symmetry = std::fmax(worst_symmetry, std::fabs(o.area - r.area) / std::fmax(area, 1e-3));
      if (area > 1e-6) worst_centroid = std::fmax(worst_centroid, norm(o.centroid - centroid));
      const std::vector<Vec2> edges = reference_crossings(pm, q);
      if ((int) edges.size() != o.crossings) count_mismatch++;
      for (int i = 0; i < o.n; i++) {
        const int arriving = o.leaving[(i + o.n - 1) % o.n];
        if ((arriving >= 0) != (o.leaving[i] >= 0)) worst_crossing = std::fmax(worst_crossing, nearest(edges, o.v[i]));
      }
      // the chord is the widest pair of the edge-pair crossings
      double widest = 0.0;
      for (size_t i = 0; i < edges.size(); i++)
        for (size_t j = i + 1; j < edges.size(); j++) widest = std::fmax(widest, norm(edges[j] - edges[i]));
      if (!close(norm(o.s2 - o.s1), widest, 1e-9)) chord_mismatch++;
    }
    std::printf("     %s%d overlapping pairs: area %.1e, centroid %.1e, crossing %.1e, symmetry %.1e\n", shapes.c_str(),
                counted, worst_area, worst_centroid, worst_crossing, worst_symmetry);
    check(counted > 1000, (shapes + "more than 1000 of 2000 pairs overlap").c_str());
    check(worst_area < 1e-9, (shapes + "area agrees with the triangulation to 1e-9 (of max(A, 1e-3 size^2))").c_str());
    check(worst_centroid < 1e-9, (shapes + "centroid agrees with the triangulation to 1e-9 size (A > 1e-6)").c_str());
    check(worst_symmetry < 1e-9, (shapes + "area of p n q equals that of q n p").c_str());
    check(count_mismatch == 0, (shapes + "as many crossings as edge pairs that cross").c_str());
    check(worst_crossing < 1e-9, (shapes + "each crossing lies on an edge-pair intersection").c_str());
    check(chord_mismatch == 0, (shapes + "S1 S2 is the widest pair of crossings").c_str());
  }

  // --- a corner exactly on an edge: the triangle's apex touches the square's top edge from inside
  {
    Polygon tri;
    tri.n = 3;
    tri.v[0] = {0.25, -0.5};
    tri.v[1] = {0.75, -0.5};
    tri.v[2] = {0.5, 1.0};    // on the edge y = 1 of the unit square
    const Polygon sq = box(0, 0, 1, 1);
    const Overlap a = overlap(tri, sq), b = overlap(sq, tri);
    // the part of the triangle above y = 0: a triangle of height 1 and base 1/3
    const double expected = 0.5 * (1.0 / 3.0) * 1.0;
    check(close(a.area, expected, 1e-14) && close(b.area, expected, 1e-14), "corner on an edge: the area is exact");
    check(close(a.centroid.y, 1.0 / 3.0, 1e-14) && close(b.centroid.y, 1.0 / 3.0, 1e-14),
          "corner on an edge: the centroid is a third of the way up");
    check(close(norm(a.s2 - a.s1), 1.0 / 3.0, 1e-14) && close(norm(b.s2 - b.s1), 1.0 / 3.0, 1e-14),
          "corner on an edge: the chord is the base at y = 0, not the touching corner");
  }

  // --- edges 1e-9 rad from parallel: a sliver 1e-3 deep along a side of length 1
  {
    const double eps = 1e-9, depth = 1e-3;
    Polygon q = box(-0.5, -0.5, 0.5, 0.5);
    for (int i = 0; i < 4; i++) {
      const Vec2 v = q.v[i];
      q.v[i] = {v.x * std::cos(eps) - v.y * std::sin(eps), v.x * std::sin(eps) + v.y * std::cos(eps) + 1.0 - depth};
    }
    const Polygon p = box(-2, -0.5, 2, 0.5);
    const Overlap o = overlap(p, q);
    double area;
    Vec2 centroid;
    reference_overlap(p, q, area, centroid);
    check(close(o.area, depth * 1.0, 1e-6) && close(o.area, area, 1e-9), "nearly parallel edges: the sliver's area");
    check(o.crossings == 2 && close(norm(o.s2 - o.s1), 1.0, 1e-6), "nearly parallel edges: the chord spans the side");
    const Vec2 n = contact_normal(o, {0, 0}, {0, 1});
    check(close(n.y, 1.0, 1e-12), "nearly parallel edges: the normal is the side's");
  }

  // --- the contact law
  const Params prm{1e9, 0.0, 0.5, 1.0 / 3.0};
  {
    // two unit-ish squares pressed together along y with overlap depth h: A = h * 1
    const double h = 1e-3;
    const Polygon p1 = box(-0.5, -0.5, 0.5, 0.5), p2 = box(-0.5, 0.5 - h, 0.5, 1.5 - h);
    const Body b1{{0, 0}, {0, 0}, 0}, b2{{0, 1 - h}, {0, 0}, 0};
    double xi = 0.0;
    const ContactForce f = contact(prm, p1, p2, b1, b2, 0.5, 1e-5, xi);
    const double r1 = 0.5 - h / 2, r2 = 0.5 - h / 2, l = 4 * r1 * r2 / (r1 + r2);
    check(f.touching && close(f.f_normal, 1e9 * h / l, 1e-9) && close(f.force.y, 1e9 * h / l, 1e-9) &&
              std::fabs(f.force.x) < 1e-6,
          "eq. 1: F = Y A / l along the line of centres, pushing 2 away from 1");
    check(std::fabs(f.torque1) < 1e-6 && std::fabs(f.torque2) < 1e-6, "head-on: no torque");
  }
  {
    // the kinematic dA/dt against a centred finite difference of the overlap's area under the same motion
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto placed = [](const Polygon &shape, const Body &b, double t) {
      Polygon p = shape;
      const double a = b.omega * t, c = std::cos(a), s = std::sin(a);
      const Vec2 x = b.com + t * b.velocity;
      for (int i = 0; i < p.n; i++)
        p.v[i] = x + Vec2{c * shape.v[i].x - s * shape.v[i].y, s * shape.v[i].x + c * shape.v[i].y};
      return p;
    };
    double worst = 0.0;
    int tried = 0;
    for (int trial = 0; trial < 400; trial++) {
      const Polygon s1 = irregular(rng, 6, 1.0, {0, 0}), s2 = irregular(rng, 7, 1.0, {0, 0});
      const Body b1{{0.05 * u(rng), 0.05 * u(rng)}, {u(rng), u(rng)}, u(rng)};
      const Body b2{{1.7, 0.1 * u(rng)}, {u(rng), u(rng)}, u(rng)};
      const Overlap now = overlap(placed(s1, b1, 0), placed(s2, b2, 0));
      if (now.area < 1e-3 || now.crossings != 2) continue;
      double xi = 0.0;
      const ContactForce f = contact(prm, placed(s1, b1, 0), placed(s2, b2, 0), b1, b2, 0.5, 1e-5, xi);
      const double h = 1e-6;
      const double fd = (overlap(placed(s1, b1, h), placed(s2, b2, h)).area -
                         overlap(placed(s1, b1, -h), placed(s2, b2, -h)).area) / (2 * h);
      worst = std::fmax(worst, std::fabs(f.area_rate - fd) / (1.0 + std::fabs(fd)));
      tried++;
    }
    std::printf("     dA/dt: %d contacts, worst relative difference %.1e\n", tried, worst);
    check(tried > 50 && worst < 1e-6, "dA/dt from the chord's kinematics equals the area's finite difference");
  }
  {
    // eq. 2 and the cutoff: separating fast, the damping would pull; the force stops at 0
    const Params damped{1e9, 1.0, 0.5, 1.0 / 3.0};
    const double h = 1e-4;
    const Polygon p1 = box(-0.5, -0.5, 0.5, 0.5), p2 = box(-0.5, 0.5 - h, 0.5, 1.5 - h);
    const Body b1{{0, 0}, {0, 0}, 0};
    double xi = 0.0;
    const double l = 4 * (0.5 - h / 2) * (0.5 - h / 2) / (1.0 - h);
    const Body slow{{0, 1 - h}, {0, 1e-3}, 0}, fast{{0, 1 - h}, {0, 1e3}, 0};
    const ContactForce fs = contact(damped, p1, p2, b1, slow, 2.0, 1e-5, xi);
    check(close(fs.f_normal, (1e9 * h - std::sqrt(2.0 * 1e9) * 1e-3 * 1.0) / l, 1e-9),
          "eq. 2: F = (Y A + gamma sqrt(m Y) dA/dt) / l while separating slowly");
    xi = 0.0;
    const ContactForce ff = contact(damped, p1, p2, b1, fast, 2.0, 1e-5, xi);
    check(ff.touching && ff.f_normal == 0.0 && ff.force.y == 0.0, "the normal force is never attractive");
  }
  {
    // Coulomb: sliding along the contact, |F_t| reaches mu F_n and xi stays at the cap
    const double h = 1e-3;
    const Polygon p1 = box(-0.5, -0.5, 0.5, 0.5), p2 = box(-0.5, 0.5 - h, 0.5, 1.5 - h);
    const Body b1{{0, 0}, {0, 0}, 0}, b2{{0, 1 - h}, {1.0, 0}, 0};
    double xi = 0.0;
    ContactForce f;
    for (int step = 0; step < 1000; step++) f = contact(prm, p1, p2, b1, b2, 0.5, 1e-5, xi);
    check(close(std::fabs(f.f_tangential), 0.5 * f.f_normal, 1e-12) && f.force.x < 0.0,
          "Coulomb: sliding 2 to +x, friction on 2 is mu F_n towards -x");
    const double kt = (1.0 / 3.0) * 1e9 * f.chord / f.length;
    check(close(-kt * xi, f.f_tangential, 1e-12), "Coulomb: the slip is held at the cap");
    double xi1 = 0.0;
    const ContactForce one = contact(prm, p1, p2, b1, b2, 0.5, 1e-9, xi1);
    check(xi1 == -1e-9 && close(one.f_tangential, -kt * xi1, 1e-9), "below the cap, F_t = -k_t xi with k_t = kt_ratio Y |S1 S2| / l");
  }
  {
    // Two unit-mass squares meet face to face, mirror images about y = 0,
    // each at speed 1. Then A = depth (the faces are 1 long) and l = 1 - depth
    // is 1 to 5e-5, so eqs. 1-2 are the linear spring-dashpot of stiffness Y
    // and damping ratio zeta = gamma / 2 on the reduced mass 1/2. With the
    // cutoff (no attraction) its restitution is, for zeta < 1/sqrt(2),
    // e = exp(-zeta / sqrt(1 - zeta^2) (pi - atan(2 zeta sqrt(1 - zeta^2) / (1 - 2 zeta^2))))
    // (Schwager & Poeschel 2007, Granular Matter 9:465, eq. 19).
    auto rebound = [](double gamma) {
      const Params p{1e9, gamma, 0.5, 1.0 / 3.0};
      const double dt = 2e-8;    // the contact lasts about 7e-5 s: 3500 steps
      double y = 0.5 + 1e-7, v = -1.0, a = 0.0;    // the upper square's centre; the lower one's is -y
      int steps = 0;
      do {
        y += v * dt + 0.5 * a * dt * dt;
        const Polygon lower = box(-0.5, -y - 0.5, 0.5, -y + 0.5), upper = box(-0.5, y - 0.5, 0.5, y + 0.5);
        const Body b1{{0, -y}, {0, -v}, 0}, b2{{0, y}, {0, v}, 0};
        double xi = 0.0;
        const ContactForce f = contact(p, lower, upper, b1, b2, 0.5, dt, xi);
        const double a_new = f.force.y;    // mass 1
        v += 0.5 * (a + a_new) * dt;
        a = a_new;
        steps++;
      } while ((v < 0.0 || a > 0.0) && steps < 100000000);
      return v;
    };
    const double e0 = rebound(0.0), e1 = rebound(0.5);
    const double zeta = 0.25, w = std::sqrt(1 - zeta * zeta);
    const double e_closed = std::exp(-zeta / w * (M_PI - std::atan(2 * zeta * w / (1 - 2 * zeta * zeta))));
    std::printf("     head-on restitution: %.6f without damping; %.6f with gamma 0.5, closed form %.6f\n", e0, e1,
                e_closed);
    check(close(e0, 1.0, 1e-4), "no damping: the collision is elastic");
    check(close(e1, e_closed, 5e-4), "gamma 0.5: the restitution of the spring-dashpot with cutoff, zeta = gamma / 2");
  }
  return NativeTest::finish();
}
