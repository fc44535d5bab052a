/* The pair cutoff of a granular pair style on size neighbour lists: the
 * lists are cut per pair at r_i + r_j (plus skin), so the style's
 * init_one() only bounds the ghost shell, by twice the largest radius of
 * the atoms present (on any rank) when the run starts. */

#ifndef GRANULAR_AVALANCHES_SIZE_LIST_CUTOFF_H
#define GRANULAR_AVALANCHES_SIZE_LIST_CUTOFF_H

#include "atom.h"

#include <mpi.h>

namespace LAMMPS_NS {

inline double twice_the_largest_radius(const Atom *atom, MPI_Comm world)
{
  double largest = 0.0;
  for (int k = 0; k < atom->nlocal; k++) largest = largest > atom->radius[k] ? largest : atom->radius[k];
  double all = 0.0;
  MPI_Allreduce(&largest, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return 2.0 * all;
}

}    // namespace LAMMPS_NS

#endif
