// Shapes the polygon kernels' native tests share.

#ifndef GRANULAR_AVALANCHES_TEST_POLYGON_SHAPES_H
#define GRANULAR_AVALANCHES_TEST_POLYGON_SHAPES_H

#include "polygon_overlap.h"

#include <cmath>

// the regular n-gon of circumradius `radius` about `centre`, its first corner at angle `phase`
inline PolygonContact::Polygon regular(int n, double radius, PolygonContact::Vec2 centre, double phase)
{
  PolygonContact::Polygon p;
  p.n = n;
  for (int i = 0; i < n; i++) {
    const double a = phase + 2.0 * M_PI * i / n;
    p.v[i] = {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
  }
  return p;
}

#endif
