/* fix wall/gran/opt and fix wall/gran/region/opt: stock fix wall/gran's
 * plane walls and fix wall/gran/region's fixed region walls for the one
 * contact model pair granular/opt inlines (contact_law.h), with the stock
 * syntax, chosen by `suffix opt`. One class serves both styles; the style
 * name decides which wall it takes. See doc/fix_wall_gran_opt.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_WALL_GRAN_OPT_H
#define GRANULAR_AVALANCHES_FIX_WALL_GRAN_OPT_H

#include "fix_peratom_store.h"

#include "contact_law.h"
#include "region_contacts.h"
#include "wall_contact_atoms.h"

#include <memory>
#include <string>
#include <vector>

namespace HookeContact {
struct Batch;
}

namespace LAMMPS_NS {

class Region;

class FixWallGranOpt : public FixPerAtomStore {
 public:
  static constexpr int HISTORY = 3;    // the tangential spring xi
  static constexpr int ROW = 8;        // the contact row: flag, force (3), contact point (3), radius

  FixWallGranOpt(class LAMMPS *, int, char **);
  ~FixWallGranOpt() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void reset_dt() override;
  void *extract(const char *, int &) override;

  // The per-atom row of the store (common/fix_peratom_store.h), which carries
  // it through exchanges, sorting and restart files: with `contacts`, first
  // the contact row (ROW columns, the fix's per-atom array); then the state,
  // from column state0: the contact count, the row's set flag, the slots'
  // sub-surfaces, their springs (slots x HISTORY). The count, sub-surfaces
  // and springs go to restart files.
  static StoreLayout store_layout(class LAMMPS *, int, char **);

 private:
  enum WallStyle { XPLANE = 0, YPLANE = 1, ZPLANE = 2, REGION = 3 };
  std::string what;        // "Fix wall/gran/opt" or "Fix wall/gran/region/opt", for errors
  HookeContact::Coeffs coeffs;
  int wallstyle;
  double lo, hi;           // plane positions (-inf / +inf: no wall on that side)
  char *idregion;
  Region *region;
  RegionContacts region_contacts;    // match() and surface() of the region, or one call
  int slots;               // contacts kept per atom: 1 for planes, the region's tmax
  double dt;

  int state0;              // the first state column of the store's row
  int *slot_of;            // the region's i-th contact's slot (one atom at a time)

  std::vector<int> members;    // the atoms of the group (gather_members)
  WallContactAtoms touched;    // this step's atoms in contact (extract "contact_atoms")
  bool dynamic_groups;
  int members_nlocal;
  std::unique_ptr<HookeContact::Batch> batch;    // region contacts solved together

  // (counts and sub-surface indices are small integers, exact as doubles)
  double &contact_count(int i) const { return store[i][state0]; }
  double &row_set(int i) const { return store[i][state0 + 1]; }
  double *walls_of(int i) const { return store[i] + state0 + 2; }
  double *history_of(int i) const { return store[i] + state0 + 2 + slots; }
  void gather_members();
  void plane_forces();
  void region_forces();
  void match_slots(int i, int nc);
  void clear_row(int i);
  void store_row(int i, const double *force, const double *dx);
};

}    // namespace LAMMPS_NS

#endif
