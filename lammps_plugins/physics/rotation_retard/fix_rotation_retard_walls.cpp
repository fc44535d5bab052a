/* fix rotation/retard: the wall terms of the per-atom contact sums, which
 * start each step's sums (contact count, wall-contact count, speed flags,
 * speed sums), from the wall fixes' per-atom contact rows or, where every
 * wall keeps one, their lists of the atoms in contact. */

#include "fix_rotation_retard.h"

#include "atom.h"
#include "force.h"
#include "update.h"

#include "wall_contact_atoms.h"

#include "contact_kinematics.h"
#include "contact_speed_lanes.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// Owned atoms: wall contacts (column 1 of each wall fix's per-atom array),
// the speed flag, and the wall terms of the sums. Walls are taken as
// stationary, as every wall of the study-001 scenes is; the contact normal
// comes from the contact point on the wall (columns 5-7). The walls are the
// outer loop: each wall's array is read front to back, one stream at a time
// (atom-outer reads one row of every wall per atom: 14 walls in psm.in were
// 7 % of its loop). The sums come out in the same order, wall by wall.
// The first wall's pass also starts the sums and the last one also sets the
// speed flags, so n walls take n passes over the atoms, not n + 2 (these
// passes are memory traffic, one stream per array; bench_rotation_retard).
void FixRotationRetard::start_sums_with_walls()
{
  const int nlocal = atom->nlocal;
  const int nwalls = static_cast<int>(walls.size());
  bool listed = nwalls > 0 && wall_lists.size() == walls.size();
  for (size_t w = 0; listed && w < wall_lists.size(); w++)
    listed = wall_lists[w]->current(update->ntimestep, nlocal);
  if (listed) {
    start_sums_from_wall_lists();
  } else if (nwalls == 0) {
    for (int i = 0; i < nlocal; i++) {
      contact_count[i] = 0;
      speed_sums[i][VREL] = speed_sums[i][VSHEAR] = 0.0;
      wall_count[i] = 0;
      reads_speeds[i] = bb_reads_speeds;
    }
  }
  for (int w = 0; w < nwalls && !listed; w++) {
    const bool first = w == 0, last = w == nwalls - 1;
    if (bw_reads_speeds) {
      if (first && last) add_wall<true, true, true>(walls[w]);
      else if (first) add_wall<true, true, false>(walls[w]);
      else if (last) add_wall<true, false, true>(walls[w]);
      else add_wall<true, false, false>(walls[w]);
    } else {
      if (first && last) add_wall<false, true, true>(walls[w]);
      else if (first) add_wall<false, true, false>(walls[w]);
      else if (last) add_wall<false, false, true>(walls[w]);
      else add_wall<false, false, false>(walls[w]);
    }
  }
  // ghosts collect pair terms for their owners (reverse comm, newton on)
  const int nall = nlocal + atom->nghost;
  if (force->newton_pair && nall > nlocal) {
    memset(contact_count + nlocal, 0, sizeof(int) * (nall - nlocal));
    memset(&speed_sums[nlocal][0], 0, sizeof(double) * NSPEEDS * (nall - nlocal));
  }
}

