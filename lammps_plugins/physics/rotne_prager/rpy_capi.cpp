// C entry points to the RPY kernels for tests and benchmarks (ctypes), so
// the exact products the fix uses can be compared with pygrpy and numpy.

#include "rpy_method.h"

#include <numeric>
#include <vector>

namespace {
RPY::System make_system(int n, const double *x, const double *a, const double *f, double mu,
                        int wall, double wall_z)
{
  RPY::System s;
  s.n = n;
  s.x = x;
  s.a = a;
  s.f = f;
  s.mu = mu;
  s.wall = wall != 0;
  s.wall_z = wall_z;
  return s;
}
}    // namespace

extern "C" {

// v = M f for all n particles. method: RPY::Method (0 direct, 1 tree with theta,
// 2 cutoff with rc, wall only), or 3: direct using the symmetry of M (free space),
// the path serial and MPI runs of the fix take in free space.
void rpy_product(int n, const double *x, const double *a, const double *f, double mu, int wall,
                 double wall_z, int method, double parameter, double *v)
{
  const RPY::System s = make_system(n, x, a, f, mu, wall, wall_z);
  if (method == 3) {
    for (int k = 0; k < 3 * n; k++) v[k] = 0.0;
    RPY::product_symmetric(s, 0, 1, v);
    return;
  }
  std::vector<int> rows(n);
  std::iota(rows.begin(), rows.end(), 0);
  RPY::product(s, static_cast<RPY::Method>(method), parameter, rows.data(), n, v);
}

// the 3x3 block M_ij (i == j: self block), row-major into out[9]
void rpy_block(int n, const double *x, const double *a, double mu, int wall, double wall_z, int i,
               int j, double *out)
{
  const RPY::System s = make_system(n, x, a, nullptr, mu, wall, wall_z);
  const RPY::Block b = i == j ? RPY::self_block(s, i) : RPY::pair_block(s, i, j);
  for (int k = 0; k < 9; k++) out[k] = b.m[k];
}
}
