// Stand-alone checks of the RPY blocks (rpy_blocks.h) against closed forms:
// the Stokes self mobility, Zuk et al. (2014) for far, overlapping and
// contained pairs, the continuity of its branches at contact, the symmetry
// M_ij = M_ji^T, and the Swan-Brady self mobility above a wall at h = 2a.

#include "native_test.h"
#include "rpy_blocks.h"

#include <cmath>

using namespace RPY;
using NativeTest::check;
using NativeTest::close;

int main()
{
  check(close(self_mobility(2.0, 3.0), 1.0 / (36.0 * PI), 1e-15), "self mobility 1/(6 pi mu a)");

  // r > a_i + a_j: [(1 + (a_i^2+a_j^2)/(3r^2)) I + (1 - (a_i^2+a_j^2)/r^2) rr] / (8 pi mu r)
  const double far[3] = {4.0, 0.0, 0.0};
  Block b = free_pair(far, 1.0, 1.0, 1.0);
  check(close(b.m[0], (1.0 + 1.0 / 24.0 + 7.0 / 8.0) / (32.0 * PI), 1e-15), "far pair: M_xx along r");
  check(close(b.m[4], (1.0 + 1.0 / 24.0) / (32.0 * PI), 1e-15) && b.m[1] == 0.0, "far pair: M_yy across r");

  // |a_i - a_j| < r <= a_i + a_j, equal radii a = 1 at r = 1: (23/32 I + 3/32 rr) / (6 pi)
  const double near[3] = {0.0, 1.0, 0.0};
  b = free_pair(near, 1.0, 1.0, 1.0);
  check(close(b.m[4], (26.0 / 32.0) / (6.0 * PI), 1e-14), "overlapping pair: along r");
  check(close(b.m[0], (23.0 / 32.0) / (6.0 * PI), 1e-14), "overlapping pair: across r");

  // r <= |a_i - a_j|: the larger sphere's self mobility
  b = free_pair(near, 3.0, 1.0, 1.0);
  check(close(b.m[0], 1.0 / (18.0 * PI), 1e-15) && close(b.m[4], 1.0 / (18.0 * PI), 1e-15),
        "contained pair: I / (6 pi mu max(a_i, a_j))");

  // the far and overlap branches meet at contact
  const double outside[3] = {1.5 * (1 + 1e-12), 0.0, 0.0}, inside[3] = {1.5 * (1 - 1e-12), 0.0, 0.0};
  const Block bo = free_pair(outside, 1.0, 0.5, 1.0), bi = free_pair(inside, 1.0, 0.5, 1.0);
  check(close(bo.m[0], bi.m[0], 1e-9) && close(bo.m[4], bi.m[4], 1e-9), "branches continuous at r = a_i + a_j");

  // M_ij = M_ji^T for unequal radii, free space and above a wall
  const double x[6] = {0.0, 0.0, 3.0, 1.2, -0.7, 4.1}, a[2] = {1.0, 0.6};
  for (int wall = 0; wall < 2; wall++) {
    System s;
    s.n = 2;
    s.x = x;
    s.a = a;
    s.wall = wall == 1;
    const Block ij = pair_block(s, 0, 1), ji = pair_block(s, 1, 0);
    bool symmetric = true;
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++) symmetric &= close(ij.m[3 * p + q], ji.m[3 * q + p], 1e-13, 1e-16);
    check(symmetric, wall ? "M_ij = M_ji^T above the wall" : "M_ij = M_ji^T in free space");
  }

  // Swan & Brady (2007) self mobility at h = 2a
  const Block w = wall_self(2.0, 1.0, 1.0);
  check(close(w.m[0], (1.0 - 9.0 / 32.0 + 1.0 / 64.0 - 1.0 / 512.0) / (6.0 * PI), 1e-15),
        "wall self: mu_par at h = 2a");
  check(close(w.m[8], (1.0 - 9.0 / 16.0 + 1.0 / 16.0 - 1.0 / 256.0) / (6.0 * PI), 1e-15),
        "wall self: mu_perp at h = 2a");
  return NativeTest::finish();
}