// One wall's pass: FIRST starts the sums (no earlier wall), LAST writes the
// wall-contact count and the speed flag once every wall is in (an int array:
// the law's pass copies it into the output row it writes anyway, so this
// pass does not touch the rows).
template <bool SPEEDS, bool FIRST, bool LAST>
void FixRotationRetard::add_wall(Fix *wall)
{
  const int nlocal = atom->nlocal;
  double *const *contact = wall->array_atom;
  int *count = contact_count;
  // A wall fix clears every row of its array each step and fills the rows
  // of the atoms of its group in contact: an atom outside the group has no
  // contact, known from its mask (one int) without loading its row (64
  // bytes). Walls on fix wall/reach's groups leave most atoms out.
  // (A wall on group all: no mask to read.)
  const int *mask = atom->mask;
  const int wall_bit = wall->igroup == 0 ? 0 : wall->groupbit;
  // the wall's array is null on a rank that has never held an atom
  for (int i = 0; i < nlocal; i++) {
    const bool touches = contact && (!wall_bit || (mask[i] & wall_bit)) && contact[i][0] > 0.0;
    const int c = (FIRST ? 0 : count[i]) + touches;
    count[i] = c;
    if (SPEEDS) {
      if (FIRST) speed_sums[i][VREL] = speed_sums[i][VSHEAR] = 0.0;
      if (touches) add_wall_speeds(i, contact[i]);
    } else if (FIRST) {
      speed_sums[i][VREL] = speed_sums[i][VSHEAR] = 0.0;
    }
    if (LAST) {
      wall_count[i] = c;
      reads_speeds[i] = c > 0 ? bw_reads_speeds : bb_reads_speeds;
    }
  }
}

// A wall contact's two speeds (row: the wall's contact row of atom i, the
// contact point in columns 5-7): the atom's speed and the slip speed at the
// contact point, the wall at rest.
__attribute__((always_inline)) inline void FixRotationRetard::add_wall_speeds(int i, const double *row)
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  double n[3] = {x[i][0] - row[4], x[i][1] - row[5], x[i][2] - row[6]};
  const double d = sqrt(Contact::dot(n, n));
  const double dinv = d > 0.0 ? 1.0 / d : 0.0;
  for (double &component : n) component *= dinv;
  const double w_sum[3] = {radius[i] * omega[i][0], radius[i] * omega[i][1], radius[i] * omega[i][2]};
  double slip[3];
  Contact::slip(v[i], w_sum, n, slip);
  double *s = speed_sums[i];
  s[VREL] += sqrt(Contact::dot(v[i], v[i]));
  s[VSHEAR] += sqrt(Contact::dot(slip, slip));
}

// Walls that list their atoms in contact (fix wall/gran/opt): one pass
// starts the sums, the wall counts and the speed flags as for an atom with
// no wall contact, and each wall adds its listed atoms and sets their flags
// to the ball-wall set's; the same sums as add_wall's passes, wall by wall.
void FixRotationRetard::start_sums_from_wall_lists()
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    contact_count[i] = 0;
    wall_count[i] = 0;
    speed_sums[i][VREL] = speed_sums[i][VSHEAR] = 0.0;
    reads_speeds[i] = bb_reads_speeds;
  }
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  const double *radius = atom->radius;
  ContactSpeeds::Batch b;
  for (size_t w = 0; w < walls.size(); w++) {
    const WallContactAtoms &listed = *wall_lists[w];
    double *const *contact = walls[w]->array_atom;
    for (int k = 0; k < listed.count; k++) {
      const int i = listed.atoms[k];
      contact_count[i]++;
      wall_count[i]++;
      reads_speeds[i] = bw_reads_speeds;
    }
    if (!bw_reads_speeds) continue;
    // add_wall_speeds for the listed atoms, in batches, added in list order
    for (int start = 0; start < listed.count; start += ContactSpeeds::Batch::SIZE) {
      b.n = 0;
      for (int k = start; k < listed.count && b.n < ContactSpeeds::Batch::SIZE; k++) {
        const int i = listed.atoms[k], l = b.n++;
        const double *row = contact[i];
        for (int c = 0; c < 3; c++) {
          b.d[c][l] = x[i][c] - row[4 + c];
          b.v_rel[c][l] = v[i][c];
          b.w_sum[c][l] = radius[i] * omega[i][c];
        }
      }
      ContactSpeeds::solve(b);
      for (int l = 0; l < b.n; l++) {
        double *sums = speed_sums[listed.atoms[start + l]];
        sums[VREL] += b.vrel[l];
        sums[VSHEAR] += b.vshear[l];
      }
    }
  }
}
