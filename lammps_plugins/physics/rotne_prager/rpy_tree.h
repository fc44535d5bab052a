/* Barnes-Hut treecode for the free-space RPY product (no LAMMPS types).
 *
 * For a target i and a cell C far enough away (size / distance < theta, and
 * clear of i by more than the radii), the far-field RPY sum over C,
 *   sum_j M_ij F_j = sum_j O(r_ij) F_j + D(r_ij) (a_i^2 F_j + a_j^2 F_j),
 * with the Oseen tensor O(r) = (I + rr)/(8 pi mu r) and the Faxen term
 * D(r) = (I - 3 rr)/(24 pi mu r^3), is expanded about the cell centroid c:
 * the Oseen part to second order (monopole, dipole and quadrupole moments of
 * the forces), the D part at monopole order (it decays two powers faster). Cells that are
 * too close, and leaves, are summed exactly with RPY::free_pair.
 * Barnes & Hut (1986), Nature 324, 446; the error falls as theta^3.
 */

#ifndef GRANULAR_AVALANCHES_RPY_TREE_H
#define GRANULAR_AVALANCHES_RPY_TREE_H

#include "rpy_products.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace RPY {

class Tree {
 public:
  static constexpr int LEAF = 12;

  Tree(const System &s, double theta) : sys(s), columns(s), theta2(theta * theta)
  {
    order.resize(s.n);
    for (int i = 0; i < s.n; i++) order[i] = i;
    if (s.n == 0) return;
    double lo[3], hi[3];
    for (int d = 0; d < 3; d++) lo[d] = hi[d] = s.x[d];
    for (int i = 1; i < s.n; i++)
      for (int d = 0; d < 3; d++) {
        lo[d] = std::min(lo[d], s.x[3 * i + d]);
        hi[d] = std::max(hi[d], s.x[3 * i + d]);
      }
    double centre[3], half = 0.0;
    for (int d = 0; d < 3; d++) {
      centre[d] = 0.5 * (lo[d] + hi[d]);
      half = std::max(half, 0.5 * (hi[d] - lo[d]));
    }
    build(0, s.n, centre, half * (1.0 + 1e-12) + 1e-300);
    for (auto *col : {&leaf_columns.x, &leaf_columns.y, &leaf_columns.z, &leaf_columns.a,
                      &leaf_columns.fx, &leaf_columns.fy, &leaf_columns.fz})
      col->resize(s.n);
    for (int k = 0; k < s.n; k++) {
      const int j = order[k];
      leaf_columns.x[k] = columns.x[j];
      leaf_columns.y[k] = columns.y[j];
      leaf_columns.z[k] = columns.z[j];
      leaf_columns.a[k] = columns.a[j];
      leaf_columns.fx[k] = columns.fx[j];
      leaf_columns.fy[k] = columns.fy[j];
      leaf_columns.fz[k] = columns.fz[j];
    }
  }

  // v_rows[k] for the rows i = rows[k]: exact near field, expanded far field
  void product_list(const int *rows, int count, double *v) const
  {
    std::vector<int> stack;
    for (int k = 0; k < count; k++) {
      const int i = rows[k];
      double vi[3] = {0.0, 0.0, 0.0};
      self_block(sys, i).apply_add(sys.f + 3 * i, vi);
      const double *xi = sys.x + 3 * i;
      const double ai = sys.a[i];
      stack.assign(1, 0);
      while (!stack.empty()) {
        const Cell &c = cells[stack.back()];
        stack.pop_back();
        const double R[3] = {xi[0] - c.centroid[0], xi[1] - c.centroid[1], xi[2] - c.centroid[2]};
        const double R2 = R[0] * R[0] + R[1] * R[1] + R[2] * R[2];
        const double size = 2.0 * c.half;
        const double clear = std::sqrt(R2) - c.reach - ai;
        if (size * size < theta2 * R2 && clear > 0.0) {
          far_field(c, R, R2, ai, vi);
        } else if (c.leaf) {
          far_sum(leaf_columns, c.begin, c.end, xi[0], xi[1], xi[2], ai, sys.mu, vi);
          for (int k = c.begin; k < c.end; k++) {    // overlapping pairs exactly
            const int j = order[k];
            const double dx = xi[0] - sys.x[3 * j], dy = xi[1] - sys.x[3 * j + 1],
                         dz = xi[2] - sys.x[3 * j + 2];
            const double sum = ai + sys.a[j];
            if (j == i || dx * dx + dy * dy + dz * dz > sum * sum) continue;
            pair_block(sys, i, j).apply_add(sys.f + 3 * j, vi);
          }
        } else {
          for (int q = 0; q < 8; q++)
            if (c.child[q] >= 0) stack.push_back(c.child[q]);
        }
      }
      v[3 * k] = vi[0];
      v[3 * k + 1] = vi[1];
      v[3 * k + 2] = vi[2];
    }
  }

