/* A fix that owns a fixed-width row of doubles per atom and carries it with
 * the atom: through exchanges between ranks, atom sorting and restart files.
 * fix walton-braun/history (the pair style's per-contact store) is this class;
 * fix wall/walton-braun derives from it for its per-plane store. */

#ifndef GRANULAR_AVALANCHES_FIX_PERATOM_STORE_H
#define GRANULAR_AVALANCHES_FIX_PERATOM_STORE_H

#include "fix.h"

namespace LAMMPS_NS {

class FixPerAtomStore : public Fix {
 public:
  // args: ID group walton-braun/history width [width ...]
  FixPerAtomStore(class LAMMPS *, int, char **);
  ~FixPerAtomStore() override;
  int setmask() override { return 0; }

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return width + 1; }
  int maxsize_restart() override { return width + 1; }
  double memory_usage() override;

  int width;
  double **store;    // nmax x width, zero for a new atom

 protected:
  FixPerAtomStore(class LAMMPS *, int, char **, int width_);
  void allocate();
};

}    // namespace LAMMPS_NS

#endif
