/* The pair style's own record of which neighbour pairs are in contact: the
 * per-neighbour touch flags that LAMMPS's granular pair styles keep in their
 * neighbour-history fix (FixNeighHistory, ID NEIGH_HISTORY_*), set on every
 * force call to rsq < (r_i + r_j)^2. Reading them lets fix rotation/retard
 * count contacts without sweeping the pair list a second time (issue 17).
 *
 * The lammps wheel ships no fix_neigh_history.h: common/neigh_history_head.h
 * names the public fields at the head of that class, and attach() checks,
 * before anything is read, that the field that should point at the pair
 * style does; any mismatch leaves the flags unused (the caller sweeps the
 * list instead). */

#ifndef GRANULAR_AVALANCHES_PAIR_TOUCH_FLAGS_H
#define GRANULAR_AVALANCHES_PAIR_TOUCH_FLAGS_H

#include "pointers.h"

#include <string>

namespace LAMMPS_NS {

class PairTouchFlags {
 public:
  // Finds the touch flags of force->pair. Returns "" when they can be used,
  // else why not (in words for an error or log message).
  std::string attach(class LAMMPS *lmp);

  // The flags of the pair style's neighbour list, indexed [i][jj] as the
  // list's firstneigh; false when the fix's record no longer matches the
  // atoms of this rank (checked on every call, a few integer compares).
  bool flags(const class Atom *atom, int **&touch_flags) const;
  class NeighList *list() const;

 private:
  class Fix *history = nullptr;
  class Pair *pair = nullptr;
};

}    // namespace LAMMPS_NS

#endif
