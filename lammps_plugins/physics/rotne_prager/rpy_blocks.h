/* Rotne-Prager-Yamakawa translational mobility, free space and above a wall:
 * the 3x3 blocks M_ij and M_ii (rpy_products.h sums them into M f).
 * No LAMMPS types: tested alone and through fix rotne/prager.
 *
 * Free space, unequal radii: Zuk, Wajnryb, Mizerski & Szymczak (2014),
 * J. Fluid Mech. 741 R5, eqs. for the translational block:
 *   r > a_i + a_j:          M = [(1 + (a_i^2+a_j^2)/(3r^2)) I + (1 - (a_i^2+a_j^2)/r^2) rr] / (8 pi mu r)
 *   |a_i-a_j| < r <= a_i+a_j: M = [(16 r^3 (a_i+a_j) - ((a_i-a_j)^2 + 3r^2)^2)/(32 r^3) I
 *                                 + 3((a_i-a_j)^2 - r^2)^2/(32 r^3) rr] / (6 pi mu a_i a_j)
 *   r <= |a_i-a_j|:         M = I / (6 pi mu max(a_i, a_j))
 * For equal radii and r > 2a this is study 000's u_i(j).
 *
 * Above a no-slip plane: the Rotne-Prager-Blake correction of Swan & Brady
 * (2007), Phys. Fluids 19, 113306, in the form used by the
 * RigidMultiblobsWall / libMobility kernels (Balboa Usabiaga, Donev et al.).
 * Self term (h = height of the centre above the wall):
 *   mu_par  = [1 - 9/16 (a/h) + 1/8 (a/h)^3 - 1/16 (a/h)^5] / (6 pi mu a)
 *   mu_perp = [1 - 9/8  (a/h) + 1/2 (a/h)^3 - 1/8  (a/h)^5] / (6 pi mu a)
 * The pair correction is written for equal radii; for unequal ones it uses
 * a_ij = sqrt((a_i^2 + a_j^2)/2), which matches the free-space a^2 terms.
 * Heights below a are regularised as those kernels do: the height is raised
 * to a and the block is scaled by B_i B_j with B = h/a, which keeps M
 * positive definite down to contact with the wall.
 */

#ifndef GRANULAR_AVALANCHES_RPY_BLOCKS_H
#define GRANULAR_AVALANCHES_RPY_BLOCKS_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace RPY {

constexpr double PI = 3.14159265358979323846;

