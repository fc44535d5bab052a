// overlap() skips the edge lines of Q that the working polygon lies wholly
// inside of (polygon_overlap.h). Its result must be the same to the bit as
// clipping against every edge in turn, in the same order (from edge 0, or
// from the edge facing p), the plain Sutherland-Hodgman loop below: every field of the overlap (corners, their labels, area, centroid,
// crossings) compared with ==, over contacts of every depth between the
// study's shapes (32-gons, irregular polygons, the drum's trapezoids), near
// and far from the origin, touching corners and shared edges.

#include "native_test.h"
#include "polygon_overlap.h"
#include "test_polygon_shapes.h"

#include <cmath>
#include <cstdio>
#include <random>

using namespace PolygonContact;
using NativeTest::check;

// the clip as it was before the skip: every edge of q, each vertex's side found twice
static int clip_every_vertex(const Vec2 *v, const int *leaving, int n, Vec2 a, Vec2 b, int edge, Vec2 *out,
                             int *out_leaving)
{
  const Vec2 d = b - a;
  const double len = norm(d);
  if (n == 0 || len == 0.0) return 0;
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    const double si = cross(d, v[i] - a) / len, sj = cross(d, v[j] - a) / len;
    if (si >= 0.0 && sj >= 0.0) {
      out[m] = v[j];
      out_leaving[m++] = leaving[j];
    } else if (si >= 0.0) {
      out[m] = v[i] + (si / (si - sj)) * (v[j] - v[i]);
      out_leaving[m++] = -1 - edge;
    } else if (sj >= 0.0) {
      out[m] = v[j] + (sj / (sj - si)) * (v[i] - v[j]);
      out_leaving[m++] = leaving[i];
      out[m] = v[j];
      out_leaving[m++] = leaving[j];
    }
  }
  return m;
}

static Overlap overlap_every_edge(const Polygon &p, const Polygon &q, ClipOrder order)
{
  Overlap o;
  Vec2 buf[2][MAX_OVERLAP];
  int lab[2][MAX_OVERLAP];
  int n = p.n, cur = 0;
  for (int i = 0; i < n; i++) {
    buf[0][i] = p.v[i];
    lab[0][i] = i;
  }
  const int first = order == ClipOrder::facing ? facing_edge(q, prepared(q).centre, prepared(p).centre) : 0;
  for (int step = 0; step < q.n && n > 0; step++) {
    const int e = (first + step) % q.n;
    n = clip_every_vertex(buf[cur], lab[cur], n, q.v[e], q.v[(e + 1) % q.n], e, buf[1 - cur], lab[1 - cur]);
    cur = 1 - cur;
  }
  const double tol = 1e-12 * (extent(p) + extent(q));
  for (int i = 0; i < n; i++) {
    if (norm(buf[cur][(i + 1) % n] - buf[cur][i]) <= tol) continue;
    o.v[o.n] = buf[cur][i];
    o.leaving[o.n++] = lab[cur][i];
  }
  measure_overlap(o);    // unchanged by the skip: shared
  return o;
}

static bool same_bits(const Overlap &a, const Overlap &b);

// the skip gives the bits of clipping every edge, in both orders
static bool skip_exact(const Polygon &p, const Polygon &q)
{
  bool ok = true;
  for (ClipOrder order : {ClipOrder::ordered, ClipOrder::facing})
    ok = ok && same_bits(overlap(p, q, order), overlap_every_edge(p, q, order)) &&
         same_bits(overlap(q, p, order), overlap_every_edge(q, p, order));
  return ok;
}

static bool same_bits(const Overlap &a, const Overlap &b)
{
  if (a.n != b.n || a.crossings != b.crossings) return false;
  for (int i = 0; i < a.n; i++)
    if (a.v[i].x != b.v[i].x || a.v[i].y != b.v[i].y || a.leaving[i] != b.leaving[i]) return false;
  return a.area == b.area && a.centroid.x == b.centroid.x && a.centroid.y == b.centroid.y && a.s1.x == b.s1.x &&
         a.s1.y == b.s1.y && a.s2.x == b.s2.x && a.s2.y == b.s2.y;
}

