/* The public fields that open LAMMPS's FixNeighHistory (the per-neighbour
 * contact history and touch flags of the granular pair styles), for plugins
 * built against the lammps wheel, which ships no fix_neigh_history.h.
 *
 * The fields are named here in the order of LAMMPS 22 Jul 2025
 * (src/fix_neigh_history.h: nlocal_neigh, nall_neigh, use_bit_flag,
 * firstflag, firstvalue, pair, right after Fix's own members). A plugin
 * reads or sets them only through a fix whose style is NEIGH_HISTORY, and
 * checks a field it can verify (the pair pointer, the atom counts) before it
 * trusts the others: physics/rotation_retard/pair_touch_flags.cpp,
 * opt/granular/pair_granular_opt.cpp. */

#ifndef GRANULAR_AVALANCHES_NEIGH_HISTORY_HEAD_H
#define GRANULAR_AVALANCHES_NEIGH_HISTORY_HEAD_H

#include "fix.h"

#include <cstring>

namespace LAMMPS_NS {

struct NeighHistoryHead : public Fix {
  int nlocal_neigh;      // nlocal when the per-neighbour arrays were laid out (last build)
  int nall_neigh;        // nlocal + nghost then
  int use_bit_flag;      // the neighbour build marks overlapping pairs (1) or not (0)
  int **firstflag;       // touch flag of each neighbour of each owned atom, as pair->list
  double **firstvalue;   // its history values, dnum per neighbour
  class Pair *pair;      // the pair style whose history this is

  // The head of fix, or null when fix is not a NEIGH_HISTORY fix.
  static NeighHistoryHead *of(Fix *fix)
  {
    if (!fix || strcmp(fix->style, "NEIGH_HISTORY") != 0) return nullptr;
    return static_cast<NeighHistoryHead *>(fix);
  }

  // The per-neighbour arrays describe this rank's atoms as they are now
  // (they are laid out again after every neighbour build; a rank that has
  // never held an atom has none).
  bool matches(int nlocal, int nghost) const
  {
    return (firstflag || nlocal == 0) && nlocal_neigh == nlocal && nall_neigh == nlocal + nghost;
  }
};

}    // namespace LAMMPS_NS

#endif
