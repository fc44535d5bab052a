/* fix wall/reach: keeps, for each listed wall, a group of the atoms that can
 * touch it before the next neighbour-list build, so that the wall's fix
 * (wall/gran or wall/gran/region, defined on that group) skips every other
 * atom with one mask test instead of a geometry test and a contact-model
 * call per atom and step. A Verlet list for walls: the groups are rebuilt
 * with the neighbour lists, and an atom is left out only if it is more than
 * its radius plus a margin of at least half the skin from the wall, which it
 * cannot close before LAMMPS's own displacement check forces the next build.
 * See doc/fix_wall_reach.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_WALL_REACH_H
#define GRANULAR_AVALANCHES_FIX_WALL_REACH_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWallReach : public Fix {
 public:
  FixWallReach(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  double compute_vector(int) override;

 private:
  enum Style { XPLANE, YPLANE, ZPLANE, REGION };
  struct Reach {
    std::string group;       // the group this fix keeps (the wall fix's group)
    int bit = 0;
    Style style = XPLANE;
    double lo = 0.0, hi = 0.0;    // planes: -inf / +inf where NULL
    std::string region_id;
    class Region *region = nullptr;
  };
  std::vector<Reach> reaches;
  double margin_given;    // < 0: the neighbour skin
  double margin;          // in use this run
  std::vector<double> counts;    // atoms in each group after the last build (all ranks)
  bool counted;

  void update_groups();
  template <int AXIS> void update_plane(const Reach &r);
  void update_region(const Reach &r);
};

}    // namespace LAMMPS_NS

#endif
