/* fix rotne/prager: overdamped integrator with RPY hydrodynamic interaction.
 * LAMMPS glue around RPY (rpy_kernel.h) and RPYTree (rpy_tree.h): gather
 * positions, radii and forces of the group once per step, compute each
 * owned atom's velocity v_i = sum_j M_ij F_j, move it by dt v_i.
 * See doc/fix_rotne_prager.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_ROTNE_PRAGER_H
#define GRANULAR_AVALANCHES_FIX_ROTNE_PRAGER_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixRotnePrager : public Fix {
 public:
  FixRotnePrager(class LAMMPS *, int, char **);
  ~FixRotnePrager() override;
  int setmask() override;
  void setup(int) override;
  void initial_integrate(int) override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  double memory_usage() override;

  enum Method { DIRECT, TREE, CUTOFF };

 private:
  double mu, kn;
  bool have_kn;
  bool wall;
  double wall_z;
  Method method;
  double theta, cutoff;
  bool dtcheck;
  double dtfactor;

  double **hydro;    // per-atom: hydrodynamic part of v (v minus the self term)
  double vector_out[5];
  double eval_ms;

  // gathered system, ordered by atom ID so every rank sums in the same order
  std::vector<double> gx, ga, gf, gv;
  std::vector<int> counts, displs;
  std::vector<double> sendbuf, recvbuf;

  double parse_positive(const char *key, const char *text);
  void check_atoms();
  void evaluate();
};

}    // namespace LAMMPS_NS

#endif
