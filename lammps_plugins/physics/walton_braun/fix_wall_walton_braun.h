/* fix wall/walton-braun: walls with the Walton-Braun law of the pair style
 * (walton_braun_law.h), a ball against a wall of infinite mass (reduced mass
 * = the ball's). The walls are pieces: infinite planes, half-planes that end
 * at a line (with or without a rounded-off edge there, a plate's edge), and,
 * in 2-d, circular arcs touched from inside (a fillet between two faces);
 * each may move at a constant velocity. Each piece keeps, per atom, the
 * largest overlap and the tangential displacement of its contact, carried
 * through exchanges and restarts. The global vector holds the balls' force
 * on each piece. See doc/pair_gran_walton_braun.rst. */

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
  enum Kind { PLANE, HALFPLANE, ARC };
  struct Piece {
    Kind kind = PLANE;
    double point[3] = {0, 0, 0};     // a point of the plane, the half-plane's edge, the arc's centre
    double normal[3] = {0, 0, 0};    // towards the balls' side
    double tangent[3] = {0, 0, 0};   // half-plane: from its edge into the face
    double edge_line[3] = {0, 0, 0}; // half-plane: along its edge (normal x tangent)
    bool edge = false;               // half-plane: balls beyond its edge touch the edge itself
    double radius = 0, from = 0, to = 0;    // arc: radius, angles [rad] of its sector about the centre
    double velocity[3] = {0, 0, 0};
  };
  std::vector<Piece> planes;
  bool touch(const Piece &, const double *x, double time, double &d, double *n) const;
  WaltonBraun::Params law;
  std::vector<double> local_force, total_force;
  bool force_reduced;

 public:
  static int count_planes(int, char **);
};

}    // namespace LAMMPS_NS

#endif
