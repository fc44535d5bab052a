/* The harness of the kernels' native tests (no LAMMPS): each check prints
 * "ok   <what>" or "FAIL <what>", finish() prints "<n> passed, <m> failed"
 * and returns m, the exit status. tests/plugins/test_native_kernels.py
 * builds and runs every test_*.cpp and counts the lines. */

#ifndef GRANULAR_AVALANCHES_NATIVE_TEST_H
#define GRANULAR_AVALANCHES_NATIVE_TEST_H

#include <cmath>
#include <cstdio>

namespace NativeTest {

struct Tally {
  int passed = 0, failed = 0;
};

inline Tally &tally()
{
  static Tally t;
  return t;
}

inline void check(bool ok, const char *what)
{
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  (ok ? tally().passed : tally().failed)++;
}

// |a - b| <= atol + rtol |b|
inline bool close(double a, double b, double rtol, double atol = 0.0)
{
  return std::fabs(a - b) <= atol + rtol * std::fabs(b);
}

inline int finish()
{
  std::printf("%d passed, %d failed\n", tally().passed, tally().failed);
  return tally().failed;
}

}    // namespace NativeTest

#endif
