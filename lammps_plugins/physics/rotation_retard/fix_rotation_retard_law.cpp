/* fix rotation/retard: each step's driver (contact sums, their
 * communication) and the pass that applies the law (retard_law.h, study 001
 * eqs. 2-3) to every owned atom of the group, writing the output columns. */

#include "fix_rotation_retard.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "memory.h"

using namespace LAMMPS_NS;

namespace {
// sphere moment of inertia factor; 2-D discs are treated as spheres too,
// as LAMMPS atom_style sphere does unless told "disc"
constexpr double INERTIA_SPHERE = 0.4;

// What one parameter set reads, fixed for the run: where lambda does not
// depend on v_s, or the state on v_rel, the pass takes the constant and
// skips the division by the contact count (the same numbers: retard_law.h).
struct SetReads {
  const RetardLaw::StepTable *table;
  bool shear_speed, relative_speed;
  double lambda;    // lambda where shear_speed is false
  bool rolling;     // the state where relative_speed is false
  explicit SetReads(const RetardLaw::StepTable &t) :
      table(&t), shear_speed(t.uses_shear_speed()), relative_speed(t.uses_relative_speed()),
      lambda(t.lambda_without_shear()), rolling(t.state_without_relative_speed())
  {
  }
};
}    // namespace

void FixRotationRetard::evaluate(bool apply)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  if (nall > nmax_sums) {
    nmax_sums = atom->nmax > nall ? atom->nmax : nall;
    memory->destroy(contact_count);
    memory->destroy(speed_sums);
    memory->destroy(reads_speeds);
    memory->destroy(wall_count);
    memory->create(contact_count, nmax_sums, "rotation/retard:contact_count");
    memory->create(wall_count, nmax_sums, "rotation/retard:wall_count");
    memory->create(speed_sums, nmax_sums, NSPEEDS, "rotation/retard:speed_sums");
    memory->create(reads_speeds, nmax_sums, "rotation/retard:reads_speeds");
  }
  start_sums_with_walls();
  // ghosts carry start-of-step velocities and no speed flags; refresh them so
  // a pair split across ranks sees the same v and omega as a pair inside one
  if (speeds_used) comm->forward_comm(this);
  accumulate_pair_contacts();
  if (force->newton_pair) comm->reverse_comm(this);

  if (apply) apply_law<true>();
  else apply_law<false>();
  vector_reduced = false;
}

// APPLY false (setup) fills the output columns and leaves omega and the
// states alone. The global sums are kept in registers, not in the members
// (stores to the rows would make the compiler reload them per atom), and
// are added in atom order as before.
template <bool APPLY> void FixRotationRetard::apply_law()
{
  const int nlocal = atom->nlocal;
  double **omega = atom->omega;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  const SetReads bb(table_bb), bw(table_bw);
  double rolling_sum = 0.0, contacts_sum = 0.0, group_sum = 0.0, removed = 0.0;

  for (int i = 0; i < nlocal; i++) {
    double *row = store[i];
    const int c_wall = wall_count[i];
    row[WALL_CONTACTS] = c_wall;    // for every owned atom, in the group or not
    if (!(mask[i] & groupbit)) continue;
    group_sum += 1.0;
    const int c = contact_count[i];
    row[CONTACTS] = c;
    contacts_sum += c;
    if (c == 0) {    // free flight: spin and state are left alone
      row[COEFF_K] = 1.0;
      row[LAMBDA] = RetardLaw::INF;
      rolling_sum += row[STATE];
      continue;
    }
    const SetReads &set = c_wall > 0 ? bw : bb;
    const double k = set.table->k(c);
    const double lambda = set.shear_speed ? set.table->lambda(speed_sums[i][VSHEAR] / c) : set.lambda;
    row[COEFF_K] = k;
    row[LAMBDA] = lambda;
    if (!APPLY) {
      rolling_sum += row[STATE];
      continue;
    }

    const bool rolling = set.relative_speed
        ? RetardLaw::next_rolling_state(row[STATE] > 0.5, speed_sums[i][VREL] / c,
                                        set.table->parameters())
        : set.rolling;
    row[STATE] = rolling ? 1.0 : 0.0;
    const double factor = rolling ? set.table->factor(c, lambda) : 0.0;
    if (factor != 1.0) {
      double *w = omega[i];
      const double w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      const double inertia = INERTIA_SPHERE * rmass[i] * radius[i] * radius[i];
      removed += 0.5 * inertia * w2 * (1.0 - factor * factor);
      w[0] *= factor;
      w[1] *= factor;
      w[2] *= factor;
    }
    rolling_sum += row[STATE];
  }
  local_rolling = rolling_sum;
  local_contacts = contacts_sum;
  local_group = group_sum;
  if (APPLY) local_removed = removed;
}
