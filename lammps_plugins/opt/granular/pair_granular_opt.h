/* pair_style granular/opt: LAMMPS's pair_style granular restricted to the
 * model the study-001 decks use (hooke normal, coeff_restitution or
 * mass_velocity damping, linear_history tangential with Coulomb friction),
 * with the contact law inlined (contact_law.h) instead of reached through
 * the sub-model objects of pair granular. Same pair_coeff syntax for that
 * subset, same contact history (LAMMPS's own FixNeighHistory, which carries
 * it through exchanges, ranks and restarts), same touch flags (read by fix
 * rotation/retard), and on request the list of the pairs in contact
 * (common/pair_contact_list.h). See doc/pair_granular_opt.rst. */

#ifndef GRANULAR_AVALANCHES_PAIR_GRANULAR_OPT_H
#define GRANULAR_AVALANCHES_PAIR_GRANULAR_OPT_H

#include "pair.h"

#include "contact_law.h"
#include "pair_contact_list.h"

#include <memory>

namespace HookeContact {
struct Batch;
}

namespace LAMMPS_NS {

class PairGranularOpt : public Pair {
 public:
  PairGranularOpt(class LAMMPS *);
  ~PairGranularOpt() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

 private:
  HookeContact::Coeffs **coeffs;    // per type pair
  double **given;    // per type pair i <= j (row i*(ntypes+1)+j): kn, e or gamma, kt, xt, mu
                     // as written, then the damping model; what restart files keep
  class Fix *history;               // FixNeighHistory, 3 values per contact
  int freeze_group_bit;
  PairContactList contacts;    // filled on each force call once a reader wants it
  void allocate();
  void set_coeffs(int i, int j, const double *numbers, int damping);
  void grow_contacts(int need);
  void compute_with_special_bonds();
  struct NeighHistoryHead *checked_history_head() const;
  // the atomic systems' loop: pairs solved in batches (pair_granular_opt_batch.cpp)
  template <bool RECORD> void compute_batched();
  std::unique_ptr<HookeContact::Batch> batch;
  static constexpr int HISTORY_SIZE = 3;    // the tangential spring xi
};

}    // namespace LAMMPS_NS

#endif
