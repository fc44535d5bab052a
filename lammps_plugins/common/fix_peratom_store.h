/* A fix that owns a fixed-width row of doubles per atom and carries it with
 * the atom: through exchanges between ranks, atom sorting and, for the
 * columns its layout names, restart files (each restart read checks the
 * width it finds). Every plugin fix with per-atom state derives from it:
 * fix rotation/retard (outputs and the rolling state), fix rotne/prager
 * (the hydrodynamic velocity), fix wall/walton-braun (per-plane contact
 * history); fix walton-braun/history, the pair style's per-contact store,
 * is this class itself. */

#ifndef GRANULAR_AVALANCHES_FIX_PERATOM_STORE_H
#define GRANULAR_AVALANCHES_FIX_PERATOM_STORE_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

struct StoreLayout {
  int width = 1;
  std::vector<int> restart_columns;    // columns kept in restart files, in this order; none: no restart
  bool expose = false;                 // the store is the fix's per-atom output array (array_atom)
  std::vector<double> initial;         // a new atom's row; empty: zeros

  static std::vector<int> all_columns(int width);
};

class FixPerAtomStore : public Fix {
 public:
  // args: ID group walton-braun/history width (every column restarts)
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
  int size_restart(int) override { return nrestart + 1; }
  int maxsize_restart() override { return nrestart + 1; }
  double memory_usage() override;

  int width;
  double **store;    // nmax x width, a new atom's row set from the layout

 protected:
  // A derived fix parses its arguments, then calls allocate() last in its
  // constructor: an argument error before that leaves no callback behind.
  FixPerAtomStore(class LAMMPS *, int, char **, const StoreLayout &);
  void allocate();

 private:
  StoreLayout layout;
  int nrestart;
  bool allocated;
};

}    // namespace LAMMPS_NS

#endif
