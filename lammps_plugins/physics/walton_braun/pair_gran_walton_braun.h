/* pair_style gran/walton-braun: the hysteretic linear spring of Walton &
 * Braun (1986) with a linear tangential spring and Coulomb friction
 * (walton_braun_law.h), for study 003. See doc/pair_gran_walton_braun.rst.
 *
 * Each owned atom keeps its own record of every current contact (partner ID,
 * largest overlap, tangential displacement) in fix walton-braun/history,
 * which carries it through exchanges and restart files. The pair style uses
 * a full neighbour list and computes every contact from both sides: the two
 * records of one contact see exactly negated relative motions, so they stay
 * exact negatives and the forces obey Newton's third law to the last bit,
 * without communicating history between ranks. */

#ifndef GRANULAR_AVALANCHES_PAIR_GRAN_WALTON_BRAUN_H
#define GRANULAR_AVALANCHES_PAIR_GRAN_WALTON_BRAUN_H

#include "pair.h"
#include "walton_braun_law.h"

namespace LAMMPS_NS {

class PairGranWaltonBraun : public Pair {
 public:
  PairGranWaltonBraun(class LAMMPS *);
  ~PairGranWaltonBraun() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

  // one record: partner tag, delta_max, xi[3]
  enum { TAG, DMAX, XI, RECORD = 5 };

 private:
  WaltonBraun::Params law;
  double k_load, restitution, k_shear, mu;
  int max_contacts;
  class FixPerAtomStore *history;
  double *scratch;    // one atom's new records
  void allocate();
};

}    // namespace LAMMPS_NS

#endif
