/* pair_style granular/opt's force loop in atomic systems: the touching
 * pairs are gathered into a batch (contact_law_batch.h), solved together,
 * and their forces and torques added in the pair loop's order, so the sums
 * are those of the one-pair-at-a-time loop (compute_with_special_bonds, kept
 * for molecular systems, whose special-bond factors it applies) to the last
 * bit.
 *
 * Equivalence: the law of a pair reads positions, velocities, spins and its
 * own history, none of which the loop writes, so solving i's pairs before
 * adding any of them changes nothing; and the adds run in the loop's order,
 * i's own sums in registers from its first pair to its last, as before. */

#include "pair_granular_opt.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include "contact_law_batch.h"
#include "neigh_history_head.h"

using namespace LAMMPS_NS;

namespace {
// the pair loop's view of the batch: whose pair each contact is, and the
// history it advances
struct BatchPairs {
  int i[HookeContact::Batch::SIZE];
  int j[HookeContact::Batch::SIZE];
  double *history[HookeContact::Batch::SIZE];
};
}    // namespace

template <bool RECORD> void PairGranularOpt::compute_batched()
{
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double dt = update->dt;
  const bool advance = !update->setupflag;

  const NeighHistoryHead *head = checked_history_head();
  int **firsttouch = head->firstflag;
  double **firsthistory = head->firstvalue;

  const int inum = list->inum;
  if (inum == 0) return;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  const double *x = atom->x[0], *v = atom->v[0], *omega = atom->omega[0];
  double *f = atom->f[0], *torque = atom->torque[0];

  HookeContact::Batch &b = *batch;
  BatchPairs pairs;
  b.n = 0;
  int open = -1;    // the atom whose sums are in fi, ti
  double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0};

  auto add_batch = [&]() {
    HookeContact::solve(b, dt, advance);
    for (int k = 0; k < b.n; k++) {
      const int i = pairs.i[k], j = pairs.j[k];
      if (i != open) {
        if (open >= 0)
          for (int c = 0; c < 3; c++) {
            f[3 * open + c] = fi[c];
            torque[3 * open + c] = ti[c];
          }
        open = i;
        for (int c = 0; c < 3; c++) {
          fi[c] = f[3 * i + c];
          ti[c] = torque[3 * i + c];
        }
      }
      double *h = pairs.history[k];
      for (int c = 0; c < 3; c++) h[c] = b.xi[c][k];
      const bool to_j = newton_pair || j < nlocal;
      for (int c = 0; c < 3; c++) {
        const double fk = b.force[c][k];
        fi[c] += fk;
        ti[c] += b.torque_i[c][k];
        if (to_j) {
          f[3 * j + c] -= fk;
          torque[3 * j + c] += b.torque_j[c][k];
        }
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, b.force[0][k], b.force[1][k],
                     b.force[2][k], b.dx[0][k], b.dx[1][k], b.dx[2][k]);
    }
    b.n = 0;
  };

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2], radi = radius[i];
    const double *vi = v + 3 * i, *wi = omega + 3 * i;
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    const int jnum = numneigh[i];
    if (RECORD) grow_contacts(2 * jnum);    // at most every neighbour touches
    int *record = RECORD ? contacts.pairs + 2 * contacts.npairs : nullptr;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = xi - x[3 * j], dy = yi - x[3 * j + 1], dz = zi - x[3 * j + 2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radj = radius[j];
      const double radsum = radi + radj;
      double *xi_history = allhistory + HISTORY_SIZE * jj;
      if (rsq >= radsum * radsum) {
        // a pair that stopped touching forgets its spring
        if (touch[jj]) {
          touch[jj] = 0;
          xi_history[0] = xi_history[1] = xi_history[2] = 0.0;
        }
        continue;
      }
      touch[jj] = 1;
      if (RECORD) {
        *record++ = i;
        *record++ = j;
      }
      if (b.n == HookeContact::Batch::SIZE) add_batch();
      const int k = b.n++;
      const double *vj = v + 3 * j, *wj = omega + 3 * j;
      b.dx[0][k] = dx;
      b.dx[1][k] = dy;
      b.dx[2][k] = dz;
      b.rsq[k] = rsq;
      b.radi[k] = radi;
      b.radj[k] = radj;
      for (int d = 0; d < 3; d++) {
        b.vr[d][k] = vi[d] - vj[d];
        b.wr[d][k] = radi * wi[d] + radj * wj[d];
        b.xi[d][k] = xi_history[d];
      }
      double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
      if (mask[i] & freeze_group_bit) meff = rmass[j];
      if (mask[j] & freeze_group_bit) meff = rmass[i];
      const HookeContact::Coeffs &c = coeffs[itype][type[j]];
      b.meff[k] = meff;
      b.kn[k] = c.kn;
      b.damp[k] = c.damp;
      b.kt[k] = c.kt;
      b.xt[k] = c.xt;
      b.mu[k] = c.mu;
      b.restitution[k] = c.damping == HookeContact::COEFF_RESTITUTION;
      pairs.i[k] = i;
      pairs.j[k] = j;
      pairs.history[k] = xi_history;
    }
    if (RECORD) {
      // i's count from the totals before and after its run (no count kept
      // through the loop: one more live register slowed it by 3 %)
      const int before = contacts.npairs;
      contacts.npairs = static_cast<int>(record - contacts.pairs) / 2;
      contacts.first_counts[i] = contacts.npairs - before;
    }
  }
  add_batch();
  if (open >= 0)
    for (int c = 0; c < 3; c++) {
      f[3 * open + c] = fi[c];
      torque[3 * open + c] = ti[c];
    }
}

template void PairGranularOpt::compute_batched<false>();
template void PairGranularOpt::compute_batched<true>();
