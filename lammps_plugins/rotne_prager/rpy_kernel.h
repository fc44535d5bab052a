/* Rotne-Prager-Yamakawa translational mobility, free space and above a wall.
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

#ifndef GRANULAR_AVALANCHES_RPY_KERNEL_H
#define GRANULAR_AVALANCHES_RPY_KERNEL_H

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

// Structure-of-arrays copy of a free-space system for the vectorised loop.
struct Columns {
  std::vector<double> x, y, z, a, fx, fy, fz;
  explicit Columns(const System &s)
  {
    for (auto *c : {&x, &y, &z, &a, &fx, &fy, &fz}) c->resize(s.n);
    for (int j = 0; j < s.n; j++) {
      x[j] = s.x[3 * j];
      y[j] = s.x[3 * j + 1];
      z[j] = s.x[3 * j + 2];
      a[j] = s.a[j];
      fx[j] = s.f[3 * j];
      fy[j] = s.f[3 * j + 1];
      fz[j] = s.f[3 * j + 2];
    }
  }
};

// Far-field RPY sum over j in [begin, end) for a target at (xi, yi, zi) of
// radius ai, skipping (weight 0) every pair closer than a_i + a_j, the
// target itself included. Branch-free, so the compiler vectorises it.
inline void far_sum(const Columns &c, int begin, int end, double xi, double yi, double zi,
                    double ai, double mu, double *vi)
{
  const double k = 1.0 / (8.0 * PI * mu);
  const double ai2 = ai * ai;
  double vx = 0.0, vy = 0.0, vz = 0.0;
  const double *X = c.x.data(), *Y = c.y.data(), *Z = c.z.data(), *A = c.a.data();
  const double *FX = c.fx.data(), *FY = c.fy.data(), *FZ = c.fz.data();
#pragma omp simd reduction(+ : vx, vy, vz)
  for (int j = begin; j < end; j++) {
    const double dx = xi - X[j], dy = yi - Y[j], dz = zi - Z[j];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double sum = ai + A[j];
    const bool near = r2 <= sum * sum;
    const double inv_r2 = 1.0 / (near ? 1.0 : r2);
    const double inv_r = std::sqrt(inv_r2);
    const double s2 = (ai2 + A[j] * A[j]) * inv_r2;
    const double pre = near ? 0.0 : k * inv_r;
    const double c_id = pre * (1.0 + s2 / 3.0);
    const double c_rr = pre * (1.0 - s2) * inv_r2 * (dx * FX[j] + dy * FY[j] + dz * FZ[j]);
    vx += c_id * FX[j] + c_rr * dx;
    vy += c_id * FY[j] + c_rr * dy;
    vz += c_id * FZ[j] + c_rr * dz;
  }
  vi[0] += vx;
  vi[1] += vy;
  vi[2] += vz;
}

// The pairs far_sum skips: overlapping neighbours (exact Zuk blocks); i itself is left out.
inline void near_sum(const System &s, const Columns &c, int begin, int end, int i, double *vi)
{
  const double xi = c.x[i], yi = c.y[i], zi = c.z[i], ai = c.a[i];
  for (int j = begin; j < end; j++) {
    const double dx = xi - c.x[j], dy = yi - c.y[j], dz = zi - c.z[j];
    const double sum = ai + c.a[j];
    if (j == i || dx * dx + dy * dy + dz * dz > sum * sum) continue;
    pair_block(s, i, j).apply_add(s.f + 3 * j, vi);
  }
}

// Wall-mode sum over j in [begin, end) (j in ``js`` when given) for target i,
// in the same branch-light form as far_sum: the regularised heights H and
// damping factors B are precomputed; pairs closer than a_i + a_j (and i
// itself) get weight 0 and are added exactly by the caller.
struct WallColumns {
  std::vector<double> h, damp;
  explicit WallColumns(const System &s) : h(s.n), damp(s.n)
  {
    for (int j = 0; j < s.n; j++) wall_height(s, j, h[j], damp[j]);
  }
};

inline void wall_far_sum(const System &s, const Columns &c, const WallColumns &w, int i,
                         const int *js, int count, double *vi)
{
  const double ai = c.a[i], ai2 = ai * ai, hi = w.h[i], bi = w.damp[i];
  const double xi = c.x[i], yi = c.y[i];
  const double k_free = 1.0 / (8.0 * PI * s.mu);
  double vx = 0.0, vy = 0.0, vz = 0.0;
#pragma omp simd reduction(+ : vx, vy, vz)
  for (int q = 0; q < count; q++) {
    const int j = js[q];
    const double aj = c.a[j], hj = w.h[j];
    const double dx = xi - c.x[j], dy = yi - c.y[j], dz = hi - hj;
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double sum = ai + aj;
    const bool skip = r2 <= sum * sum;
    const double fx = c.fx[j], fy = c.fy[j], fz = c.fz[j];
    // free-space part at the regularised heights
    const double inv_r2 = 1.0 / (skip ? 1.0 : r2);
    const double inv_r = std::sqrt(inv_r2);
    const double s2 = (ai2 + aj * aj) * inv_r2;
    const double pre = k_free * inv_r;
    const double c_id = pre * (1.0 + s2 / 3.0);
    const double c_rr = pre * (1.0 - s2) * inv_r2 * (dx * fx + dy * fy + dz * fz);
    double ux = c_id * fx + c_rr * dx, uy = c_id * fy + c_rr * dy, uz = c_id * fz + c_rr * dz;
    // Swan-Brady image correction (see wall_pair_correction)
    const double a = std::sqrt(0.5 * (ai2 + aj * aj)), inva = 1.0 / a;
    const double rz = (hi + hj) * inva;
    const WallFactors wf = wall_factors(dx * inva, dy * inva, rz, hj * inva / rz);
    const double ex = wf.ex, ey = wf.ey, ez = wf.ez;
    const double f1 = wf.f1, f2 = wf.f2, f3 = wf.f3, f4 = wf.f4, f5 = wf.f5;
    const double kw = k_free * inva;
    const double ef = ex * fx + ey * fy + ez * fz;
    ux += kw * (f1 * fx + f2 * ex * ef + f3 * ex * fz);
    uy += kw * (f1 * fy + f2 * ey * ef + f3 * ey * fz);
    uz += kw * (f1 * fz + f2 * ez * ef + f4 * (ex * fx + ey * fy) + (f3 * ez + f4 * ez + f5) * fz);
    const double scale = skip ? 0.0 : bi * w.damp[j];
    vx += scale * ux;
    vy += scale * uy;
    vz += scale * uz;
  }
  vi[0] += vx;
  vi[1] += vy;
  vi[2] += vz;
}

// Uniform cells of side >= rc over the particles, for the cutoff method:
// the pairs within rc of a particle lie in its own and the 26 adjacent cells.
// Cells are visited in a fixed order, so every rank sums in the same order.
class CellGrid {
 public:
  CellGrid(const System &s, double rc)
  {
    for (int d = 0; d < 3; d++) lo[d] = hi[d] = s.n ? s.x[d] : 0.0;
    for (int i = 0; i < s.n; i++)
      for (int d = 0; d < 3; d++) {
        lo[d] = std::min(lo[d], s.x[3 * i + d]);
        hi[d] = std::max(hi[d], s.x[3 * i + d]);
      }
    long total = 1;
    for (int d = 0; d < 3; d++) {
      dims[d] = std::max(1, static_cast<int>((hi[d] - lo[d]) / rc));
      // keep the cell count bounded: wider cells are still correct
      while (total * dims[d] > 4L * s.n + 64 && dims[d] > 1) dims[d] /= 2;
      total *= dims[d];
      side[d] = dims[d] > 1 ? (hi[d] - lo[d]) / dims[d] : INFINITY;
    }
    head.assign(total, -1);
    next.assign(s.n, -1);
    for (int i = s.n - 1; i >= 0; i--) {    // lists in increasing particle order
      const long c = cell_of(s.x + 3 * i);
      next[i] = head[c];
      head[c] = i;
    }
  }

  template <class Visit> void for_neighbours(const double *x, Visit visit) const
  {
    int c[3];
    for (int d = 0; d < 3; d++) c[d] = index(x, d);
    for (int a = std::max(0, c[0] - 1); a <= std::min(dims[0] - 1, c[0] + 1); a++)
      for (int b = std::max(0, c[1] - 1); b <= std::min(dims[1] - 1, c[1] + 1); b++)
        for (int e = std::max(0, c[2] - 1); e <= std::min(dims[2] - 1, c[2] + 1); e++)
          for (int j = head[(static_cast<long>(a) * dims[1] + b) * dims[2] + e]; j >= 0; j = next[j])
            visit(j);
  }

 private:
  double lo[3], hi[3], side[3];
  int dims[3];
  std::vector<int> head, next;

  int index(const double *x, int d) const
  {
    if (dims[d] == 1) return 0;
    return std::min(dims[d] - 1, std::max(0, static_cast<int>((x[d] - lo[d]) / side[d])));
  }
  long cell_of(const double *x) const
  {
    return (static_cast<long>(index(x, 0)) * dims[1] + index(x, 1)) * dims[2] + index(x, 2);
  }
};

// v_rows[k] = sum_j M_ij f_j for the rows i = rows[k], over every j.
inline void product_list(const System &s, const int *rows, int count, double *v)
{
  if (!s.wall) {
    const Columns c(s);
    for (int k = 0; k < count; k++) {
      const int i = rows[k];
      double vi[3] = {0.0, 0.0, 0.0};
      self_block(s, i).apply_add(s.f + 3 * i, vi);
      far_sum(c, 0, s.n, c.x[i], c.y[i], c.z[i], c.a[i], s.mu, vi);
      near_sum(s, c, 0, s.n, i, vi);
      for (int d = 0; d < 3; d++) v[3 * k + d] = vi[d];
    }
    return;
  }
  // above a wall: candidates j (all, or those within the cutoff), a
  // vectorised sum over the separated ones, exact blocks for the overlapping
  const Columns c(s);
  const WallColumns w(s);
  const double cut2 = s.cutoff > 0.0 ? s.cutoff * s.cutoff : 0.0;
  const CellGrid *grid = s.cutoff > 0.0 ? new CellGrid(s, s.cutoff) : nullptr;
  std::vector<int> candidates;
  candidates.reserve(s.n);
  for (int k = 0; k < count; k++) {
    const int i = rows[k];
    candidates.clear();
    if (grid) {
      grid->for_neighbours(s.x + 3 * i, [&](int j) {
        const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
        if (dx * dx + dy * dy + dz * dz <= cut2) candidates.push_back(j);
      });
    } else {
      for (int j = 0; j < s.n; j++) candidates.push_back(j);
    }
    double vi[3] = {0.0, 0.0, 0.0};
    self_block(s, i).apply_add(s.f + 3 * i, vi);
    wall_far_sum(s, c, w, i, candidates.data(), static_cast<int>(candidates.size()), vi);
    for (int j : candidates) {    // overlapping pairs exactly (at the regularised heights)
      const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = w.h[i] - w.h[j];
      const double sum = c.a[i] + c.a[j];
      if (j == i || dx * dx + dy * dy + dz * dz > sum * sum) continue;
      pair_block(s, i, j).apply_add(s.f + 3 * j, vi);
    }
    for (int d = 0; d < 3; d++) v[3 * k + d] = vi[d];
  }
  delete grid;
}

// rows [first, last)
inline void product_rows(const System &s, int first, int last, double *v)
{
  std::vector<int> rows(last - first);
  for (int i = first; i < last; i++) rows[i - first] = i;
  product_list(s, rows.data(), last - first, v);
}

// Free-space product using M_ji = M_ij: rows i = rank, rank + nranks, ...
// each visit the pairs j > i once and add to both v_i and v_j, so nranks
// ranks share the n^2/2 pair evaluations; v (3n, zeroed by the caller) holds
// this rank's part of every row, to be summed over ranks.
inline void product_symmetric(const System &s, int rank, int nranks, double *v)
{
  const Columns c(s);
  const int n = s.n;
  std::vector<double> ux(n, 0.0), uy(n, 0.0), uz(n, 0.0);
  std::vector<unsigned char> near(n, 0);
  const double k = 1.0 / (8.0 * PI * s.mu);
  const double *X = c.x.data(), *Y = c.y.data(), *Z = c.z.data(), *A = c.a.data();
  const double *FX = c.fx.data(), *FY = c.fy.data(), *FZ = c.fz.data();
  double *UX = ux.data(), *UY = uy.data(), *UZ = uz.data();
  unsigned char *NEAR = near.data();
  for (int i = rank; i < n; i += nranks) {
    const double xi = X[i], yi = Y[i], zi = Z[i], ai = A[i], ai2 = ai * ai;
    const double fxi = FX[i], fyi = FY[i], fzi = FZ[i];
    double vx = 0.0, vy = 0.0, vz = 0.0;
    int any_near = 0;
#pragma omp simd reduction(+ : vx, vy, vz, any_near)
    for (int j = i + 1; j < n; j++) {
      const double dx = xi - X[j], dy = yi - Y[j], dz = zi - Z[j];
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double sum = ai + A[j];
      const bool is_near = r2 <= sum * sum;
      NEAR[j] = is_near;
      any_near += is_near;
      const double inv_r2 = 1.0 / (is_near ? 1.0 : r2);
      const double inv_r = std::sqrt(inv_r2);
      const double s2 = (ai2 + A[j] * A[j]) * inv_r2;
      const double pre = is_near ? 0.0 : k * inv_r;
      const double c_id = pre * (1.0 + s2 / 3.0);
      const double c_rr = pre * (1.0 - s2) * inv_r2;
      const double pj = c_rr * (dx * FX[j] + dy * FY[j] + dz * FZ[j]);
      const double pi = c_rr * (dx * fxi + dy * fyi + dz * fzi);
      vx += c_id * FX[j] + pj * dx;
      vy += c_id * FY[j] + pj * dy;
      vz += c_id * FZ[j] + pj * dz;
      UX[j] += c_id * fxi + pi * dx;
      UY[j] += c_id * fyi + pi * dy;
      UZ[j] += c_id * fzi + pi * dz;
    }
    double vi[3] = {vx, vy, vz};
    self_block(s, i).apply_add(s.f + 3 * i, vi);
    if (any_near) {
      for (int j = i + 1; j < n; j++) {
        if (!NEAR[j]) continue;
        const Block b = pair_block(s, i, j);    // symmetric in free space
        b.apply_add(s.f + 3 * j, vi);
        double vj[3] = {0.0, 0.0, 0.0};
        b.apply_transpose_add(s.f + 3 * i, vj);
        UX[j] += vj[0];
        UY[j] += vj[1];
        UZ[j] += vj[2];
      }
    }
    UX[i] += vi[0];
    UY[i] += vi[1];
    UZ[i] += vi[2];
  }
  for (int j = 0; j < n; j++) {
    v[3 * j] = ux[j];
    v[3 * j + 1] = uy[j];
    v[3 * j + 2] = uz[j];
  }
}

// Largest diagonal entry of any self block: the stiffest mode of explicit Euler.
inline double max_self_mobility(const System &s)
{
  double m = 0.0;
  for (int i = 0; i < s.n; i++) {
    const Block b = self_block(s, i);
    m = std::max({m, b.m[0], b.m[4], b.m[8]});
  }
  return m;
}

}    // namespace RPY

#endif
