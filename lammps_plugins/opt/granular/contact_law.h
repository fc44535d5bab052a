/* One ball-ball contact of pair_style granular/opt: the subset of LAMMPS's
 * pair_style granular that the study-001 decks use, as one inlined function.
 *
 *   normal      hooke k_n e               F_ne = k_n delta
 *   damping     coeff_restitution         eta_n = damp sqrt(m_eff F_ne / delta),
 *                                         damp = -2 ln e / sqrt(pi^2 + ln^2 e)
 *               mass_velocity             eta_n = gamma_n m_eff
 *               F_n = F_ne - eta_n v_n
 *   tangential  linear_history k_t x_t mu the spring history xi, rotated into the
 *               contact plane (keeping its length) and advanced by dt v_t;
 *               F_t = -k_t xi - x_t eta_n v_t, capped at mu |F_n| with xi
 *               reset to the capped elastic part
 *
 * These are the formulas of LAMMPS's granular sub-models (gran_sub_mod_normal,
 * _damping, _tangential.cpp; doc page pair_granular, "hooke",
 * "coeff_restitution", "linear_history"), evaluated in the same order, so
 * that a contact gives pair granular's force to round-off
 * (tests/plugins/opt/). The study-001 decks use them as given by
 * study 001's Table 2 (normal and shear stiffness, friction) and a damping
 * ratio (decks/include/chute_model.in). No LAMMPS here: the law is testable
 * alone. */

#ifndef GRANULAR_AVALANCHES_CONTACT_LAW_H
#define GRANULAR_AVALANCHES_CONTACT_LAW_H

#include <cmath>

namespace HookeContact {

enum Damping { COEFF_RESTITUTION, MASS_VELOCITY };

struct Coeffs {
  double kn = 0.0;      // normal stiffness
  double damp = 0.0;    // the damping model's coefficient (derived for coeff_restitution)
  int damping = COEFF_RESTITUTION;
  double kt = 0.0;      // tangential stiffness
  double xt = 0.0;      // tangential damping, a fraction of the normal one
  double mu = 0.0;      // Coulomb friction
};

// The coefficient of restitution e (0 < e <= 1) as the Hookean damping
// prefactor of LAMMPS's coeff_restitution (GranSubModDampingCoeffRestitution).
inline double restitution_damping(double e)
{
  const double log_e = std::log(e);
  return -2.0 * log_e / std::sqrt(M_PI * M_PI + log_e * log_e);
}

// v <- v projected onto the plane normal to n, with its length kept
inline void rotate_rescale(double *v, const double *n)
{
  const double along = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int k = 0; k < 3; k++) v[k] -= along * n[k];
  const double projected = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double scale = projected > 0.0 ? length / projected : 0.0;
  for (int k = 0; k < 3; k++) v[k] *= scale;
}

struct Result {
  double force[3];       // on i
  double torque_i[3];
  double torque_j[3];    // (pairs only)
};

// One touching contact of i with j (a ball, or a wall as LAMMPS's granular
// walls model it): dx = x_i - x_j, r = |dx|, radsum the distance at first
// touch, v and omega of both, the effective mass, the step; history xi is
// advanced when `advance` (not on the setup force call, as pair granular).
// WALL: LAMMPS's GranularModel::calculate_forces for a wall contact (fix
// wall/gran, wall/gran/region): i's torque arm is its radius, where a pair's
// is r_i - delta/2 on each side.
// (always inlined: called once per touching contact from the force loops)
template <bool WALL>
__attribute__((always_inline)) inline void contact_at(const Coeffs &c, const double *dx, double r, double radsum,
                    double radi, double radj, const double *vi, const double *vj, const double *wi,
                    const double *wj, double meff, double dt, bool advance, double *xi, Result &out)
{
  constexpr double EPSILON = 1e-10;    // LAMMPS's threshold for rotating the history
  const double rinv = 1.0 / r;
  const double delta = radsum - r;
  const double n[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};
  const double vr[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
  const double vnnr = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
  const double vt[3] = {vr[0] - vnnr * n[0], vr[1] - vnnr * n[1], vr[2] - vnnr * n[2]};
  const double wr[3] = {radi * wi[0] + radj * wj[0], radi * wi[1] + radj * wj[1],
                        radi * wi[2] + radj * wj[2]};
  const double vtr[3] = {vt[0] - (wr[1] * n[2] - wr[2] * n[1]),
                         vt[1] - (wr[2] * n[0] - wr[0] * n[2]),
                         vt[2] - (wr[0] * n[1] - wr[1] * n[0])};

  const double Fne = c.kn * delta;
  double eta;
  if (c.damping == COEFF_RESTITUTION) {
    double arg = delta > 0.0 ? meff * Fne / delta : 0.0;
    if (arg < 0.0) arg = 0.0;
    eta = c.damp * std::sqrt(arg);
  } else {
    eta = c.damp * meff;
  }
  const double Fntot = Fne + (-eta * vnnr);
  const double Fscrit = std::fabs(Fntot) * c.mu;

  const double damp_t = c.xt * eta;
  if (advance) {
    const double along = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
    if (std::fabs(along) * c.kt > EPSILON * Fscrit) rotate_rescale(xi, n);
    for (int k = 0; k < 3; k++) xi[k] += dt * vtr[k];
  }
  double fs[3], fdamp[3];
  for (int k = 0; k < 3; k++) {
    fs[k] = -c.kt * xi[k];
    fdamp[k] = damp_t * vtr[k];
    fs[k] -= fdamp[k];
  }
  const double magfs = std::sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
  if (magfs > Fscrit) {
    const double shrmag = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
    if (shrmag != 0.0) {
      const double cap = Fscrit * (1.0 / magfs);
      for (int k = 0; k < 3; k++) {
        xi[k] = (cap * fs[k] + damp_t * vtr[k]) * (-1.0 / c.kt);
        fs[k] *= cap;
      }
    } else {
      fs[0] = fs[1] = fs[2] = 0.0;
    }
  }

  for (int k = 0; k < 3; k++) out.force[k] = Fntot * n[k] + fs[k];
  // torque -(n x F_t) about each centre, at its distance to the contact point
  const double t[3] = {-(n[1] * fs[2] - n[2] * fs[1]), -(n[2] * fs[0] - n[0] * fs[2]),
                       -(n[0] * fs[1] - n[1] * fs[0])};
  if (WALL) {
    for (int k = 0; k < 3; k++) out.torque_i[k] = radi * t[k];
    return;
  }
  const double arm_i = radi - 0.5 * delta, arm_j = radj - 0.5 * delta;
  for (int k = 0; k < 3; k++) {
    out.torque_i[k] = arm_i * t[k];
    out.torque_j[k] = arm_j * t[k];
  }
}

// A touching pair (rsq < (radi + radj)^2), as pair granular computes it.
__attribute__((always_inline)) inline void contact(const Coeffs &c, const double *dx, double rsq, double radi, double radj,
                    const double *vi, const double *vj, const double *wi, const double *wj,
                    double meff, double dt, bool advance, double *xi, Result &out)
{
  contact_at<false>(c, dx, std::sqrt(rsq), radi + radj, radi, radj, vi, vj, wi, wj, meff, dt, advance, xi,
                    out);
}

}    // namespace HookeContact

#endif
