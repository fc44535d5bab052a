/* fix rotation/retard: the per-atom contact sums the law reads (contact
 * count, sum of centre relative speeds, sum of contact-point slip speeds)
 * from pair neighbours in overlap, and the ghost communication they need.
 * The wall terms, which start the sums, are in fix_rotation_retard_walls.cpp. */

#include "fix_rotation_retard.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include "pair_contact_list.h"

#include "contact_kinematics.h"
#include "contact_speed_lanes.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// The two speeds of a pair in contact (dx = x_i - x_j, rsq = |dx|^2), the
// centre relative speed |v_i - v_j| and the slip speed at the contact point:
// added to i's running sums, and to j's sums where this rank keeps them.
// (always inlined: it sits in the pair passes' inner loops)
__attribute__((always_inline)) inline void FixRotationRetard::add_pair_speeds(
    int i, int j, double dx, double dy, double dz, double rsq, bool to_j, double &vrel_i,
    double &vshear_i)
{
  double **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  const double v_rel[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
  const double r = sqrt(rsq);
  const double rinv = r > 0.0 ? 1.0 / r : 0.0;
  const double n[3] = {dx * rinv, dy * rinv, dz * rinv};    // from j to i
  const double ri = radius[i];
  const double w_sum[3] = {ri * omega[i][0] + radius[j] * omega[j][0],
                           ri * omega[i][1] + radius[j] * omega[j][1],
                           ri * omega[i][2] + radius[j] * omega[j][2]};
  double s[3];
  Contact::slip(v_rel, w_sum, n, s);
  const double vrel = sqrt(Contact::dot(v_rel, v_rel));
  const double vshear = sqrt(Contact::dot(s, s));
  vrel_i += vrel;
  vshear_i += vshear;
  if (to_j) {    // the rows are contiguous: no row-pointer load per j
    double *row_j = &speed_sums[0][0] + NSPEEDS * j;
    row_j[VREL] += vrel;
    row_j[VSHEAR] += vshear;
  }
}

// Sum over pairs in contact of the contact count and, where the parameter
// set of either atom reads them, the centre relative speed |v_i - v_j| and
// the shear speed at the contact point. Skipping the speeds where no set
// reads them (e.g. the ball-ball rows of Table 2) is what keeps this loop
// cheap next to the pair style's own.
//
// Which pairs are in contact: the pair style's touch flags, set on this
// step's force call (FROM_TOUCH), or r_ij < r_i + r_j tested here; the same
// pairs, since positions do not change between the force call and the end
// of the step. The flags spare the distance of every pair not in contact,
// most of a list that reaches a skin beyond the contact distance.
void FixRotationRetard::accumulate_pair_contacts()
{
  if (contact_list) {
    if (!contact_list->current(update->ntimestep, atom->nlocal, atom->nghost))
      error->one(FLERR, "Fix rotation/retard: pair style {}'s contact list is not from this "
                 "step's force call (is the pair style's compute turned off?); rerun with "
                 "pair_contacts sweep", force->pair_style);
    accumulate_listed(*contact_list);
  } else if (from_touch) {
    int **flags = nullptr;
    if (!touch.flags(atom, flags))
      error->one(FLERR, "Fix rotation/retard: the touch flags of pair style {} no longer match "
                 "this rank's atoms; rerun with pair_contacts sweep", force->pair_style);
    accumulate_pairs<true>(touch.list(), flags);
  } else {
    accumulate_pairs<false>(list, nullptr);
  }
}

template <bool FROM_TOUCH>
void FixRotationRetard::accumulate_pairs(NeighList *pairs, int **touch_flags)
{
  double **x = atom->x;
  double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool any_speeds = speeds_used;
  int *count = contact_count;
  const int *reads = reads_speeds;

  for (int ii = 0; ii < pairs->inum; ii++) {
    const int i = pairs->ilist[ii];
    const int *jlist = pairs->firstneigh[i];
    const int *touching = FROM_TOUCH ? touch_flags[i] : nullptr;
    const int jnum = pairs->numneigh[i];
    // i's position and radius are read where a pair needs them: with the
    // touch flags, only the pairs whose speeds are read (loaded for every i,
    // they were among the pass's costliest instructions in perf of
    // bench_rotation_retard's CS5 rows)
    const double *xi = x[i];
    const int i_reads = any_speeds ? reads[i] : 0;
    int count_i = 0;    // an integer: no floating-point add chain through the loop
    double vrel_i = 0.0, vshear_i = 0.0;
    bool i_has_speeds = false;    // i's row of speed_sums is touched only then
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool to_j = newton_pair || j < nlocal;
      double dx, dy, dz, rsq;
      if (FROM_TOUCH) {
        // Whether a neighbour touches is a coin toss to the branch predictor:
        // the count is added without a branch (0 or 1), and only the pairs
        // whose speeds are read, usually few, take one. (Ghosts carry speed
        // flags only when a set reads speeds.)
        const int t = touching[jj];
        count_i += t;
        if (to_j) count[j] += t;
        if (!any_speeds) continue;
        if (!(t & (i_reads | reads[j]))) continue;
        dx = xi[0] - x[j][0], dy = xi[1] - x[j][1], dz = xi[2] - x[j][2];
        rsq = dx * dx + dy * dy + dz * dz;
      } else {
        dx = xi[0] - x[j][0], dy = xi[1] - x[j][1], dz = xi[2] - x[j][2];
        rsq = dx * dx + dy * dy + dz * dz;
        const double radsum = radius[i] + radius[j];
        if (rsq >= radsum * radsum) continue;
        count_i++;
        if (to_j) count[j]++;
        if (!i_reads && !(any_speeds && reads[j])) continue;
      }

      add_pair_speeds(i, j, dx, dy, dz, rsq, to_j, vrel_i, vshear_i);
      i_has_speeds = true;
    }
    count[i] += count_i;
    if (i_has_speeds) {
      speed_sums[i][VREL] += vrel_i;
      speed_sums[i][VSHEAR] += vshear_i;
    }
  }
}

