/* Contacts of contact_law.h (ball-ball, and ball-wall), many at a time: the same formulas,
 * each contact's arithmetic in the same order, so that every lane gives the
 * scalar law's result to the last bit (IEEE square roots and divisions are
 * correctly rounded in SIMD lanes too; test_contact_law_batch.cpp compares them).
 *
 * Why: the law's square roots and divisions (|dx|, 1/r, the damping's
 * sqrt(m_eff F_ne / delta), the history's rotation, |F_t|) make it latency
 * bound one contact at a time; over a batch laid out as arrays (one array
 * per quantity) the compiler issues them for several contacts per
 * instruction. The law's branches become selects: both sides are computed
 * and the taken one kept, as the scalar law would have taken it.
 * (Issue 17: the pair law was 37 % of the chute's serial loop.) */

#ifndef GRANULAR_AVALANCHES_CONTACT_LAW_BATCH_H
#define GRANULAR_AVALANCHES_CONTACT_LAW_BATCH_H

#include "contact_law.h"

#include <cmath>

namespace HookeContact {

struct Batch {
  static constexpr int SIZE = 64;
  int n = 0;
  // inputs: dx = x_i - x_j, rsq = |dx|^2, the radii, v_i - v_j, the rolling
  // velocity r_i w_i + r_j w_j, the effective mass, the pair's coefficients,
  // the spring history (advanced in place), 1 for coeff_restitution damping
  double dx[3][SIZE], rsq[SIZE], radi[SIZE], radj[SIZE];
  double r[SIZE];    // walls: the distance to the wall as the region gives it (rsq unused)
  double vr[3][SIZE], wr[3][SIZE], meff[SIZE];
  double kn[SIZE], damp[SIZE], kt[SIZE], xt[SIZE], mu[SIZE];
  double xi[3][SIZE];
  int restitution[SIZE];
  Coeffs wall;    // walls: the wall's one coefficient set (kn ... restitution unused)
  // outputs: the force on i, the torques on i and j
  double force[3][SIZE], torque_i[3][SIZE], torque_j[3][SIZE];
};

// contact_at<WALL> of contact_law.h for contacts [0, b.n) of the batch:
// pairs with r = sqrt(rsq) and radsum = radi + radj, as contact() passes
// them; walls (WALL) with r as given, radsum = radi and radj the wall's
// curvature radius, as fix wall/gran/opt passes them, and the wall's
// coefficients (no torque on j).
// Every quotient is computed and then kept or not, so that the loop has no
// branches (a lane's unused quotient may be inf or NaN; it is never kept).
template <bool ADVANCE, bool WALL> inline void solve_lanes(Batch &b, double dt)
{
  constexpr double EPSILON = 1e-10;
  const int n = b.n;
#pragma omp simd
  for (int k = 0; k < n; k++) {
    const double radi = b.radi[k], radj = b.radj[k];
    const double r = WALL ? b.r[k] : std::sqrt(b.rsq[k]);
    const double radsum = WALL ? radi : radi + radj;
    const double rinv = 1.0 / r;
    const double delta = radsum - r;
    const double n0 = b.dx[0][k] * rinv, n1 = b.dx[1][k] * rinv, n2 = b.dx[2][k] * rinv;
    const double vr0 = b.vr[0][k], vr1 = b.vr[1][k], vr2 = b.vr[2][k];
    const double vnnr = vr0 * n0 + vr1 * n1 + vr2 * n2;
    const double vt0 = vr0 - vnnr * n0, vt1 = vr1 - vnnr * n1, vt2 = vr2 - vnnr * n2;
    const double wr0 = b.wr[0][k], wr1 = b.wr[1][k], wr2 = b.wr[2][k];
    const double vtr0 = vt0 - (wr1 * n2 - wr2 * n1);
    const double vtr1 = vt1 - (wr2 * n0 - wr0 * n2);
    const double vtr2 = vt2 - (wr0 * n1 - wr1 * n0);

    const double kn = WALL ? b.wall.kn : b.kn[k], kt = WALL ? b.wall.kt : b.kt[k];
    const double damp = WALL ? b.wall.damp : b.damp[k], xt = WALL ? b.wall.xt : b.xt[k];
    const double mu = WALL ? b.wall.mu : b.mu[k];
    const bool restitution = WALL ? b.wall.damping == COEFF_RESTITUTION : b.restitution[k] != 0;
    const double meff = b.meff[k];
    const double Fne = kn * delta;
    const double quotient = meff * Fne / delta;
    double arg = delta > 0.0 ? quotient : 0.0;
    arg = arg < 0.0 ? 0.0 : arg;
    const double eta = restitution ? damp * std::sqrt(arg) : damp * meff;
    const double Fntot = Fne + (-eta * vnnr);
    const double Fscrit = std::fabs(Fntot) * mu;
    const double damp_t = xt * eta;

    double x0 = b.xi[0][k], x1 = b.xi[1][k], x2 = b.xi[2][k];
    if (ADVANCE) {
      // rotate_rescale, taken where the scalar law takes it
      const double along = x0 * n0 + x1 * n1 + x2 * n2;
      const double length = std::sqrt(x0 * x0 + x1 * x1 + x2 * x2);
      double p0 = x0 - along * n0, p1 = x1 - along * n1, p2 = x2 - along * n2;
      const double projected = std::sqrt(p0 * p0 + p1 * p1 + p2 * p2);
      const double ratio = length / projected;
      const double scale = projected > 0.0 ? ratio : 0.0;
      p0 *= scale;
      p1 *= scale;
      p2 *= scale;
      const bool rotate = std::fabs(along) * kt > EPSILON * Fscrit;
      x0 = (rotate ? p0 : x0) + dt * vtr0;
      x1 = (rotate ? p1 : x1) + dt * vtr1;
      x2 = (rotate ? p2 : x2) + dt * vtr2;
    }
    double fs0 = -kt * x0 - damp_t * vtr0;
    double fs1 = -kt * x1 - damp_t * vtr1;
    double fs2 = -kt * x2 - damp_t * vtr2;
    const double magfs = std::sqrt(fs0 * fs0 + fs1 * fs1 + fs2 * fs2);
    // sliding: the spring reset to the capped elastic part, F_t capped
    const double shrmag = std::sqrt(x0 * x0 + x1 * x1 + x2 * x2);
    const bool slide = magfs > Fscrit;
    const bool reset = slide & (shrmag != 0.0);
    const double cap = Fscrit * (1.0 / magfs);
    const double back = -1.0 / kt;
    const double c0 = cap * fs0, c1 = cap * fs1, c2 = cap * fs2;
    b.xi[0][k] = reset ? (c0 + damp_t * vtr0) * back : x0;
    b.xi[1][k] = reset ? (c1 + damp_t * vtr1) * back : x1;
    b.xi[2][k] = reset ? (c2 + damp_t * vtr2) * back : x2;
    fs0 = reset ? c0 : (slide ? 0.0 : fs0);
    fs1 = reset ? c1 : (slide ? 0.0 : fs1);
    fs2 = reset ? c2 : (slide ? 0.0 : fs2);

    b.force[0][k] = Fntot * n0 + fs0;
    b.force[1][k] = Fntot * n1 + fs1;
    b.force[2][k] = Fntot * n2 + fs2;
    const double t0 = -(n1 * fs2 - n2 * fs1), t1 = -(n2 * fs0 - n0 * fs2), t2 = -(n0 * fs1 - n1 * fs0);
    if (WALL) {
      b.torque_i[0][k] = radi * t0;
      b.torque_i[1][k] = radi * t1;
      b.torque_i[2][k] = radi * t2;
      continue;
    }
    const double arm_i = radi - 0.5 * delta, arm_j = radj - 0.5 * delta;
    b.torque_i[0][k] = arm_i * t0;
    b.torque_i[1][k] = arm_i * t1;
    b.torque_i[2][k] = arm_i * t2;
    b.torque_j[0][k] = arm_j * t0;
    b.torque_j[1][k] = arm_j * t1;
    b.torque_j[2][k] = arm_j * t2;
  }
}

// advance: not on the setup force call, as pair granular
inline void solve(Batch &b, double dt, bool advance)
{
  if (advance) solve_lanes<true, false>(b, dt);
  else solve_lanes<false, false>(b, dt);
}

// a wall's contacts: its coefficients in b.wall, m_eff the ball's mass
inline void solve_walls(Batch &b, double dt, bool advance)
{
  if (advance) solve_lanes<true, true>(b, dt);
  else solve_lanes<false, true>(b, dt);
}

}    // namespace HookeContact

#endif
