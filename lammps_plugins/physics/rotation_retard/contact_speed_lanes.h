/* The two speeds fix rotation/retard sums over a particle's contacts (the
 * centre relative speed |v_i - v_j| and the slip speed at the contact
 * point, common/contact_kinematics.h), for many contacts at a time: each
 * lane does one contact's arithmetic in the order of the one-contact code
 * (add_pair_speeds and add_wall_speeds in fix_rotation_retard_sums.cpp), so
 * the speeds are the same to the last bit, and the callers add them in the
 * order they found the contacts. Three square roots and a division per
 * contact, four contacts per AVX2 instruction: in the chute's deposit, where
 * most balls touch the bed and read their speeds, these passes were 8.7 %
 * of the serial loop (perf, small, issue 17). */

#ifndef GRANULAR_AVALANCHES_CONTACT_SPEED_LANES_H
#define GRANULAR_AVALANCHES_CONTACT_SPEED_LANES_H

#include <cmath>

namespace ContactSpeeds {

struct Batch {
  static constexpr int SIZE = 64;
  int n = 0;
  // inputs: d from the other body (or the wall's contact point) to this one,
  // not normalised; v_i - v_j (v_i at a resting wall); r_i w_i + r_j w_j
  double d[3][SIZE], v_rel[3][SIZE], w_sum[3][SIZE];
  double vrel[SIZE], vshear[SIZE];    // outputs
};

inline void solve(Batch &b)
{
  const int n = b.n;
#pragma omp simd
  for (int k = 0; k < n; k++) {
    const double d0 = b.d[0][k], d1 = b.d[1][k], d2 = b.d[2][k];
    const double r = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
    const double inverse = 1.0 / r;
    const double rinv = r > 0.0 ? inverse : 0.0;
    const double n0 = d0 * rinv, n1 = d1 * rinv, n2 = d2 * rinv;
    const double v0 = b.v_rel[0][k], v1 = b.v_rel[1][k], v2 = b.v_rel[2][k];
    const double w0 = b.w_sum[0][k], w1 = b.w_sum[1][k], w2 = b.w_sum[2][k];
    // Contact::slip
    const double vn = v0 * n0 + v1 * n1 + v2 * n2;
    const double s0 = v0 - vn * n0 - (w1 * n2 - w2 * n1);
    const double s1 = v1 - vn * n1 - (w2 * n0 - w0 * n2);
    const double s2 = v2 - vn * n2 - (w0 * n1 - w1 * n0);
    b.vrel[k] = std::sqrt(v0 * v0 + v1 * v1 + v2 * v2);
    b.vshear[k] = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
  }
}

}    // namespace ContactSpeeds

#endif