// The same sums from the pair style's list of the pairs in contact: the
// pairs of the touch-flag pass, in its order (the pair loop's), so the sums
// are added in the same order and agree to the last bit. The first atoms'
// counts come counted (PairContactList::first_counts); the speeds pass reads
// the list only where a set reads speeds, and only the pairs with an atom
// that reads them take more than two loads.
void FixRotationRetard::accumulate_listed(const PairContactList &pairs)
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  int *count = contact_count;
  const int *pair = pairs.pairs;
  const int npairs = pairs.npairs;
  const int *first_count = pairs.first_counts;
  for (int i = 0; i < nlocal; i++) count[i] += first_count[i];
  // second atoms: with newton off a ghost's pairs are counted on its owner's rank too
  if (!speeds_used) {
    if (newton_pair) {
      for (int k = 0; k < npairs; k++) count[pair[2 * k + 1]]++;
    } else {
      for (int k = 0; k < npairs; k++) count[pair[2 * k + 1]] += pair[2 * k + 1] < nlocal;
    }
    return;
  }

  // The speeds in the same pass: i's own terms are summed apart and added
  // before any later pair adds to the sums (where i's run of pairs ends, or
  // at the next pair whose speeds are read), as the touch-flag pass adds
  // them after i's neighbours. The pairs whose speeds are read are solved
  // in batches (contact_speed_lanes.h) and added in the order found.
  double **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  const int *reads = reads_speeds;
  ContactSpeeds::Batch b;
  int first[ContactSpeeds::Batch::SIZE], second[ContactSpeeds::Batch::SIZE];
  int i_run = -1;
  double vrel_i = 0.0, vshear_i = 0.0;
  auto add_batch = [&]() {
    ContactSpeeds::solve(b);
    for (int k = 0; k < b.n; k++) {
      const int i = first[k], j = second[k];
      if (i != i_run) {
        if (i_run >= 0) {
          speed_sums[i_run][VREL] += vrel_i;
          speed_sums[i_run][VSHEAR] += vshear_i;
        }
        i_run = i;
        vrel_i = vshear_i = 0.0;
      }
      vrel_i += b.vrel[k];
      vshear_i += b.vshear[k];
      if (newton_pair || j < nlocal) {
        double *row_j = &speed_sums[0][0] + NSPEEDS * j;
        row_j[VREL] += b.vrel[k];
        row_j[VSHEAR] += b.vshear[k];
      }
    }
    b.n = 0;
  };
  b.n = 0;
  for (int k = 0; k < npairs; k++) {
    const int i = pair[2 * k], j = pair[2 * k + 1];
    count[j] += newton_pair || j < nlocal;
    if (!(reads[i] | reads[j])) continue;
    if (b.n == ContactSpeeds::Batch::SIZE) add_batch();
    const int l = b.n++;
    const double ri = radius[i], rj = radius[j];
    for (int c = 0; c < 3; c++) {
      b.d[c][l] = x[i][c] - x[j][c];
      b.v_rel[c][l] = v[i][c] - v[j][c];
      b.w_sum[c][l] = ri * omega[i][c] + rj * omega[j][c];
    }
    first[l] = i;
    second[l] = j;
  }
  add_batch();
  if (i_run >= 0) {
    speed_sums[i_run][VREL] += vrel_i;
    speed_sums[i_run][VSHEAR] += vshear_i;
  }
}

int FixRotationRetard::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  double **v = atom->v, **omega = atom->omega;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    buf[m++] = v[j][0];
    buf[m++] = v[j][1];
    buf[m++] = v[j][2];
    buf[m++] = omega[j][0];
    buf[m++] = omega[j][1];
    buf[m++] = omega[j][2];
    buf[m++] = reads_speeds[j];
  }
  return m;
}

void FixRotationRetard::unpack_forward_comm(int n, int first, double *buf)
{
  double **v = atom->v, **omega = atom->omega;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    v[i][0] = buf[m++];
    v[i][1] = buf[m++];
    v[i][2] = buf[m++];
    omega[i][0] = buf[m++];
    omega[i][1] = buf[m++];
    omega[i][2] = buf[m++];
    reads_speeds[i] = static_cast<int>(buf[m++]);
  }
}

int FixRotationRetard::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = contact_count[i];
    buf[m++] = speed_sums[i][VREL];
    buf[m++] = speed_sums[i][VSHEAR];
  }
  return m;
}

void FixRotationRetard::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    contact_count[j] += static_cast<int>(buf[m++]);
    speed_sums[j][VREL] += buf[m++];
    speed_sums[j][VSHEAR] += buf[m++];
  }
}

