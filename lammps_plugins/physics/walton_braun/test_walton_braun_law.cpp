// Stand-alone checks of walton_braun_law.h against closed forms (Walton &
// Braun 1986; study 003, section 2): the loading and unloading lines, the
// permanent overlap, no tension, the restitution e = sqrt(k_L/k_U) and the
// contact time of a head-on collision, the Coulomb cap, the spring's turn
// into the tangent plane and one contact step.

#include "native_test.h"
#include "walton_braun_law.h"

#include <cmath>

using namespace WaltonBraun;
using NativeTest::check;
using NativeTest::close;

// A head-on collision of reduced mass m at approach speed v0, integrated with
// velocity Verlet; returns the rebound speed and the time the force acts
// (it ends at the permanent overlap delta_0, before the overlap closes).
static void collide(const Params &p, double m, double v0, double dt, double &v_out, double &t_contact)
{
  double delta = 0.0, v = v0, delta_max = 0.0, t = 0.0;
  double a = 0.0;
  do {
    delta += v * dt + 0.5 * a * dt * dt;
    const double a_new = delta > 0.0 ? -normal_force(p, delta, delta_max) / m : 0.0;
    v += 0.5 * (a + a_new) * dt;
    a = a_new;
    t += dt;
  } while (a < 0.0 || v > 0.0);
  v_out = -v;
  t_contact = t;
}

int main()
{
  const Params p = make_params(1000.0, 0.5, 800.0, 0.4);
  check(p.k_unload == 4000.0, "k_U = k_L / e^2");

  // normal: loading along k_L, unloading and reloading along k_U below delta_max
  double dmax = 0.0;
  check(close(normal_force(p, 0.01, dmax), 10.0, 1e-15) && dmax == 0.01, "loading: F = k_L delta");
  check(close(normal_force(p, 0.02, dmax), 20.0, 1e-15) && dmax == 0.02, "loading raises delta_max");
  check(close(normal_force(p, 0.018, dmax), 12.0, 1e-12) && dmax == 0.02,
        "unloading: F = k_L delta_max + k_U (delta - delta_max)");
  check(close(normal_force(p, 0.019, dmax), 16.0, 1e-12), "reloading below delta_max follows k_U");
  const double delta0 = 0.02 * (1.0 - p.k_load / p.k_unload);
  const double f0 = normal_force(p, delta0, dmax);
  check(f0 >= 0.0 && f0 < 1e-12, "zero force at delta_0 = delta_max (1 - k_L/k_U)");
  check(normal_force(p, 0.005, dmax) == 0.0, "no tension below delta_0");
  check(close(normal_force(p, 0.025, dmax), 25.0, 1e-15) && dmax == 0.025,
        "past delta_max the loading line again");

  // a binary collision: e = sqrt(k_L / k_U), a quarter period on each branch
  double v_out, t_contact;
  const double m = 2.0;
  collide(p, m, 1.0, 1e-6, v_out, t_contact);
  check(close(v_out, 0.5, 1e-4), "collision: rebound speed e v0 with e = sqrt(k_L/k_U)");
  check(close(t_contact, contact_time(p, m), 1e-4), "collision: contact time pi/2 (sqrt(m/k_L) + sqrt(m/k_U))");

  // tangential: a spring below the Coulomb limit, held at the limit beyond it
  double xi[3] = {1e-3, 0.0, 0.0}, ft[3];
  double mag = tangential_force(p, 10.0, xi, ft);
  check(close(mag, 0.8, 1e-15) && close(ft[0], -0.8, 1e-15) && xi[0] == 1e-3,
        "stick: F_t = -k_S xi below mu F_n");
  double slide[3] = {0.01, 0.0, 0.0};
  mag = tangential_force(p, 10.0, slide, ft);
  check(close(mag, 4.0, 1e-15) && close(ft[0], -4.0, 1e-15), "slide: |F_t| = mu F_n");
  check(close(slide[0], 4.0 / 800.0, 1e-15), "slide: xi held at the Coulomb limit mu F_n / k_S");

  // the spring turns with the contact plane and keeps its length
  const double s = std::sqrt(0.5);
  double turn[3] = {1.0, 0.0, 0.0};
  const double n45[3] = {s, s, 0.0};
  rotate_into_plane(turn, n45);
  check(std::fabs(turn[0] * n45[0] + turn[1] * n45[1] + turn[2] * n45[2]) < 1e-15,
        "rotate_into_plane: xi lies in the tangent plane");
  check(close(std::sqrt(turn[0] * turn[0] + turn[1] * turn[1]), 1.0, 1e-15) && close(turn[0], s, 1e-15),
        "rotate_into_plane: xi keeps its length");

  // one contact step: the spring advances by the tangential slip only when told
  const double nz[3] = {0.0, 0.0, 1.0}, u[3] = {0.0, 2.0, -3.0};
  double step_max = 0.0, spring[3] = {0.0, 0.0, 0.0}, f_t[3];
  double fn = contact_step(p, 0.01, nz, u, 1e-3, false, step_max, spring, f_t);
  check(close(fn, 10.0, 1e-15) && spring[1] == 0.0, "contact_step without advance keeps the spring");
  fn = contact_step(p, 0.01, nz, u, 1e-3, true, step_max, spring, f_t);
  check(close(spring[1], 2e-3, 1e-15) && spring[2] == 0.0 && close(f_t[1], -800.0 * 2e-3, 1e-15),
        "contact_step: xi += (u - (u.n) n) dt, F_t = -k_S xi");
  return NativeTest::finish();
}
