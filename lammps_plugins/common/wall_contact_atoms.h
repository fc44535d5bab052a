/* The owned atoms a fix wall/gran/opt or wall/gran/region/opt touched on its last force call, in
 * atom order, each once, so that fix rotation/retard counts wall contacts
 * from them instead of a pass over every atom's contact row per wall.
 *
 * Plain data shared by two plugins: the wall fix hands out its instance
 * through Fix::extract("contact_atoms") and rewrites it on every force call.
 * A reader checks `step` and `nlocal` against the present ones before it
 * trusts the indices. */

#ifndef GRANULAR_AVALANCHES_WALL_CONTACT_ATOMS_H
#define GRANULAR_AVALANCHES_WALL_CONTACT_ATOMS_H

#include "lmptype.h"

#include <cstring>

namespace LAMMPS_NS {

struct WallContactAtoms {
  static constexpr int LAYOUT = 1;    // bumped whenever a field changes
  int layout = LAYOUT;
  bigint step = -1;          // update->ntimestep of the force call that filled it
  int nlocal = -1;           // the owned atoms then
  int count = 0;             // atoms[0 .. count) in increasing order
  int *atoms = nullptr;
  int capacity = 0;          // ints allocated (the wall fix owns the array)

  bool current(bigint now, int nlocal_now) const { return step == now && nlocal == nlocal_now; }
};

// The wall styles that hand out a WallContactAtoms (the /opt twins).
inline bool lists_contact_atoms(const char *style)
{
  return std::strcmp(style, "wall/gran/opt") == 0 || std::strcmp(style, "wall/gran/region/opt") == 0;
}

// Every style with fix wall/gran's per-atom contact rows: stock and /opt.
inline bool is_wall_gran(const char *style)
{
  return std::strcmp(style, "wall/gran") == 0 || std::strcmp(style, "wall/gran/region") == 0 ||
      lists_contact_atoms(style);
}

}    // namespace LAMMPS_NS

#endif