// 3x3 block, row-major
struct Block {
  double m[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  void apply_add(const double *f, double *v) const
  {
    v[0] += m[0] * f[0] + m[1] * f[1] + m[2] * f[2];
    v[1] += m[3] * f[0] + m[4] * f[1] + m[5] * f[2];
    v[2] += m[6] * f[0] + m[7] * f[1] + m[8] * f[2];
  }
  void apply_transpose_add(const double *f, double *v) const
  {
    v[0] += m[0] * f[0] + m[3] * f[1] + m[6] * f[2];
    v[1] += m[1] * f[0] + m[4] * f[1] + m[7] * f[2];
    v[2] += m[2] * f[0] + m[5] * f[1] + m[8] * f[2];
  }
};

inline double self_mobility(double a, double mu)
{
  return 1.0 / (6.0 * PI * mu * a);
}

// identity and rr coefficients of the free-space pair block (Zuk et al. 2014)
inline void free_pair_coefficients(double r, double ai, double aj, double mu, double &c_id,
                                   double &c_rr)
{
  const double sum = ai + aj, diff = ai - aj;
  if (r > sum) {
    const double s2 = (ai * ai + aj * aj) / (r * r);
    const double pre = 1.0 / (8.0 * PI * mu * r);
    c_id = pre * (1.0 + s2 / 3.0);
    c_rr = pre * (1.0 - s2);
  } else if (r > std::fabs(diff)) {
    const double pre = 1.0 / (6.0 * PI * mu * ai * aj);
    const double r3 = r * r * r;
    const double t = diff * diff + 3.0 * r * r;
    const double u = diff * diff - r * r;
    c_id = pre * (16.0 * r3 * sum - t * t) / (32.0 * r3);
    c_rr = pre * 3.0 * u * u / (32.0 * r3);
  } else {
    c_id = self_mobility(std::max(ai, aj), mu);
    c_rr = 0.0;
  }
}

// free-space block for separation d = x_i - x_j
inline Block free_pair(const double *d, double ai, double aj, double mu)
{
  const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  double c_id, c_rr;
  free_pair_coefficients(r, ai, aj, mu, c_id, c_rr);
  Block b;
  if (c_rr != 0.0) {
    const double inv2 = 1.0 / (r * r);
    for (int p = 0; p < 3; p++)
      for (int q = 0; q < 3; q++) b.m[3 * p + q] = c_rr * d[p] * d[q] * inv2;
  }
  b.m[0] += c_id;
  b.m[4] += c_id;
  b.m[8] += c_id;
  return b;
}

// Swan-Brady self block above the wall, for height h >= a (diagonal)
inline Block wall_self(double h, double a, double mu)
{
  const double s = a / h, s3 = s * s * s, s5 = s3 * s * s;
  const double m0 = self_mobility(a, mu);
  Block b;
  b.m[0] = b.m[4] = m0 * (1.0 - 9.0 / 16.0 * s + s3 / 8.0 - s5 / 16.0);
  b.m[8] = m0 * (1.0 - 9.0 / 8.0 * s + s3 / 2.0 - s5 / 8.0);
  return b;
}

// Swan-Brady image factors for a pair at (rx, ry, rz) = (x_i - x_j, y_i - y_j,
// h_i + h_j) / a from j's image, h_hat = h_j / (h_i + h_j); the correction
// block, in units of 1/(8 pi mu a), is assembled from these in wall_pair_correction.
struct WallFactors {
  double ex, ey, ez, f1, f2, f3, f4, f5;
};

inline WallFactors wall_factors(double rx, double ry, double rz, double h_hat)
{
  WallFactors w;
  const double invR = 1.0 / std::sqrt(rx * rx + ry * ry + rz * rz);
  w.ex = rx * invR;
  w.ey = ry * invR;
  w.ez = rz * invR;
  const double invR3 = invR * invR * invR, invR5 = invR3 * invR * invR;
  const double ez2 = w.ez * w.ez;
  w.f1 = -(3.0 * (1.0 + 2.0 * h_hat * (1.0 - h_hat) * ez2) * invR + 2.0 * (1.0 - 3.0 * ez2) * invR3
           - 2.0 * (1.0 - 5.0 * ez2) * invR5) / 3.0;
  w.f2 = -(3.0 * (1.0 - 6.0 * h_hat * (1.0 - h_hat) * ez2) * invR - 6.0 * (1.0 - 5.0 * ez2) * invR3
           + 10.0 * (1.0 - 7.0 * ez2) * invR5) / 3.0;
  w.f3 = w.ez * (3.0 * h_hat * (1.0 - 6.0 * (1.0 - h_hat) * ez2) * invR
                 - 6.0 * (1.0 - 5.0 * ez2) * invR3 + 10.0 * (2.0 - 7.0 * ez2) * invR5) * 2.0 / 3.0;
  w.f4 = w.ez * (3.0 * h_hat * invR - 10.0 * invR5) * 2.0 / 3.0;
  w.f5 = -(3.0 * h_hat * h_hat * ez2 * invR + 3.0 * ez2 * invR3 + (2.0 - 15.0 * ez2) * invR5)
      * 4.0 / 3.0;
  return w;
}

// Swan-Brady wall correction of the pair block (added to the free-space block).
// d = x_i - x_j, hi and hj heights above the wall (>= a), a the pair radius.
inline Block wall_pair_correction(const double *d, double hi, double hj, double a, double mu)
{
  const double inva = 1.0 / a;
  const double rz = (hi + hj) * inva;    // to the image of j
  const WallFactors w = wall_factors(d[0] * inva, d[1] * inva, rz, hj * inva / rz);
  const double pre = 1.0 / (8.0 * PI * mu * a);
  Block b;
  b.m[0] = pre * (w.f1 + w.f2 * w.ex * w.ex);
  b.m[1] = pre * (w.f2 * w.ex * w.ey);
  b.m[2] = pre * (w.f2 * w.ex * w.ez + w.f3 * w.ex);
  b.m[3] = pre * (w.f2 * w.ey * w.ex);
  b.m[4] = pre * (w.f1 + w.f2 * w.ey * w.ey);
  b.m[5] = pre * (w.f2 * w.ey * w.ez + w.f3 * w.ey);
  b.m[6] = pre * (w.f2 * w.ez * w.ex + w.f4 * w.ex);
  b.m[7] = pre * (w.f2 * w.ez * w.ey + w.f4 * w.ey);
  b.m[8] = pre * (w.f1 + w.f2 * w.ez * w.ez + w.f3 * w.ez + w.f4 * w.ez + w.f5);
  return b;
}

// Problem description shared by the products below.
struct System {
  int n = 0;
  const double *x = nullptr;    // 3n positions
  const double *a = nullptr;    // n radii
  const double *f = nullptr;    // 3n forces
  double mu = 1.0;
  bool wall = false;
  double wall_z = 0.0;
  double cutoff = 0.0;    // > 0: pairs farther apart are skipped (wall mode only)
};

// Regularised height and damping factor of particle i above the wall.
inline void wall_height(const System &s, int i, double &h, double &damp)
{
  const double raw = s.x[3 * i + 2] - s.wall_z;
  if (raw >= s.a[i]) {
    h = raw;
    damp = 1.0;
  } else {
    h = s.a[i];
    damp = raw > 0.0 ? raw / s.a[i] : 0.0;
  }
}

// Block M_ij (i != j) of the system.
inline Block pair_block(const System &s, int i, int j)
{
  const double d[3] = {s.x[3 * i] - s.x[3 * j], s.x[3 * i + 1] - s.x[3 * j + 1],
                       s.x[3 * i + 2] - s.x[3 * j + 2]};
  if (!s.wall) return free_pair(d, s.a[i], s.a[j], s.mu);
  double hi, hj, bi, bj;
  wall_height(s, i, hi, bi);
  wall_height(s, j, hj, bj);
  const double dr[3] = {d[0], d[1], hi - hj};    // with the regularised heights
  Block b = free_pair(dr, s.a[i], s.a[j], s.mu);
  const double a_pair = std::sqrt(0.5 * (s.a[i] * s.a[i] + s.a[j] * s.a[j]));
  const Block c = wall_pair_correction(dr, hi, hj, a_pair, s.mu);
  for (int k = 0; k < 9; k++) b.m[k] = bi * bj * (b.m[k] + c.m[k]);
  return b;
}

inline Block self_block(const System &s, int i)
{
  if (!s.wall) {
    Block b;
    b.m[0] = b.m[4] = b.m[8] = self_mobility(s.a[i], s.mu);
    return b;
  }
  double h, damp;
  wall_height(s, i, h, damp);
  Block b = wall_self(h, s.a[i], s.mu);
  for (int k = 0; k < 9; k++) b.m[k] *= damp * damp;
  return b;
}

}    // namespace RPY

#endif