// a convex polygon: n corners at sorted random angles on an ellipse, turned
static Polygon irregular(std::mt19937_64 &rng, int n, double radius, Vec2 centre)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double stretch = 1.0 + 0.5 * u(rng), turn = 2.0 * M_PI * u(rng);
  Polygon p;
  p.n = n;
  for (int i = 0; i < n; i++) {
    const double a = 2.0 * M_PI * (i + 0.8 * u(rng)) / n;
    const double x = stretch * radius * std::cos(a), y = radius * std::sin(a);
    p.v[i] = {centre.x + x * std::cos(turn) - y * std::sin(turn), centre.y + x * std::sin(turn) + y * std::cos(turn)};
  }
  return p;
}

// the drum's wall piece: an isosceles trapezoid of the ring of `sides` at radius r, thickness t
static Polygon trapezoid(int sides, int k, double r, double t)
{
  const double a0 = 2.0 * M_PI * k / sides, a1 = 2.0 * M_PI * (k + 1) / sides;
  Polygon p;
  p.n = 4;
  p.v[0] = {r * std::cos(a1), r * std::sin(a1)};
  p.v[1] = {r * std::cos(a0), r * std::sin(a0)};
  p.v[2] = {(r + t) * std::cos(a0), (r + t) * std::sin(a0)};
  p.v[3] = {(r + t) * std::cos(a1), (r + t) * std::sin(a1)};
  return p;
}

// pairs at centre distances from nested to just apart, both orders; counts those that overlap
static bool pairs_agree(std::mt19937_64 &rng, int trials, int n1, int n2, double offset, int &overlapping)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  bool ok = true;
  for (int trial = 0; trial < trials; trial++) {
    const Vec2 c1{offset + 0.02 * u(rng), offset - 0.01 * u(rng)};
    // half the pairs in the band of the drum's contacts (overlaps of 0-4 % of a radius), half anywhere
    const double dir = 2.0 * M_PI * u(rng), gap = trial % 2 ? 0.0235 + 0.0011 * u(rng) : 0.0246 * u(rng);
    const Vec2 c2{c1.x + gap * std::cos(dir), c1.y + gap * std::sin(dir)};
    const Polygon p = n1 == 32 ? regular(32, 0.0123, c1, 2.0 * M_PI * u(rng)) : irregular(rng, n1, 0.0123, c1);
    const Polygon q = n2 == 32 ? regular(32, 0.0121, c2, 2.0 * M_PI * u(rng)) : irregular(rng, n2, 0.0121, c2);
    ok = ok && skip_exact(p, q);
    overlapping += overlap(p, q).n > 0;
  }
  return ok;
}

int main()
{
  std::mt19937_64 rng(2002);
  int overlapping = 0;
  check(pairs_agree(rng, 20000, 32, 32, 0.3, overlapping), "32-gon pairs: the same bits as clipping every edge");
  check(pairs_agree(rng, 20000, 6, 9, 0.3, overlapping), "irregular pairs: the same bits as clipping every edge");
  check(pairs_agree(rng, 10000, 32, 5, 0.3, overlapping), "32-gon against irregular: the same bits");
  check(pairs_agree(rng, 10000, 32, 32, 1e3, overlapping), "1 km from the origin: the same bits");
  std::printf("     %d of 60000 pairs overlap\n", overlapping);
  check(overlapping > 30000 && overlapping < 57000, "most of the pairs overlap, and some just miss");

  // a 32-gon pressed into the drum's wall pieces, at every depth
  bool walls = true;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20000; trial++) {
    const int k = trial % 40;
    const double a = 2.0 * M_PI * (k + u(rng)) / 40, r = 0.5 - 0.0123 + 0.004 * u(rng);
    const Polygon g = regular(32, 0.0123, {r * std::cos(a), r * std::sin(a)}, u(rng));
    const Polygon w = trapezoid(40, k, 0.5, 0.0245);
    walls = walls && skip_exact(g, w);
  }
  check(walls, "32-gons on the drum's trapezoids: the same bits");

  // exact contacts: a corner on an edge, a shared edge, a polygon inside another, identical polygons
  bool exact = true;
  const Polygon sq = regular(4, 1.0, {0, 0}, M_PI / 4), big = regular(32, 5.0, {0.1, 0.2}, 0.3);
  const Polygon corner = regular(4, 1.0, {std::sqrt(2.0), 0}, 0.0), beside = regular(4, 1.0, {std::sqrt(2.0), 0}, M_PI / 4);
  for (const Polygon *q : {&corner, &beside, &big, &sq})
    exact = exact && skip_exact(sq, *q);
  check(exact, "touching corner, shared edge, nested, identical: the same bits");
  return NativeTest::finish();
}
