/* compute wall/gran/force: the force of the group's balls on each of several
 * granular walls, from the walls' own contact data, in one pass per wall.
 * Doc: lammps_plugins/doc/compute_wall_gran_force.rst */

#ifndef GRANULAR_AVALANCHES_COMPUTE_WALL_GRAN_FORCE_H
#define GRANULAR_AVALANCHES_COMPUTE_WALL_GRAN_FORCE_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeWallGranForce : public Compute {
 public:
  ComputeWallGranForce(class LAMMPS *, int, char **);
  ~ComputeWallGranForce() override;

  void init() override;
  void compute_vector() override;

 private:
  std::vector<std::string> wall_ids;
  std::vector<class Fix *> walls;    // resolved in init()
  // each wall's list of its atoms in contact, where it keeps one (fix
  // wall/gran/opt); null otherwise
  std::vector<struct WallContactAtoms *> wall_lists;
  double *local;                     // this rank's sums, before the reduction
};

}    // namespace LAMMPS_NS

#endif
