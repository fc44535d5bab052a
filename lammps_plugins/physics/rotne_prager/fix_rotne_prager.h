/* fix rotne/prager: overdamped integrator with RPY hydrodynamic interaction.
 * LAMMPS glue around RPY (rpy_kernel.h) and RPYTree (rpy_tree.h): gather
 * positions, radii and forces of the group once per step, compute each
 * owned atom's velocity v_i = sum_j M_ij F_j, move it by dt v_i.
 * See doc/fix_rotne_prager.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_ROTNE_PRAGER_H
#define GRANULAR_AVALANCHES_FIX_ROTNE_PRAGER_H

#include "fix_peratom_store.h"
#include "rpy_method.h"

#include <vector>

namespace LAMMPS_NS {

// The per-atom store (3 columns, the fix's output array, not in restarts)
// holds each atom's hydrodynamic velocity, v minus its self term.
class FixRotnePrager : public FixPerAtomStore {
 public:
  FixRotnePrager(class LAMMPS *, int, char **);
  ~FixRotnePrager() override;
  int setmask() override;
  void setup(int) override;
  void initial_integrate(int) override;
  double compute_vector(int) override;

  double memory_usage() override;

 private:
  double mu, kn;
  bool have_kn;
  bool wall;
  double wall_z;
  RPY::Method method;
  double theta, cutoff;
  bool self_only;    // interaction self: M_ii only, the free-draining control
  bool dtcheck;
  double dtfactor;

  double vector_out[5];
  double eval_ms;

  // gathered system, ordered by atom ID so every rank sums in the same order
  std::vector<double> gx, ga, gf, gv;
  std::vector<int> counts, displs;
  std::vector<double> sendbuf, recvbuf;

  void check_atoms();
  void evaluate(bool move);
};

}    // namespace LAMMPS_NS

#endif
