/* The Walton-Braun contact law (Walton & Braun 1986, J. Rheol. 30:949;
 * used by study 003, seeds/003_00cee54ce4590b49.txt, section 2), free of
 * LAMMPS so that it can be tested alone.
 *
 * Normal: a hysteretic linear spring. Loading (overlap at its largest so far,
 * delta >= delta_max) follows F = k_L delta; unloading and reloading below
 * delta_max follow the steeper line F = k_L delta_max + k_U (delta - delta_max),
 * which reaches zero force at the permanent overlap
 * delta_0 = delta_max (1 - k_L / k_U). F is never tensile. A binary collision
 * then has the restitution e = sqrt(k_L / k_U), so k_U = k_L / e^2.
 * Tangential: a linear spring k_S on the accumulated tangential displacement
 * xi, in series with Coulomb friction: |F_t| <= mu F_n; while sliding, xi is
 * held at the Coulomb limit.
 */

#ifndef GRANULAR_AVALANCHES_WALTON_BRAUN_LAW_H
#define GRANULAR_AVALANCHES_WALTON_BRAUN_LAW_H

#include "contact_kinematics.h"

#include <cmath>

namespace WaltonBraun {

struct Params {
  double k_load;      // k_L
  double k_unload;    // k_U = k_L / e^2
  double k_shear;     // k_S
  double mu;          // Coulomb friction
};

inline Params make_params(double k_load, double restitution, double k_shear, double mu)
{
  return {k_load, k_load / (restitution * restitution), k_shear, mu};
}

// Normal force for the overlap delta > 0; updates delta_max.
inline double normal_force(const Params &p, double delta, double &delta_max)
{
  if (delta >= delta_max) {
    delta_max = delta;
    return p.k_load * delta;
  }
  double f = p.k_load * delta_max + p.k_unload * (delta - delta_max);
  return f > 0.0 ? f : 0.0;
}

// Tangential force from the displacement xi (3-vector, already in the
// contact's tangent plane and advanced by this step's slip); clips xi to the
// Coulomb limit. Returns |F_t|.
inline double tangential_force(const Params &p, double f_normal, double xi[3], double ft[3])
{
  for (int k = 0; k < 3; k++) ft[k] = -p.k_shear * xi[k];
  double mag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
  double limit = p.mu * f_normal;
  if (mag > limit) {
    double scale = mag > 0.0 ? limit / mag : 0.0;
    for (int k = 0; k < 3; k++) {
      ft[k] *= scale;
      xi[k] = -ft[k] / p.k_shear;
    }
    mag = limit;
  }
  return mag;
}

// Keep xi in the tangent plane of the current normal n, with its length:
// the contact frame turns with the pair, the spring's stretch does not change.
inline void rotate_into_plane(double xi[3], const double n[3])
{
  double before = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  if (before == 0.0) return;
  double dot = xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2];
  for (int k = 0; k < 3; k++) xi[k] -= dot * n[k];
  double after = xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2];
  if (after > 0.0) {
    double scale = std::sqrt(before / after);
    for (int k = 0; k < 3; k++) xi[k] *= scale;
  }
}

// One step of one contact: overlap delta > 0 along the unit normal n (from
// the other body to this one), contact-point velocity u of this body
// relative to the other (contact_kinematics.h). With advance, the spring is
// turned into the current tangent plane and stretched by the slip over dt
// (the setup force call re-evaluates a step the history already holds and
// must not). The contact's history is delta_max (largest overlap so far)
// and xi (the spring's displacement). Returns F_n; ft receives F_t.
inline double contact_step(const Params &p, double delta, const double n[3], const double u[3],
                           double dt, bool advance, double &delta_max, double xi[3], double ft[3])
{
  const double fn = normal_force(p, delta, delta_max);
  if (advance) {
    double slip[3];
    Contact::tangential(u, n, slip);
    rotate_into_plane(xi, n);
    for (int k = 0; k < 3; k++) xi[k] += slip[k] * dt;
  }
  tangential_force(p, fn, xi, ft);
  return fn;
}

// Contact duration of a head-on collision of reduced mass m: a quarter period
// on each branch.
inline double contact_time(const Params &p, double m)
{
  const double half_pi = 1.5707963267948966;
  return half_pi * (std::sqrt(m / p.k_load) + std::sqrt(m / p.k_unload));
}

}    // namespace WaltonBraun

#endif
