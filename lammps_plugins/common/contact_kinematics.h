/* Kinematics of a contact between two spheres (or a sphere and a resting
 * wall), shared by the plugins' contact loops. n is the unit normal pointing
 * from the other body to this one; w_sum = r_i w_i + r_j w_j (r_i w_i for a
 * wall). The velocity of this body's contact point relative to the other's
 * is (v_i - v_j) - w_sum x n (Cundall & Strack 1979, Geotechnique 29:47);
 * its part in the tangent plane is the slip that loads a tangential spring. */

#ifndef GRANULAR_AVALANCHES_CONTACT_KINEMATICS_H
#define GRANULAR_AVALANCHES_CONTACT_KINEMATICS_H

namespace Contact {

inline double dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// (v_i - v_j) - w_sum x n, the relative velocity of the two contact points
inline void contact_point_velocity(const double v_rel[3], const double w_sum[3], const double n[3],
                                   double out[3])
{
  out[0] = v_rel[0] - (w_sum[1] * n[2] - w_sum[2] * n[1]);
  out[1] = v_rel[1] - (w_sum[2] * n[0] - w_sum[0] * n[2]);
  out[2] = v_rel[2] - (w_sum[0] * n[1] - w_sum[1] * n[0]);
}

// the tangential part of a contact-point velocity u: u - (u . n) n
inline void tangential(const double u[3], const double n[3], double out[3])
{
  const double un = dot(u, n);
  for (int k = 0; k < 3; k++) out[k] = u[k] - un * n[k];
}

// the slip, tangential(contact_point_velocity(...)) computed as the tangential
// part of v_rel minus w_sum x n (w_sum x n lies in the tangent plane already);
// the two orders agree to round-off
inline void slip(const double v_rel[3], const double w_sum[3], const double n[3], double out[3])
{
  const double vn = dot(v_rel, n);
  out[0] = v_rel[0] - vn * n[0] - (w_sum[1] * n[2] - w_sum[2] * n[1]);
  out[1] = v_rel[1] - vn * n[1] - (w_sum[2] * n[0] - w_sum[0] * n[2]);
  out[2] = v_rel[2] - vn * n[2] - (w_sum[0] * n[1] - w_sum[1] * n[0]);
}

}    // namespace Contact

#endif
