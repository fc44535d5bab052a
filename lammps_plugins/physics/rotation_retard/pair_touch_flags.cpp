/* Reads a granular pair style's touch flags (pair_touch_flags.h). */

#include "pair_touch_flags.h"

#include "atom.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"

#include "neigh_history_head.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {

// Styles whose flag means exactly "r_ij < r_i + r_j" on the last force call.
// (pair granular with JKR or DMT keeps contacts beyond overlap: excluded by
// beyond_contact below; molecular systems: pair granular skips excluded
// special pairs without updating their flag.)
bool flags_mean_overlap(const char *style)
{
  return strcmp(style, "granular") == 0 || strcmp(style, "granular/opt") == 0 ||
      strcmp(style, "gran/hooke/history") == 0 || strcmp(style, "gran/hertz/history") == 0;
}

}    // namespace

std::string PairTouchFlags::attach(LAMMPS *lmp)
{
  history = nullptr;
  pair = lmp->force->pair;
  if (!pair) return "no pair style is defined";
  const char *style = lmp->force->pair_style;
  if (!flags_mean_overlap(style))
    return "pair style " + std::string(style) +
        " is not granular, granular/opt, gran/hooke/history or gran/hertz/history";
  if (pair->beyond_contact) return "pair style " + std::string(style) + " keeps contacts beyond overlap";
  if (lmp->atom->molecular != Atom::ATOMIC)
    return "the system is molecular (special pairs keep stale touch flags)";
  for (Fix *fix : lmp->modify->get_fix_list()) {
    const NeighHistoryHead *h = NeighHistoryHead::of(fix);
    if (h && h->pair == pair && (h->use_bit_flag == 0 || h->use_bit_flag == 1)) {
      history = fix;
      return "";
    }
  }
  return "no neighbour-history fix of pair style " + std::string(style) +
      " was found (or its layout is not the one of LAMMPS 22 Jul 2025)";
}

bool PairTouchFlags::flags(const Atom *atom, int **&touch_flags) const
{
  touch_flags = nullptr;
  if (!history) return false;
  const NeighHistoryHead *h = NeighHistoryHead::of(history);
  const NeighList *pairs = pair->list;
  if (!pairs || !h->matches(atom->nlocal, atom->nghost) || pairs->inum > atom->nlocal) return false;
  touch_flags = h->firstflag;    // null on a rank that has never held an atom
  return true;
}

NeighList *PairTouchFlags::list() const
{
  return pair ? pair->list : nullptr;
}