 private:
  struct Cell {
    int begin, end;
    bool leaf;
    int child[8];
    double centre[3], half;
    double centroid[3];
    double reach;        // largest |x_j - centroid| + a_j in the cell
    double force[3];     // sum F_j
    double faxen[3];     // sum a_j^2 F_j
    double dipole[9];    // sum (x_j - centroid)_p F_j,q  at [3p + q]
    double second[27];   // sum dx_c dx_d F_b  at [9c + 3d + b]
  };

  const System &sys;
  Columns columns;
  Columns leaf_columns{System()};    // particles in tree order, for the leaf loops
  double theta2;
  std::vector<int> order;
  std::vector<Cell> cells;

  int build(int begin, int end, const double *centre, double half)
  {
    const int id = static_cast<int>(cells.size());
    cells.push_back(Cell());
    Cell c;
    c.begin = begin;
    c.end = end;
    std::fill(c.child, c.child + 8, -1);
    for (int d = 0; d < 3; d++) c.centre[d] = centre[d];
    c.half = half;
    c.leaf = true;
    summarise(c);
    if (end - begin > LEAF && half > 1e-300) {
      // partition the index range into the eight octants
      std::vector<int> octant(end - begin);
      int count[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (int k = begin; k < end; k++) {
        const double *x = sys.x + 3 * order[k];
        const int o = (x[0] > centre[0]) | ((x[1] > centre[1]) << 1) | ((x[2] > centre[2]) << 2);
        octant[k - begin] = o;
        count[o]++;
      }
      int start[8], fill[8];
      start[0] = begin;
      for (int o = 1; o < 8; o++) start[o] = start[o - 1] + count[o - 1];
      std::copy(start, start + 8, fill);
      std::vector<int> sorted(end - begin);
      for (int k = begin; k < end; k++) sorted[fill[octant[k - begin]]++ - begin] = order[k];
      std::copy(sorted.begin(), sorted.end(), order.begin() + begin);
      const bool all_in_one = *std::max_element(count, count + 8) == end - begin;
      if (!all_in_one || half > 1e-9 * (std::fabs(centre[0]) + 1.0)) {
        for (int o = 0; o < 8; o++) {
          if (!count[o]) continue;
          double sub[3];
          for (int d = 0; d < 3; d++) sub[d] = centre[d] + ((o >> d) & 1 ? 0.5 : -0.5) * half;
          c.child[o] = build(start[o], start[o] + count[o], sub, 0.5 * half);
        }
        c.leaf = false;
      }
    }
    cells[id] = c;
    return id;
  }

  void summarise(Cell &c) const
  {
    double sum[3] = {0.0, 0.0, 0.0};
    for (int k = c.begin; k < c.end; k++)
      for (int d = 0; d < 3; d++) sum[d] += sys.x[3 * order[k] + d];
    const double n = c.end - c.begin;
    for (int d = 0; d < 3; d++) c.centroid[d] = sum[d] / n;
    c.reach = 0.0;
    std::fill(c.force, c.force + 3, 0.0);
    std::fill(c.faxen, c.faxen + 3, 0.0);
    std::fill(c.dipole, c.dipole + 9, 0.0);
    std::fill(c.second, c.second + 27, 0.0);
    for (int k = c.begin; k < c.end; k++) {
      const int j = order[k];
      const double *x = sys.x + 3 * j, *f = sys.f + 3 * j;
      const double dx[3] = {x[0] - c.centroid[0], x[1] - c.centroid[1], x[2] - c.centroid[2]};
      c.reach = std::max(c.reach, std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]) + sys.a[j]);
      const double a2 = sys.a[j] * sys.a[j];
      for (int d = 0; d < 3; d++) {
        c.force[d] += f[d];
        c.faxen[d] += a2 * f[d];
      }
      for (int p = 0; p < 3; p++)
        for (int q = 0; q < 3; q++) {
          c.dipole[3 * p + q] += dx[p] * f[q];
          for (int b = 0; b < 3; b++) c.second[9 * p + 3 * q + b] += dx[p] * dx[q] * f[b];
        }
    }
  }

  // far-field contribution of cell c at separation R = x_i - centroid
  void far_field(const Cell &c, const double *R, double R2, double ai, double *vi) const
  {
    const double inv_r2 = 1.0 / R2, inv_r = std::sqrt(inv_r2), inv_r3 = inv_r * inv_r2;
    const double k_o = 1.0 / (8.0 * PI * sys.mu);
    const double k_d = 1.0 / (24.0 * PI * sys.mu);
    // monopole Oseen: (F + R (R.F)/R^2) / r
    const double *F = c.force;
    const double rf = R[0] * F[0] + R[1] * F[1] + R[2] * F[2];
    // Faxen: D(R) (a_i^2 F + sum a_j^2 F_j), D = (I - 3 RR/R^2) / r^3
    const double g[3] = {ai * ai * F[0] + c.faxen[0], ai * ai * F[1] + c.faxen[1],
                         ai * ai * F[2] + c.faxen[2]};
    const double rg = R[0] * g[0] + R[1] * g[1] + R[2] * g[2];
    for (int a = 0; a < 3; a++) {
      vi[a] += k_o * (F[a] + R[a] * rf * inv_r2) * inv_r;
      vi[a] += k_d * (g[a] - 3.0 * R[a] * rg * inv_r2) * inv_r3;
    }
    // dipole Oseen: the source sits at centroid + dx, so r_ij = R - dx and
    // O(R - dx) F = O(R) F - dx_c d_c O(R) F, with
    // d_c O_ab = (-delta_ab R_c + delta_ac R_b + delta_bc R_a - 3 R_a R_b R_c / R^2) / r^3
    const double *Q = c.dipole;    // Q[c][b] = sum dx_c F_b
    double trQ = Q[0] + Q[4] + Q[8];
    double QR_b[3], RQ_c = 0.0;    // QR_b = sum_c R_c Q_cb ; RQR = R.Q.R
    for (int b = 0; b < 3; b++) QR_b[b] = R[0] * Q[b] + R[1] * Q[3 + b] + R[2] * Q[6 + b];
    double QT_R[3];    // sum_b Q_ab R_b  (index a = c of dx)
    for (int a = 0; a < 3; a++) QT_R[a] = Q[3 * a] * R[0] + Q[3 * a + 1] * R[1] + Q[3 * a + 2] * R[2];
    for (int b = 0; b < 3; b++) RQ_c += R[b] * QR_b[b];
    for (int a = 0; a < 3; a++) {
      // sum_c sum_b dO_ab/dR_c Q_cb
      const double term = -QR_b[a] + QT_R[a] + R[a] * trQ - 3.0 * R[a] * RQ_c * inv_r2;
      vi[a] -= k_o * term * inv_r3;
    }
    // quadrupole Oseen: + 1/2 S_cdb d_c d_d O_ab, S = sum dx_c dx_d F_b, with
    // d_c d_d O_ab / k = delta_ab (3 R_c R_d / r^5 - delta_cd / r^3)
    //   + (delta_ac delta_bd + delta_bc delta_ad) / r^3 + 15 R_a R_b R_c R_d / r^7
    //   - 3 (delta_ac R_b R_d + delta_bc R_a R_d + delta_ad R_b R_c + delta_bd R_a R_c
    //        + delta_cd R_a R_b) / r^5
    const double *S = c.second;
    const double inv_r5 = inv_r3 * inv_r2, inv_r7 = inv_r5 * inv_r2;
    double tr[3], quad[3], w[3], xr[3], ybd[3];
    for (int b = 0; b < 3; b++) {
      tr[b] = S[0 + 0 + b] + S[9 + 3 + b] + S[18 + 6 + b];    // sum_c S_ccb
      quad[b] = 0.0;                                             // sum_cd R_c R_d S_cdb
      for (int cc = 0; cc < 3; cc++)
        for (int d = 0; d < 3; d++) quad[b] += R[cc] * R[d] * S[9 * cc + 3 * d + b];
    }
    for (int a = 0; a < 3; a++) {
      w[a] = S[9 * a + 0 + 0] + S[9 * a + 3 + 1] + S[9 * a + 6 + 2];    // sum_b S_abb
      xr[a] = 0.0;                                                       // sum_bd S_adb R_d R_b
      for (int d = 0; d < 3; d++)
        for (int b = 0; b < 3; b++) xr[a] += S[9 * a + 3 * d + b] * R[d] * R[b];
    }
    for (int d = 0; d < 3; d++) ybd[d] = S[0 + 3 * d + 0] + S[9 + 3 * d + 1] + S[18 + 3 * d + 2];
    const double y = R[0] * ybd[0] + R[1] * ybd[1] + R[2] * ybd[2];     // sum_bd S_bdb R_d
    const double z = R[0] * tr[0] + R[1] * tr[1] + R[2] * tr[2];        // sum_b tr_b R_b
    const double q = R[0] * quad[0] + R[1] * quad[1] + R[2] * quad[2];  // sum S_cdb R_b R_c R_d
    for (int a = 0; a < 3; a++) {
      const double term = -tr[a] * inv_r3 + 3.0 * quad[a] * inv_r5 + 2.0 * w[a] * inv_r3
          - 3.0 * inv_r5 * (2.0 * xr[a] + 2.0 * R[a] * y + R[a] * z) + 15.0 * R[a] * q * inv_r7;
      vi[a] += 0.5 * k_o * term;
    }
  }
};

}    // namespace RPY

#endif
