/* The overlap of two convex polygons, free of LAMMPS so that it can be tested
 * alone: the geometry of study 002's polygonal contact (seeds/002_*.txt,
 * section 2.1 and its Fig. 1, after Matuttis & Chen, "Understanding the
 * Discrete Element Method", 2014, ch. 7).
 *
 * The overlap of convex P and Q is convex. It is found by clipping P against
 * the inner half-plane of each edge of Q in turn (Sutherland & Hodgman 1974).
 * The contact needs three things from it: its area A (the deformation,
 * eq. 1), its centroid (where the force acts), and the points S1, S2 where
 * the two outlines cross (the tangent t = (S2 - S1)/|S2 - S1|).
 *
 * The crossings come from the clipping's own bookkeeping, not from a
 * tolerance: every vertex of the working polygon carries the edge that leaves
 * it, an edge of P or an edge of Q's clipping line. A vertex of the overlap
 * whose incoming and outgoing edges belong to different polygons is a
 * crossing of the outlines; one between two edges of the same polygon is
 * that polygon's corner. A vertex lying on the other's edge counts as
 * inside; a corner that only touches the other outline leaves a piece of
 * outline of zero length, which is dropped, so a touch is no crossing. With
 * more than two crossings (outlines that cross four times or more) the
 * contact takes the pair farthest apart.
 *
 * Side tests use the signed distance of each vertex to the clipping line;
 * a crossing is interpolated between a vertex inside (s >= 0) and one
 * outside (s < 0), so its denominator s_in - s_out > 0 never vanishes, even
 * for nearly parallel edges.
 *
 * The clipping goes round Q's edges in order, from edge 0 (ClipOrder::
 * ordered) or from the edge facing P (ClipOrder::facing): the one the line
 * from Q's centre to P's leaves through. Its line cuts P down to the contact
 * at once, and the circle found again about what is left clears most of the
 * other edges; from edge 0 each edge facing P's side cuts a sliver off the
 * whole of P. The two orders give the same overlap up to round-off.
 *
 * A particle meets several neighbours: PreparedPolygon holds what the clip
 * needs of a polygon besides its corners (the circle about its corners, its
 * centroid, its size), found once per placement.
 *
 * Polygons are counter-clockwise; at most MAX_VERTICES corners each.
 */

#ifndef GRANULAR_AVALANCHES_POLYGON_OVERLAP_H
#define GRANULAR_AVALANCHES_POLYGON_OVERLAP_H

#include <cmath>

