// Stand-alone checks of retard_law.h against closed-form values (study 001,
// eqs. 2-3, Tables 1-2), on the native-test harness (common/native_test.h).

#include "native_test.h"
#include "retard_law.h"

#include <cmath>

using namespace RetardLaw;
using NativeTest::check;
using NativeTest::close;

int main()
{
  // k = 1/(1 + c^zeta): zeta = 0 gives 1/2 for any contact count (Tables 1-2)
  check(retarding_coefficient(1, 0.0) == 0.5, "k(c=1, zeta=0) = 1/2");
  check(retarding_coefficient(7, 0.0) == 0.5, "k(c=7, zeta=0) = 1/2");
  check(close(retarding_coefficient(4, 1.5), 1.0 / 9.0, 1e-15), "k(c=4, zeta=1.5) = 1/9");
  check(close(retarding_coefficient(3, -1.0), 0.75, 1e-15), "k(c=3, zeta=-1) = 3/4");

  // lambda = kv*vs + lambda_c (eq. 3), with kv = inf meaning no retardation
  Params p;
  p.kv = 0.005;
  p.lambda_c = 0.002;
  check(close(retarding_time(p, 2.0), 0.012, 1e-15), "lambda = kv*vs + lambda_c");
  p.kv = INF;
  p.lambda_c = 0.0;
  check(std::isinf(retarding_time(p, 0.0)), "kv = inf with vs = 0 gives lambda = inf");
  p.kv = 0.0;
  p.lambda_c = INF;
  check(std::isinf(retarding_time(p, 3.0)), "lambda_c = inf gives lambda = inf");

  // omega factor k^(dt/lambda) (eq. 2) and its limits
  check(close(omega_factor(0.5, 1e-5, 1e-3), std::pow(0.5, 0.01), 1e-15), "factor = k^(dt/lambda)");
  check(omega_factor(0.5, 1e-5, INF) == 1.0, "lambda = inf leaves omega");
  check(omega_factor(0.5, 1e-5, 0.0) == 0.0, "lambda = 0 stops omega");
  double w = 1.0;
  for (int n = 0; n < 1000; n++) w *= omega_factor(0.5, 1e-5, 2e-3);
  check(close(w, std::pow(0.5, 1000 * 1e-5 / 2e-3), 1e-12), "1000 steps give (1/2)^(t/lambda)");

  // hysteresis: start rolling at v >= vstart, stop at v < vstop
  Params h;
  h.vstart = 3.0;
  h.vstop = 0.1;
  check(!next_rolling_state(false, 2.999, h), "sliding below vstart stays sliding");
  check(next_rolling_state(false, 3.0, h), "sliding at vstart starts rolling");
  check(next_rolling_state(true, 0.1, h), "rolling at vstop keeps rolling");
  check(!next_rolling_state(true, 0.0999, h), "rolling below vstop stops");
  h.vstart = INF;
  h.vstop = INF;
  check(!next_rolling_state(false, 1e300, h), "vstart = inf never rolls");
  check(!next_rolling_state(true, 1e300, h), "vstop = inf always stops");
  h.vstart = 0.0;
  h.vstop = 0.0;
  check(next_rolling_state(false, 0.0, h), "vstart = 0 rolls at once");
  check(next_rolling_state(true, 0.0, h), "vstop = 0 never stops");

  // the tabulated step equals the plain law, inside and beyond its table
  Params t;
  t.zeta = 1.5;
  t.kv = 0.0;
  t.lambda_c = 0.004;
  StepTable fixed(t, 1e-5, 8);
  check(fixed.factor(3, fixed.lambda(7.0)) == omega_factor(retarding_coefficient(3, 1.5), 1e-5, 0.004),
        "table factor (constant lambda) = k^(dt/lambda)");
  check(close(fixed.factor(20, fixed.lambda(7.0)), omega_factor(retarding_coefficient(20, 1.5), 1e-5, 0.004), 1e-14),
        "factor beyond the table");
  check(!fixed.uses_shear_speed(), "kv = 0 does not need v_s");
  check(fixed.lambda_without_shear() == fixed.lambda(7.0), "kv = 0: lambda without v_s = lambda(v_s)");
  t.kv = 0.005;
  StepTable shear(t, 1e-5, 8);
  const double lam = shear.lambda(2.0);
  check(close(lam, 0.014, 1e-15), "table lambda = kv*vs + lambda_c");
  check(close(shear.factor(4, lam), omega_factor(retarding_coefficient(4, 1.5), 1e-5, lam), 1e-14),
        "table factor (shear-dependent lambda)");
  check(shear.uses_shear_speed(), "kv > 0 needs v_s");
  t.lambda_c = 0.0;
  t.kv = 0.0;
  check(StepTable(t, 1e-5, 8).factor(2, 0.0) == 0.0, "table: lambda = 0 stops omega");
  t.vstart = 0.0;
  t.vstop = 0.0;
  check(!StepTable(t, 1e-5, 8).uses_relative_speed(), "vstart = vstop = 0 does not need v_rel");
  for (bool was_rolling : {false, true})
    check(StepTable(t, 1e-5, 8).state_without_relative_speed() == next_rolling_state(was_rolling, 2.5, t),
          "vstart = vstop = 0: the state without v_rel is the hysteresis' (rolling)");
  Params sliding = t;
  sliding.vstart = sliding.vstop = INF;
  check(!StepTable(sliding, 1e-5, 8).uses_relative_speed(), "vstart = vstop = inf does not need v_rel");
  for (bool was_rolling : {false, true})
    check(StepTable(sliding, 1e-5, 8).state_without_relative_speed() ==
              next_rolling_state(was_rolling, 2.5, sliding),
          "vstart = vstop = inf: the state without v_rel is the hysteresis' (sliding)");
  t.vstart = 3.0;
  check(StepTable(t, 1e-5, 8).uses_relative_speed(), "vstart = 3 needs v_rel");

  return NativeTest::finish();
}
