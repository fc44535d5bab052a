/* fix wall/walton-braun: flat walls with the Walton-Braun law of the pair
 * style (walton_braun_law.h), a ball against an immobile plane (reduced mass
 * = the ball's). Each plane keeps, per atom, the largest overlap and the
 * tangential displacement of its contact, carried through exchanges and
 * restarts. The global vector holds the balls' force on each plane.
 * See doc/pair_gran_walton_braun.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_WALL_WALTON_BRAUN_H
#define GRANULAR_AVALANCHES_FIX_WALL_WALTON_BRAUN_H

#include "fix_peratom_store.h"
#include "walton_braun_law.h"

#include <vector>

namespace LAMMPS_NS {

class FixWallWaltonBraun : public FixPerAtomStore {
 public:
  FixWallWaltonBraun(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;

  enum { DMAX, XI, RECORD = 4 };

 private:
  struct Plane {
    double point[3], normal[3];
  };
  std::vector<Plane> planes;
  WaltonBraun::Params law;
  std::vector<double> local_force, total_force;
  bool force_reduced;

 public:
  static int count_planes(int, char **);
};

}    // namespace LAMMPS_NS

#endif
