/* The pairs in contact that pair_style granular/opt found on its last force
 * call, written in its own loop when a fix asks for them, so that fix
 * rotation/retard counts contacts without a second pass over the neighbour
 * list (issue 17: that pass, with its per-atom list pointers and a load per
 * neighbour, was the fix's largest cost in the chute).
 *
 * Plain data shared by two plugins: the pair style hands out its instance
 * through Pair::extract("contact_pairs"), the reader sets `wanted`, and from
 * then on each force call rewrites the list. A reader checks `step`, `nlocal`
 * and `nghost` against the present ones before it trusts the indices. */

#ifndef GRANULAR_AVALANCHES_PAIR_CONTACT_LIST_H
#define GRANULAR_AVALANCHES_PAIR_CONTACT_LIST_H

#include "lmptype.h"

namespace LAMMPS_NS {

struct PairContactList {
  static constexpr int LAYOUT = 2;    // bumped whenever a field changes
  int layout = LAYOUT;
  bool wanted = false;       // set by a reader; the pair style fills the list only then
  bigint step = -1;          // update->ntimestep of the force call that filled it
  int nlocal = -1;           // the atom counts then
  int nghost = -1;
  int npairs = 0;            // pairs[2k] = i (owned), pairs[2k + 1] = j (owned or ghost),
  int *pairs = nullptr;      // in the pair loop's order: i's contacts are consecutive
  int capacity = 0;          // ints allocated (the pair style owns the array)
  // first_counts[i]: the listed pairs whose first atom is owned atom i,
  // written once per i by the pair loop, where the count sits in a
  // register. (A reader that counted them from the list itself had a
  // store-to-load chain on i's count and a branch where i's run ends: the
  // retarder's costliest part in bench_rotation_retard. The second atoms'
  // counts are adds to scattered atoms, cheaper in the reader's own pass
  // than among the contact law's registers.)
  int *first_counts = nullptr;
  int first_counts_capacity = 0;

  bool current(bigint now, int nlocal_now, int nghost_now) const
  {
    return step == now && nlocal == nlocal_now && nghost == nghost_now;
  }
};

}    // namespace LAMMPS_NS

#endif
