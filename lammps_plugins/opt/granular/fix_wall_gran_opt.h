/* fix wall/gran/opt and fix wall/gran/region/opt: stock fix wall/gran's
 * plane walls and fix wall/gran/region's fixed region walls for the one
 * contact model pair granular/opt inlines (contact_law.h), with the stock
 * syntax, chosen by `suffix opt`. One class serves both styles; the style
 * name decides which wall it takes. See doc/fix_wall_gran_opt.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_WALL_GRAN_OPT_H
#define GRANULAR_AVALANCHES_FIX_WALL_GRAN_OPT_H

#include "fix.h"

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

class FixWallGranOpt : public Fix {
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
  double memory_usage() override;
  void *extract(const char *, int &) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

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

  // per-atom: contacts in the history (planes: always 1 slot), their walls
  // (region sub-surfaces), the springs, and whether the contact row is set
  int *ncontact;
  int *walls;              // nmax x slots
  double *history;         // nmax x slots x 3
  int *row_set;
  int *slot_of;            // the region's i-th contact's slot (one atom at a time)

  std::vector<int> members;    // the atoms of the group (gather_members)
  WallContactAtoms touched;    // this step's atoms in contact (extract "contact_atoms")
  bool dynamic_groups;
  int members_nlocal;
  std::unique_ptr<HookeContact::Batch> batch;    // region contacts solved together

  int *walls_of(int i) const { return walls + static_cast<bigint>(i) * slots; }
  double *history_of(int i) const { return history + static_cast<bigint>(i) * slots * HISTORY; }
  int pack_contacts(int i, double *buf) const;
  int unpack_contacts(int i, const double *buf);
  void gather_members();
  void plane_forces();
  void region_forces();
  void match_slots(int i, int nc);
  void clear_row(int i);
  void store_row(int i, const double *force, const double *dx);
};

}    // namespace LAMMPS_NS

#endif
