/* Products v = M f of the RPY mobility (rpy_blocks.h): rows by direct sums
 * (vectorised far field, exact near field), wall mode with a cutoff on a
 * cell grid, and the symmetric free-space sum that ranks share. No LAMMPS
 * types. The method a caller names is dispatched by RPY::product
 * (rpy_method.h), the one numbering of the fix and the C API. */

#ifndef GRANULAR_AVALANCHES_RPY_PRODUCTS_H
#define GRANULAR_AVALANCHES_RPY_PRODUCTS_H

#include "rpy_blocks.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace RPY {

// s2 / 3 as a product: a division is the costliest operation of the far-field
// loops (with the square root), and without -freciprocal-math the compiler
// keeps x / 3.0 as one. The product differs from the quotient by at most an ulp.
constexpr double THIRD = 1.0 / 3.0;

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
    const double c_id = pre * (1.0 + s2 * THIRD);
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
    const double c_id = pre * (1.0 + s2 * THIRD);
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

// Squared distance with its rounding pinned by explicit fmas: the vectorised
// far pass and the grid's near pass must take the same pairs as overlapping,
// and the compiler is otherwise free to contract the two loops differently.
inline double squared_distance(double dx, double dy, double dz)
{
  return std::fma(dz, dz, std::fma(dy, dy, dx * dx));
}

// Free-space product using M_ji = M_ij: rows i = rank, rank + nranks, ...
// each visit the pairs j > i once and add to both v_i and v_j, so nranks
// ranks share the n^2/2 pair evaluations; the result (3n) holds this rank's
// part of every row, to be summed over ranks.
//
// Far pass: the separated pairs (r > a_i + a_j) by the Zuk et al. far-field
// block, branch-free so that it vectorises, overlapping pairs weighted 0;
// the common factor 1/(8 pi mu) is applied once afterwards. Planar: every
// particle at one height with no vertical force (the 2-D monolayer of study
// 000's model I), so the z terms vanish; the sums are the 3-D ones with
// dz = fz = 0, at less arithmetic per pair. u* hold the sums of the far pass.
template <bool Planar> void far_pass_symmetric(const Columns &c, int rank, int nranks, double *UX,
                                               double *UY, double *UZ)
{
  const int n = static_cast<int>(c.x.size());
  std::vector<double> a2(n);
  for (int j = 0; j < n; j++) a2[j] = c.a[j] * c.a[j];
  const double *X = c.x.data(), *Y = c.y.data(), *Z = c.z.data(), *A = c.a.data(), *A2 = a2.data();
  const double *FX = c.fx.data(), *FY = c.fy.data(), *FZ = c.fz.data();
  for (int i = rank; i < n; i += nranks) {
    const double xi = X[i], yi = Y[i], zi = Z[i], ai = A[i], ai2 = A2[i];
    const double fxi = FX[i], fyi = FY[i], fzi = FZ[i];
    double vx = 0.0, vy = 0.0, vz = 0.0;
#pragma omp simd reduction(+ : vx, vy, vz)
    for (int j = i + 1; j < n; j++) {
      const double dx = xi - X[j], dy = yi - Y[j], dz = Planar ? 0.0 : zi - Z[j];
      const double r2 = Planar ? std::fma(dy, dy, dx * dx) : squared_distance(dx, dy, dz);
      const double sum = ai + A[j];
      const bool far = r2 > sum * sum;
      // 1/r2 and 1/r (r2 := 1 where the pair is not far, then weight 0)
      const double inv_r2 = 1.0 / (far ? r2 : 1.0);
      const double inv_r = far ? std::sqrt(inv_r2) : 0.0;
      // c_id = (1 + s2/3)/r and c_rr = (1 - s2)/r^3 with s2 = (a_i^2 + a_j^2)/r^2
      const double s2 = (ai2 + A2[j]) * inv_r2;
      const double c_id = inv_r * std::fma(s2, THIRD, 1.0);
      const double inv_r3 = inv_r * inv_r2;
      const double c_rr = inv_r3 - inv_r3 * s2;
      const double pj = c_rr * (Planar ? dx * FX[j] + dy * FY[j] : dx * FX[j] + dy * FY[j] + dz * FZ[j]);
      const double pi = c_rr * (Planar ? dx * fxi + dy * fyi : dx * fxi + dy * fyi + dz * fzi);
      vx += c_id * FX[j] + pj * dx;
      vy += c_id * FY[j] + pj * dy;
      UX[j] += c_id * fxi + pi * dx;
      UY[j] += c_id * fyi + pi * dy;
      if (!Planar) {
        vz += c_id * FZ[j] + pj * dz;
        UZ[j] += c_id * fzi + pi * dz;
      }
    }
    UX[i] += vx;
    UY[i] += vy;
    UZ[i] += vz;
  }
}

// The pairs the far pass weighted 0 (r <= a_i + a_j, j > i) by their exact
// blocks, and the self blocks, for this rank's rows. They are found on a cell
// grid of side 2 max a rather than by a second sweep over every j > i, which
// took a third of the product at N = 2000 (bench_rotne_prager): in a dense
// layer nearly every particle has an overlapping neighbour.
inline void add_near_and_self(const System &s, int rank, int nranks, double *UX, double *UY, double *UZ)
{
  double amax = 0.0;
  for (int j = 0; j < s.n; j++) amax = std::max(amax, s.a[j]);
  // the margin keeps every overlapping pair within adjacent cells despite
  // the rounding of the cell index
  const CellGrid grid(s, 2.0 * amax * (1.0 + 1e-9));
  for (int i = rank; i < s.n; i += nranks) {
    const double *xi = s.x + 3 * i;
    double vi[3] = {0.0, 0.0, 0.0};
    self_block(s, i).apply_add(s.f + 3 * i, vi);
    grid.for_neighbours(xi, [&](int j) {
      if (j <= i) return;
      const double *xj = s.x + 3 * j;
      const double sum = s.a[i] + s.a[j];
      if (squared_distance(xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]) > sum * sum) return;    // far: done
      const Block b = pair_block(s, i, j);    // symmetric in free space
      b.apply_add(s.f + 3 * j, vi);
      double vj[3] = {0.0, 0.0, 0.0};
      b.apply_transpose_add(s.f + 3 * i, vj);
      UX[j] += vj[0];
      UY[j] += vj[1];
      UZ[j] += vj[2];
    });
    UX[i] += vi[0];
    UY[i] += vi[1];
    UZ[i] += vi[2];
  }
}

// v (3n): this rank's part of every row of M f (free space), to be summed over ranks.
inline void product_symmetric(const System &s, int rank, int nranks, double *v)
{
  const Columns c(s);
  bool planar = true;
  for (int j = 0; j < s.n && planar; j++) planar = c.z[j] == c.z[0] && c.fz[j] == 0.0;
  std::vector<double> ux(s.n, 0.0), uy(s.n, 0.0), uz(s.n, 0.0);
  if (planar)
    far_pass_symmetric<true>(c, rank, nranks, ux.data(), uy.data(), uz.data());
  else
    far_pass_symmetric<false>(c, rank, nranks, ux.data(), uy.data(), uz.data());
  const double k = 1.0 / (8.0 * PI * s.mu);
  for (int j = 0; j < s.n; j++) {
    ux[j] *= k;
    uy[j] *= k;
    uz[j] *= k;
  }
  add_near_and_self(s, rank, nranks, ux.data(), uy.data(), uz.data());
  for (int j = 0; j < s.n; j++) {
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