namespace PolygonContact {

constexpr int MAX_VERTICES = 32;                     // the round set's 32-gons (study 002, section 2.2)
constexpr int MAX_OVERLAP = 2 * MAX_VERTICES;        // each clip adds at most one vertex

struct Vec2 {
  double x, y;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
// std::fmax and fmin are calls into libm on x86-64 (their NaN rules); these inline
inline double larger(double a, double b) { return a < b ? b : a; }
inline double smaller(double a, double b) { return b < a ? b : a; }

struct Polygon {
  int n = 0;
  Vec2 v[MAX_VERTICES];
};

// The overlap polygon, with the edge that leaves each vertex: >= 0 an edge of
// P (its index), < 0 the clipping line of Q's edge -1 - label.
struct Overlap {
  int n = 0;
  Vec2 v[MAX_OVERLAP];
  int leaving[MAX_OVERLAP];
  double area = 0.0;
  Vec2 centroid{0.0, 0.0};
  int crossings = 0;        // outline crossings found (2 for a generic contact)
  Vec2 s1{0.0, 0.0}, s2{0.0, 0.0};    // the two crossings farthest apart
};

// Area and centroid by the shoelace sums; area 0 leaves the centroid at the
// vertices' mean, so a degenerate overlap still has a place.
inline void area_centroid(const Vec2 *v, int n, double &area, Vec2 &centroid)
{
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  // about the first vertex: the sums stay small when the polygon sits far from the origin
  const Vec2 o = n > 0 ? v[0] : Vec2{0.0, 0.0};
  for (int i = 0; i < n; i++) {
    const Vec2 p = v[i] - o, q = v[(i + 1) % n] - o;
    const double c = cross(p, q);
    a2 += c;
    cx += (p.x + q.x) * c;
    cy += (p.y + q.y) * c;
  }
  area = 0.5 * a2;
  if (a2 > 0.0) {
    centroid = {o.x + cx / (3.0 * a2), o.y + cy / (3.0 * a2)};
  } else {
    Vec2 m{0.0, 0.0};
    for (int i = 0; i < n; i++) m = m + v[i];
    centroid = n > 0 ? (1.0 / n) * m : m;
  }
}

// Clip the working polygon (v, leaving) against the inner side of the line
// through a -> b (Q's edge `edge`, counter-clockwise, so inside is on the left).
// The working polygon starts at v[start]: its corners are v[start], v[start + 1],
// ... (cyclically); the clipped polygon is written from out[0].
inline int clip_half_plane(const Vec2 *v, const int *leaving, int n, int start, Vec2 a, Vec2 b, int edge,
                           Vec2 *out, int *out_leaving)
{
  const Vec2 d = b - a;
  const double len = norm(d);
  if (n == 0 || len == 0.0) return 0;
  double side[MAX_OVERLAP];    // each corner's signed distance, found once
  for (int k = 0; k < n; k++) side[k] = cross(d, v[k] - a) / len;
  int m = 0;
  for (int step = 0, i = start; step < n; step++, i = i + 1 == n ? 0 : i + 1) {
    const int j = i + 1 == n ? 0 : i + 1;
    const double si = side[i], sj = side[j];
    const bool in_i = si >= 0.0, in_j = sj >= 0.0;
    if (in_i && in_j) {
      out[m] = v[j];
      out_leaving[m++] = leaving[j];
    } else if (in_i && !in_j) {    // leaving Q's half-plane: the outline follows the clipping line
      out[m] = v[i] + (si / (si - sj)) * (v[j] - v[i]);
      out_leaving[m++] = -1 - edge;
    } else if (!in_i && in_j) {    // entering: the rest of edge i -> j, then j
      out[m] = v[j] + (sj / (sj - si)) * (v[i] - v[j]);
      out_leaving[m++] = leaving[i];
      out[m] = v[j];
      out_leaving[m++] = leaving[j];
    }
  }
  return m;
}

// A circle holding the corners v[0..n-1]: about their mean, out to the farthest.
inline void enclosing_circle(const Vec2 *v, int n, Vec2 &centre, double &reach)
{
  Vec2 m{0.0, 0.0};
  for (int k = 0; k < n; k++) m = m + v[k];
  centre = n > 0 ? (1.0 / n) * m : m;
  double r2 = 0.0;
  for (int k = 0; k < n; k++) r2 = larger(r2, dot(v[k] - centre, v[k] - centre));
  reach = std::sqrt(r2);
}

// Whether every corner within `reach` of `centre` is on the inner side of the
// line a -> b as clip_half_plane's side test finds it (side >= 0), with a
// margin far above that test's round-off. The clip is then a no-op, which
// only moves the working polygon's start one corner on.
inline bool wholly_inside(Vec2 centre, double reach, Vec2 a, Vec2 b)
{
  const Vec2 d = b - a;
  const double len = norm(d);
  if (!(len > 0.0)) return false;
  const double margin =
      1e-13 * (std::fabs(a.x) + std::fabs(a.y) + std::fabs(centre.x) + std::fabs(centre.y) + reach + len);
  return cross(d, centre - a) / len - reach > margin;
}

// The edge of q that the ray from `from` towards `to` leaves q through; 0 when
// none is found (`to` at `from`, or a degenerate q).
inline int facing_edge(const Polygon &q, Vec2 from, Vec2 to)
{
  const Vec2 u = to - from;
  for (int e = 0; e < q.n; e++) {
    const Vec2 a = q.v[e] - from, b = q.v[e + 1 == q.n ? 0 : e + 1] - from;
    if (cross(u, a) < 0.0 && cross(u, b) >= 0.0 && dot(u, a + b) > 0.0) return e;
  }
  return 0;
}

// the larger side of the polygon's bounding box
inline double extent(const Polygon &p)
{
  if (p.n == 0) return 0.0;
  double x0 = p.v[0].x, x1 = x0, y0 = p.v[0].y, y1 = y0;
  for (int i = 1; i < p.n; i++) {
    x0 = smaller(x0, p.v[i].x);
    x1 = larger(x1, p.v[i].x);
    y0 = smaller(y0, p.v[i].y);
    y1 = larger(y1, p.v[i].y);
  }
  return larger(x1 - x0, y1 - y0);
}

// The overlap's area, centroid and crossings from its corners (o.v, o.leaving,
// o.n, each corner with the outline its leaving edge follows); fewer than 3
// corners are no overlap.
inline void measure_overlap(Overlap &o)
{
  const int n = o.n;
  if (n < 3) {
    o.n = 0;
    return;
  }
  area_centroid(o.v, n, o.area, o.centroid);
  // a crossing: the edge arriving at the vertex and the one leaving it belong to different outlines
  Vec2 found[MAX_OVERLAP];
  for (int i = 0; i < n; i++) {
    const int arriving = o.leaving[(i + n - 1) % n];
    if ((arriving >= 0) != (o.leaving[i] >= 0)) found[o.crossings++] = o.v[i];
  }
  double widest = -1.0;
  for (int i = 0; i < o.crossings; i++)
    for (int j = i + 1; j < o.crossings; j++) {
      const double d = norm(found[j] - found[i]);
      if (d > widest) {
        widest = d;
        o.s1 = found[i];
        o.s2 = found[j];
      }
    }
}

enum class ClipOrder { ordered, facing };

// What the clip needs of a polygon besides its corners, found once.
struct PreparedPolygon {
  Polygon outline;
  Vec2 centre{0.0, 0.0};      // the circle about its corners' mean ...
  double reach = 0.0;         // ... out to the farthest corner
  Vec2 centroid{0.0, 0.0};    // of its area
  double size = 0.0;          // extent(outline)
};

inline void prepare(PreparedPolygon &p)
{
  enclosing_circle(p.outline.v, p.outline.n, p.centre, p.reach);
  double area;
  area_centroid(p.outline.v, p.outline.n, area, p.centroid);
  p.size = extent(p.outline);
}

inline PreparedPolygon prepared(const Polygon &outline)
{
  PreparedPolygon p;
  p.outline = outline;
  prepare(p);
  return p;
}

// The overlap of convex counter-clockwise polygons p and q.
inline Overlap overlap(const PreparedPolygon &p, const PreparedPolygon &q, ClipOrder order = ClipOrder::ordered)
{
  Overlap o;
  Vec2 buf[2][MAX_OVERLAP];
  int lab[2][MAX_OVERLAP];
  int n = p.outline.n, cur = 0, start = 0;
  for (int i = 0; i < n; i++) {
    buf[0][i] = p.outline.v[i];
    lab[0][i] = i;
  }
  // An edge line of Q that the working polygon lies wholly inside of is
  // skipped: its clip would copy the polygon starting one corner later, so
  // the skip moves `start` instead, and the result is the same to the bit as
  // clipping against every edge. Most of Q's edges face away from P.
  // A clipped polygon lies inside the one it was clipped from, so a circle
  // that held an earlier one holds it too: the circle is found again only
  // once a third of the corners it was found for are gone.
  Vec2 centre = p.centre;
  double reach = p.reach;
  int circled = n;
  const Polygon &qo = q.outline;
  const int first = order == ClipOrder::facing ? facing_edge(qo, q.centre, p.centre) : 0;
  for (int step = 0, e = first; step < qo.n && n > 0; step++, e = e + 1 == qo.n ? 0 : e + 1) {
    const Vec2 a = qo.v[e], b = qo.v[e + 1 == qo.n ? 0 : e + 1];
    if (wholly_inside(centre, reach, a, b)) {
      start = start + 1 == n ? 0 : start + 1;
      continue;
    }
    n = clip_half_plane(buf[cur], lab[cur], n, start, a, b, e, buf[1 - cur], lab[1 - cur]);
    cur = 1 - cur;
    start = 0;
    if (3 * n <= 2 * circled) {
      enclosing_circle(buf[cur], n, centre, reach);
      circled = n;
    }
  }
  // drop the edges of zero length (within round-off of the shapes' size): a
  // corner that touches the other outline leaves one, labelled with the
  // other polygon, which would count the touch as two crossings
  if (n == 0) return o;
  const double tol = 1e-12 * (p.size + q.size);
  o.n = 0;
  for (int step = 0; step < n; step++) {
    const int i = (start + step) % n, next = (start + step + 1) % n;
    if (norm(buf[cur][next] - buf[cur][i]) <= tol) continue;
    o.v[o.n] = buf[cur][i];
    o.leaving[o.n++] = lab[cur][i];
  }
  measure_overlap(o);
  return o;
}

inline Overlap overlap(const Polygon &p, const Polygon &q, ClipOrder order = ClipOrder::ordered)
{
  return overlap(prepared(p), prepared(q), order);
}

}    // namespace PolygonContact

#endif
