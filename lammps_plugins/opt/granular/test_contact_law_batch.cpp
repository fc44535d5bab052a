// Native test: contact_law_batch.h's lanes give contact_law.h's scalar
// contact to the last bit, for random contacts that stick and slide, whose
// history is rotated or not, with zero springs, both damping models, on
// normal steps and on the setup call (no advance). Built with the plugin's
// flags (lammps_plugins/Makefile), so the lanes are the plugin's.

#include "contact_law.h"
#include "contact_law_batch.h"
#include "native_test.h"

#include <cstdint>
#include <cstring>
#include <vector>

using namespace HookeContact;
using NativeTest::check;

namespace {
struct Lcg {
  std::uint64_t s = 0x2545F4914F6CDD1DULL;
  double uniform()    // in [0, 1)
  {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
  double between(double a, double b) { return a + (b - a) * uniform(); }
};

bool same_bits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

struct Case {
  Coeffs c;
  double dx[3], rsq, radi, radj, vi[3], vj[3], wi[3], wj[3], meff, xi[3];
};

Case random_case(Lcg &g)
{
  Case k;
  k.c.kn = g.between(1e2, 1e5);
  k.c.damping = g.uniform() < 0.5 ? COEFF_RESTITUTION : MASS_VELOCITY;
  k.c.damp = k.c.damping == COEFF_RESTITUTION ? restitution_damping(g.between(0.1, 1.0)) : g.between(0.0, 50.0);
  k.c.kt = g.between(0.2, 1.0) * k.c.kn;
  k.c.xt = g.between(0.0, 1.0);
  k.c.mu = g.between(0.0, 0.8);
  k.radi = g.between(0.002, 0.004);
  k.radj = g.between(0.002, 0.004);
  // a unit direction, and a distance inside the contact (overlaps up to 5 %)
  double u[3], norm = 0.0;
  for (double &x : u) {
    x = g.between(-1.0, 1.0);
    norm += x * x;
  }
  norm = std::sqrt(norm);
  const double r = (k.radi + k.radj) * g.between(0.95, 1.0);
  for (int d = 0; d < 3; d++) k.dx[d] = r * u[d] / norm;
  k.rsq = k.dx[0] * k.dx[0] + k.dx[1] * k.dx[1] + k.dx[2] * k.dx[2];
  for (int d = 0; d < 3; d++) {
    k.vi[d] = g.between(-0.2, 0.2);
    k.vj[d] = g.between(-0.2, 0.2);
    k.wi[d] = g.between(-30.0, 30.0);
    k.wj[d] = g.between(-30.0, 30.0);
  }
  k.meff = g.between(1e-4, 1e-3);
  // springs: none, small (sticking), large (sliding), along the normal (rotated)
  const double kind = g.uniform();
  const double size = kind < 0.15 ? 0.0 : (kind < 0.55 ? 1e-7 : 1e-4);
  for (int d = 0; d < 3; d++) k.xi[d] = size * g.between(-1.0, 1.0);
  if (kind > 0.85)
    for (int d = 0; d < 3; d++) k.xi[d] = 1e-5 * u[d] / norm;
  return k;
}

// runs every case through both laws; counts where they differ
struct Outcome {
  int force = 0, torque = 0, history = 0, zero_spring = 0;
};

Outcome compare(const std::vector<Case> &cases, bool advance, double dt)
{
  Outcome o;
  Batch b;
  std::vector<Result> scalar(cases.size());
  std::vector<Case> after = cases;
  for (size_t n = 0; n < cases.size(); n++) {
    Case &k = after[n];
    contact(k.c, k.dx, k.rsq, k.radi, k.radj, k.vi, k.vj, k.wi, k.wj, k.meff, dt, advance, k.xi, scalar[n]);
  }
  for (size_t start = 0; start < cases.size(); start += Batch::SIZE) {
    b.n = 0;
    for (size_t n = start; n < cases.size() && b.n < Batch::SIZE; n++) {
      const Case &k = cases[n];
      const int l = b.n++;
      for (int d = 0; d < 3; d++) {
        b.dx[d][l] = k.dx[d];
        b.vr[d][l] = k.vi[d] - k.vj[d];
        b.wr[d][l] = k.radi * k.wi[d] + k.radj * k.wj[d];
        b.xi[d][l] = k.xi[d];
      }
      b.rsq[l] = k.rsq;
      b.radi[l] = k.radi;
      b.radj[l] = k.radj;
      b.meff[l] = k.meff;
      b.kn[l] = k.c.kn;
      b.damp[l] = k.c.damp;
      b.kt[l] = k.c.kt;
      b.xt[l] = k.c.xt;
      b.mu[l] = k.c.mu;
      b.restitution[l] = k.c.damping == COEFF_RESTITUTION;
    }
    solve(b, dt, advance);
    for (int l = 0; l < b.n; l++) {
      const size_t n = start + l;
      const Result &s = scalar[n];
      for (int d = 0; d < 3; d++) {
        o.force += !same_bits(b.force[d][l], s.force[d]);
        o.torque += !same_bits(b.torque_i[d][l], s.torque_i[d]) + !same_bits(b.torque_j[d][l], s.torque_j[d]);
        o.history += !same_bits(b.xi[d][l], after[n].xi[d]);
      }
      // zero springs take neither the rotation nor the reset
      const double *x0 = cases[n].xi;
      o.zero_spring += x0[0] == 0.0 && x0[1] == 0.0 && x0[2] == 0.0;
    }
  }
  return o;
}

// The wall form (fix wall/gran/opt's region contacts): the case's ball
// against a wall at distance r < radi along dx, of curvature radius radj
// (0, a plane, for a third of the cases), the wall at rest; the count of
// outputs that differ.
int compare_walls(const std::vector<Case> &cases, bool advance, double dt)
{
  const double still[3] = {0.0, 0.0, 0.0};
  int differ = 0;
  Batch b;
  std::vector<Case> walls = cases;
  for (size_t n = 0; n < walls.size(); n++) {
    Case &k = walls[n];
    const double r = std::sqrt(k.rsq);
    const double scale = k.radi * (0.95 + 0.05 * (static_cast<double>(n % 7) / 7.0)) / r;
    for (double &d : k.dx) d *= scale;
    if (n % 3 == 0) k.radj = 0.0;
    k.c = cases[0].c;    // a wall's one coefficient set
  }
  b.wall = cases[0].c;
  for (size_t start = 0; start < walls.size(); start += Batch::SIZE) {
    b.n = 0;
    std::vector<Result> scalar;
    std::vector<Case> after;
    for (size_t n = start; n < walls.size() && b.n < Batch::SIZE; n++) {
      Case k = walls[n];
      const double r = std::sqrt(k.dx[0] * k.dx[0] + k.dx[1] * k.dx[1] + k.dx[2] * k.dx[2]);
      const int l = b.n++;
      for (int d = 0; d < 3; d++) {
        b.dx[d][l] = k.dx[d];
        b.vr[d][l] = k.vi[d] - still[d];
        b.wr[d][l] = k.radi * k.wi[d] + k.radj * still[d];
        b.xi[d][l] = k.xi[d];
      }
      b.r[l] = r;
      b.radi[l] = k.radi;
      b.radj[l] = k.radj;
      b.meff[l] = k.meff;
      Result out;
      contact_at<true>(k.c, k.dx, r, k.radi, k.radi, k.radj, k.vi, still, k.wi, still, k.meff, dt, advance,
                       k.xi, out);
      scalar.push_back(out);
      after.push_back(k);
    }
    solve_walls(b, dt, advance);
    for (int l = 0; l < b.n; l++)
      for (int d = 0; d < 3; d++)
        differ += !same_bits(b.force[d][l], scalar[l].force[d]) +
            !same_bits(b.torque_i[d][l], scalar[l].torque_i[d]) + !same_bits(b.xi[d][l], after[l].xi[d]);
  }
  return differ;
}

// how many cases slide: |F_t| at the Coulomb cap, recomputed from the scalar law's inputs
int count_sliding(const std::vector<Case> &cases, double dt)
{
  int sliding = 0;
  for (const Case &k : cases) {
    Case a = k, b = k;
    Result ra, rb;
    contact(a.c, a.dx, a.rsq, a.radi, a.radj, a.vi, a.vj, a.wi, a.wj, a.meff, dt, true, a.xi, ra);
    b.c.mu = 1e30;    // no cap: the history only advances
    contact(b.c, b.dx, b.rsq, b.radi, b.radj, b.vi, b.vj, b.wi, b.wj, b.meff, dt, true, b.xi, rb);
    sliding += !(a.xi[0] == b.xi[0] && a.xi[1] == b.xi[1] && a.xi[2] == b.xi[2]);
  }
  return sliding;
}
}    // namespace

int main()
{
  Lcg g;
  std::vector<Case> cases;
  for (int n = 0; n < 5000; n++) cases.push_back(random_case(g));
  const double dt = 1e-5;

  const Outcome run = compare(cases, true, dt);
  check(run.force == 0, "batch forces equal the scalar law's bit for bit");
  check(run.torque == 0, "batch torques (i and j) equal the scalar law's bit for bit");
  check(run.history == 0, "batch springs equal the scalar law's bit for bit");
  const Outcome setup = compare(cases, false, dt);
  check(setup.force == 0 && setup.torque == 0 && setup.history == 0,
        "setup call (no advance): batch equals the scalar law bit for bit");
  check(compare_walls(cases, true, dt) == 0, "wall contacts: batch forces, torques and springs equal the scalar law's");
  check(compare_walls(cases, false, dt) == 0, "wall contacts, setup call: batch equals the scalar law");
  const int sliding = count_sliding(cases, dt);
  std::printf("# %d of %zu cases slide\n", sliding, cases.size());
  check(sliding > 500 && sliding < 4500, "the cases both slide and stick");
  check(run.zero_spring > 300, "the cases include zero springs");
  return NativeTest::finish();
}
