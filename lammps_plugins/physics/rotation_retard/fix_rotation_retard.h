/* fix rotation/retard: LAMMPS glue around RetardLaw (retard_law.h).
 * It gathers each particle's contacts (pair neighbours in overlap plus the
 * contacts reported by the named wall/gran fixes), chooses the ball-ball or
 * ball-wall parameter set, and applies the law to omega at end of step.
 * fix_rotation_retard.cpp parses and sets up; fix_rotation_retard_law.cpp
 * drives each step and applies the law; the pair contact sums and their
 * communication are in fix_rotation_retard_sums.cpp, the wall terms in
 * fix_rotation_retard_walls.cpp.
 * See doc/fix_rotation_retard.rst. */

#ifndef GRANULAR_AVALANCHES_FIX_ROTATION_RETARD_H
#define GRANULAR_AVALANCHES_FIX_ROTATION_RETARD_H

#include "fix_peratom_store.h"
#include "pair_touch_flags.h"
#include "retard_law.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The per-atom store's columns are the fix's output array; only STATE
// (sliding 0 / rolling 1) persists through restarts.
class FixRotationRetard : public FixPerAtomStore {
 public:
  FixRotationRetard(class LAMMPS *, int, char **);
  ~FixRotationRetard() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  void reset_dt() override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // columns of the per-atom output array
  enum { CONTACTS, WALL_CONTACTS, COEFF_K, LAMBDA, STATE, NCOLS };

 private:
  RetardLaw::Params ball_ball, ball_wall;
  RetardLaw::StepTable table_bb, table_bw;    // rebuilt whenever dt changes
  bool bb_reads_speeds, bw_reads_speeds;      // does the set read v_rel or v_s?
  bool speeds_used;                           // either set does
  std::vector<std::string> wall_ids;
  std::vector<Fix *> walls;
  // each wall's list of its atoms in contact, where every wall keeps one
  // (fix wall/gran/opt); empty otherwise
  std::vector<struct WallContactAtoms *> wall_lists;
  class NeighList *list;    // the sweep's own copy of the pair list (pair_contacts sweep)

  // Where the pair contacts come from: the pair style's list of the pairs in
  // contact (LIST, pair granular/opt), its touch flags (TOUCH), a sweep of
  // the pair list for overlaps (SWEEP), or the first of these that the pair
  // style offers (AUTO, the default). The counts and sums are the same.
  enum class PairContacts { AUTO, LIST, TOUCH, SWEEP };
  PairContacts pair_contacts;
  PairTouchFlags touch;
  bool from_touch;    // this run reads the touch flags
  struct PairContactList *contact_list;    // the pair style's, when this run reads it

  // Per-atom sums over contacts, owned + ghost (reverse comm): the contact
  // count, and the sums of the speeds [VREL, VSHEAR] where a set reads them.
  // The count and the reader flag are compact int arrays of their own: the
  // pair pass updates a count per contact and reads a flag per neighbour, so
  // they stay in cache where rows of three doubles did not (bench_rotation_retard).
  enum { VREL, VSHEAR, NSPEEDS };
  int nmax_sums;
  int *contact_count;
  double **speed_sums;
  int *reads_speeds;    // 1 where the atom's set reads speeds; forward-communicated
  int *wall_count;      // wall contacts of owned atoms (the output column WALL_CONTACTS)

  // local parts of the global vector, reduced on demand
  double local_rolling, local_contacts, local_group, local_removed;
  bool vector_reduced;
  double global_vector[3];

  void parse_set(const char *name, int &iarg, int narg, char **arg, RetardLaw::Params &p);
  void start_sums_with_walls();
  template <bool SPEEDS, bool FIRST, bool LAST> void add_wall(class Fix *wall);
  void add_wall_speeds(int i, const double *row);
  void start_sums_from_wall_lists();
  void accumulate_pair_contacts();
  void accumulate_listed(const struct PairContactList &pairs);
  void add_pair_speeds(int i, int j, double dx, double dy, double dz, double rsq, bool to_j,
                       double &vrel_i, double &vshear_i);
  template <bool FROM_TOUCH> void accumulate_pairs(class NeighList *pairs, int **touch_flags);
  void build_tables();
  void evaluate(bool apply);
  template <bool APPLY> void apply_law();
};

}    // namespace LAMMPS_NS

#endif
