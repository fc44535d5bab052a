/* The contact-count rotation retarder of Teufelsbauer et al., as used in
 * study 001 (seeds/001_86bcd73ff6da0025.txt, section 2, eqs. 2-3):
 *
 *   k      = 1 / (1 + c^zeta)               retarding coefficient
 *   lambda = k_v * v_s + lambda_c           retarding time        (eq. 3)
 *   omega <- k^(dt/lambda) * omega          per time step         (eq. 2)
 *
 * plus the sliding/rolling hysteresis on the relative speed (v_sr, v_rs).
 * This header knows nothing of LAMMPS so the law can be tested alone
 * (physics/rotation_retard/test_retard_law.cpp). Conventions for the infinite and
 * zero values of the study's tables are fixed here and documented in
 * doc/fix_rotation_retard.rst. */

#ifndef GRANULAR_AVALANCHES_RETARD_LAW_H
#define GRANULAR_AVALANCHES_RETARD_LAW_H

#include <cmath>
#include <limits>
#include <vector>

namespace RetardLaw {

constexpr double INF = std::numeric_limits<double>::infinity();

// One parameter set of the study's Tables 1-2 (ball-ball or ball-wall).
struct Params {
  double zeta = 0.0;        // contact influence (the tables' chi)
  double kv = 0.0;          // shear retarding coefficient [s^2/m]
  double lambda_c = INF;    // velocity-independent retarding time [s]
  double vstart = 0.0;      // sliding -> rolling threshold v_sr [m/s]
  double vstop = 0.0;       // rolling -> sliding threshold v_rs [m/s]
};

// k = 1/(1 + c^zeta) for a particle with c >= 1 contacts.
inline double retarding_coefficient(int contacts, double zeta)
{
  return 1.0 / (1.0 + std::pow(static_cast<double>(contacts), zeta));
}

// lambda = kv*vs + lambda_c. kv = inf means "free rotation" in the tables
// (it always comes with lambda_c = inf there), so inf*0 is taken as inf.
inline double retarding_time(const Params &p, double shear_speed)
{
  if (std::isinf(p.kv) || std::isinf(p.lambda_c)) return INF;
  return p.kv * shear_speed + p.lambda_c;
}

// Factor applied to omega in one step of length dt: k^(dt/lambda).
// lambda = inf leaves omega unchanged, lambda = 0 stops it.
inline double omega_factor(double k, double dt, double lambda)
{
  if (std::isinf(lambda)) return 1.0;
  if (lambda <= 0.0) return 0.0;
  return std::pow(k, dt / lambda);
}

// Sliding (false) / rolling (true) hysteresis on the mean relative speed.
inline bool next_rolling_state(bool rolling, double relative_speed, const Params &p)
{
  if (rolling) return !(relative_speed < p.vstop);
  return relative_speed >= p.vstart;
}

// The per-step work of one parameter set, with the pow() calls taken out of
// the per-particle loop: k and ln k are tabulated for c = 1..cmax, and so is
// the omega factor when lambda does not depend on the shear speed (kv = 0 or
// an infinite lambda). Results equal the plain functions above.
class StepTable {
 public:
  StepTable() = default;
  StepTable(const Params &p, double dt, int cmax) : params(p), timestep(dt)
  {
    constant_lambda = (p.kv == 0.0) || std::isinf(retarding_time(p, 0.0));
    const double lambda = retarding_time(p, 0.0);
    for (int c = 0; c <= cmax; c++) {
      const double k = c > 0 ? retarding_coefficient(c, p.zeta) : 1.0;
      ks.push_back(k);
      log_ks.push_back(std::log(k));
      factors.push_back(omega_factor(k, dt, lambda));
    }
  }

  double k(int c) const
  {
    return c < static_cast<int>(ks.size()) ? ks[c] : retarding_coefficient(c, params.zeta);
  }

  double lambda(double shear_speed) const { return retarding_time(params, shear_speed); }

  // omega factor for c contacts and retarding time lambda = this->lambda(v_s)
  double factor(int c, double lambda) const
  {
    if (constant_lambda && c < static_cast<int>(factors.size())) return factors[c];
    if (std::isinf(lambda)) return 1.0;
    if (lambda <= 0.0) return 0.0;
    const double log_k = c < static_cast<int>(log_ks.size()) ? log_ks[c] : std::log(k(c));
    return std::exp(log_k * timestep / lambda);
  }

  // whether the shear speed v_s or the relative speed v_rel can change the result
  bool uses_shear_speed() const { return !constant_lambda; }
  // lambda where it does not read v_s: lambda(v_s) for every finite v_s
  // (kv = 0 gives 0 * v_s + lambda_c = lambda_c; an infinite lambda stays infinite)
  double lambda_without_shear() const { return retarding_time(params, 0.0); }
  // the state where the hysteresis does not read v_rel: always rolling
  // (vstart = vstop = 0) or always sliding (both infinite), for finite v_rel
  bool state_without_relative_speed() const { return params.vstart == 0.0; }
  bool uses_relative_speed() const
  {
    const bool always_rolling = params.vstart == 0.0 && params.vstop == 0.0;
    const bool always_sliding = std::isinf(params.vstart) && std::isinf(params.vstop);
    return !(always_rolling || always_sliding);
  }

  const Params &parameters() const { return params; }

 private:
  Params params;
  double timestep = 0.0;
  bool constant_lambda = true;
  std::vector<double> ks, log_ks, factors;
};

}    // namespace RetardLaw

#endif
