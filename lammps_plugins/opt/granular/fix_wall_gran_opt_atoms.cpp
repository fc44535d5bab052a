/* fix wall/gran/opt's per-atom row (fix_wall_gran_opt.h): its layout in the
 * common per-atom store, which grows it, moves it between atoms and ranks
 * and writes it to restart files. */

#include "fix_wall_gran_opt.h"

#include "domain.h"
#include "region.h"

#include <cstring>

using namespace LAMMPS_NS;

// Read before the fix parses its arguments (the store is sized first): a
// region wall keeps one slot per sub-surface of its region, a plane one; a
// malformed line gets a plane's layout here and its error from the parser.
StoreLayout FixWallGranOpt::store_layout(LAMMPS *lmp, int narg, char **arg)
{
  bool contacts = false;
  int slots = 1;
  for (int k = 3; k < narg; k++) {
    if (strcmp(arg[k], "contacts") == 0) contacts = true;
    if (strcmp(arg[k], "region") == 0 && k + 1 < narg) {
      Region *region = lmp->domain->get_region_by_id(arg[k + 1]);
      if (region && region->tmax > 0) slots = region->tmax;
    }
  }
  const bool region_wall = utils::strmatch(arg[2], "^wall/gran/region");
  const int state0 = contacts ? ROW : 0;
  StoreLayout layout;
  layout.width = state0 + 2 + slots * (1 + HISTORY);
  layout.expose = contacts;
  layout.initial.assign(layout.width, 0.0);
  layout.initial[state0] = region_wall ? 0.0 : 1.0;    // a plane's one slot is always in use
  layout.restart_columns.push_back(state0);
  for (int c = state0 + 2; c < layout.width; c++) layout.restart_columns.push_back(c);
  return layout;
}
