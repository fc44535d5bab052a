#include "pair_granular_opt.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "model_args.h"
#include "contact_law_batch.h"
#include "neigh_history_head.h"
#include "plugin_args.h"
#include "size_list_cutoff.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

namespace {
// The history fix is created in the constructor as a placeholder and made a
// NEIGH_HISTORY fix at the first init, as pair granular does: it keeps its
// place near the front of the fix list (before fixes that move atoms
// between ranks), and a restart file's per-atom history finds it by this ID.
const char HISTORY_ID[] = "NEIGH_HISTORY_GRANULAR_OPT";
const char PLACEHOLDER_ID[] = "NEIGH_HISTORY_GRANULAR_OPT_DUMMY";
using HookeArgs::NGIVEN;
}    // namespace

PairGranularOpt::PairGranularOpt(LAMMPS *lmp) :
    Pair(lmp), coeffs(nullptr), given(nullptr), history(nullptr), freeze_group_bit(0),
    batch(new HookeContact::Batch)
{
  single_enable = 0;
  no_virial_fdotr_compute = 1;    // torques: the virial is tallied per contact
  finitecutflag = 1;
  restartinfo = 1;
  beyond_contact = 0;
  nondefault_history_transfer = 0;    // j's xi is -(i's xi)
  modify->add_fix(fmt::format("{} all DUMMY", PLACEHOLDER_ID));
}

PairGranularOpt::~PairGranularOpt()
{
  if (history) modify->delete_fix(HISTORY_ID);
  else if (modify->get_fix_by_id(PLACEHOLDER_ID)) modify->delete_fix(PLACEHOLDER_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(coeffs);
    memory->destroy(given);
  }
  memory->destroy(contacts.pairs);
  memory->destroy(contacts.first_counts);
}

void PairGranularOpt::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  coeffs = static_cast<HookeContact::Coeffs **>(memory->smalloc(sizeof(HookeContact::Coeffs *) * n,
                                                                "pair:coeffs"));
  coeffs[0] = static_cast<HookeContact::Coeffs *>(
      memory->smalloc(sizeof(HookeContact::Coeffs) * n * n, "pair:coeffs"));
  for (int i = 1; i < n; i++) coeffs[i] = coeffs[0] + i * n;
  memory->create(given, n * n, NGIVEN + 1, "pair:given");
}

void PairGranularOpt::settings(int narg, char **)
{
  if (narg != 0)
    error->all(FLERR, "Pair granular/opt takes no settings: the model is given by pair_coeff");
}

// pair_coeff I J hooke kn e damping coeff_restitution|mass_velocity
//            tangential linear_history kt xt mu
// (damping and tangential in either order; both required)
void PairGranularOpt::coeff(int narg, char **arg)
{
  const std::string what = "Pair granular/opt";
  if (narg < 5 || strcmp(arg[2], "hooke") != 0)
    error->all(FLERR, "{}: pair_coeff expects I J hooke kn e damping coeff_restitution|"
               "mass_velocity tangential linear_history kt xt mu", what);
  if (!allocated) allocate();
  const HookeArgs::Model model = HookeArgs::parse(error, what, narg, arg, 2, false);

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      set_coeffs(i, j, model.numbers, model.damping);
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

void PairGranularOpt::set_coeffs(int i, int j, const double *numbers, int damping)
{
  const HookeContact::Coeffs c = HookeArgs::coeffs(numbers, damping);
  coeffs[i][j] = coeffs[j][i] = c;
  // as written, for restart files (i <= j: the pairs write_restart visits)
  double *row = given[i * (atom->ntypes + 1) + j];
  for (int k = 0; k < NGIVEN; k++) row[k] = numbers[k];
  row[NGIVEN] = damping;
}

void PairGranularOpt::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair granular/opt requires atom style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair granular/opt requires ghost atoms store velocity (comm_modify vel yes)");
  if (force->pair != this)
    error->all(FLERR, "Pair granular/opt cannot be a pair_style hybrid sub-style: use the stock "
               "style (`suffix off` before pair_style, or -var accel off)");
  for (const char *style : {"^rigid", "^pour", "^deposit"})
    if (!modify->get_fix_by_style(style).empty())
      error->all(FLERR, "Pair granular/opt does not support fix {} (rigid-body masses and "
                 "particles inserted during a run): use the stock style (`suffix off` before pair_style, or "
                 "-var accel off)", style + 1);
  auto freezes = modify->get_fix_by_style("^freeze");
  if (freezes.size() > 1) error->all(FLERR, "Pair granular/opt: only one fix freeze is supported");
  freeze_group_bit = freezes.empty() ? 0 : freezes[0]->groupbit;

  neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
  // readers of the contact list ask again in their own init, which follows this one
  contacts.wanted = false;
  contacts.step = -1;

  if (!history) {
    Fix *fix = modify->replace_fix(PLACEHOLDER_ID,
                                   fmt::format("{} all NEIGH_HISTORY {}", HISTORY_ID, HISTORY_SIZE), 1);
    NeighHistoryHead *head = NeighHistoryHead::of(fix);
    if (!head || head->pair != nullptr || head->use_bit_flag != 1)
      error->all(FLERR, "Pair granular/opt: LAMMPS's neighbour-history fix does not have the "
                 "layout of LAMMPS 22 Jul 2025 this plugin was written for");
    head->pair = this;
    history = fix;
  }
}

double PairGranularOpt::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, "Pair granular/opt: no coefficients for types {} {} (this style does not "
               "mix; give pair_coeff for every pair of types)", i, j);
  return twice_the_largest_radius(atom, world);
}

void PairGranularOpt::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // special-bond factors exist only in molecular systems; elsewhere every
  // factor is 1. The contact list is offered in atomic systems only (an
  // excluded special pair is skipped without a touch test).
  if (atom->molecular != Atom::ATOMIC) {
    compute_with_special_bonds();
  } else if (contacts.wanted) {
    contacts.npairs = 0;
    const int nlocal = atom->nlocal;
    if (nlocal > contacts.first_counts_capacity) {
      contacts.first_counts_capacity = atom->nmax > nlocal ? atom->nmax : nlocal;
      memory->destroy(contacts.first_counts);
      memory->create(contacts.first_counts, contacts.first_counts_capacity, "pair:first_counts");
    }
    // the loop writes the count of every atom in its list: the others have none
    if (list->inum != nlocal && nlocal > 0) memset(contacts.first_counts, 0, sizeof(int) * nlocal);
    compute_batched<true>();
    contacts.step = update->ntimestep;
    contacts.nlocal = atom->nlocal;
    contacts.nghost = atom->nghost;
  } else {
    compute_batched<false>();
  }
}

// Room for `need` more ints in the contact list (2 per pair).
void PairGranularOpt::grow_contacts(int need)
{
  const int used = 2 * contacts.npairs;
  if (used + need <= contacts.capacity) return;
  contacts.capacity = used + need + (used + need) / 2 + 1024;
  memory->grow(contacts.pairs, contacts.capacity, "pair:contact_pairs");
}

// The neighbour-history fix's per-neighbour touch flags and springs, checked
// to be this pair style's and to match this rank's atoms.
NeighHistoryHead *PairGranularOpt::checked_history_head() const
{
  NeighHistoryHead *head = NeighHistoryHead::of(history);
  if (!head->matches(atom->nlocal, atom->nghost) || head->pair != this)
    error->one(FLERR, "Pair granular/opt: the neighbour-history arrays do not match this rank's "
               "atoms");
  return head;
}

// Molecular systems: one pair at a time, each force scaled by its
// special-bond factor (no contact list: it is offered in atomic systems only).
void PairGranularOpt::compute_with_special_bonds()
{
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *type = atom->type, *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double *special_lj = force->special_lj;
  const double dt = update->dt;
  // the setup force call re-evaluates the step the history already holds
  const bool advance = !update->setupflag;

  const NeighHistoryHead *head = checked_history_head();
  int **firsttouch = head->firstflag;
  double **firsthistory = head->firstvalue;

  const int inum = list->inum;
  if (inum == 0) return;
  const int *ilist = list->ilist, *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  // LAMMPS's per-atom vectors are contiguous rows of 3: index them directly
  // rather than through their row pointers (one load less per array and j)
  const double *x = atom->x[0], *v = atom->v[0], *omega = atom->omega[0];
  double *f = atom->f[0], *torque = atom->torque[0];

  HookeContact::Result out;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2], radi = radius[i];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    int *touch = firsttouch[i];
    double *allhistory = firsthistory[i];
    const int jnum = numneigh[i];
    // i's sums in registers, in the order they were added to f[i] and
    // torque[i] (no j is i, so nothing else writes them meanwhile)
    double fi[3] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    double ti[3] = {torque[3 * i], torque[3 * i + 1], torque[3 * i + 2]};
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      const double factor = special_lj[sbmask(j)];
      if (factor == 0.0) continue;    // as pair granular: excluded pairs untouched
      j &= NEIGHMASK;
      const double dx[3] = {xi - x[3 * j], yi - x[3 * j + 1], zi - x[3 * j + 2]};
      const double rsq = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
      const double radsum = radi + radius[j];
      double *xi_history = allhistory + HISTORY_SIZE * jj;
      if (rsq >= radsum * radsum) {
        // a pair that stopped touching forgets its spring (one that never
        // touched has none: the history fix zeroes new pairs)
        if (touch[jj]) {
          touch[jj] = 0;
          xi_history[0] = xi_history[1] = xi_history[2] = 0.0;
        }
        continue;
      }
      touch[jj] = 1;

      double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
      if (mask[i] & freeze_group_bit) meff = rmass[j];
      if (mask[j] & freeze_group_bit) meff = rmass[i];
      HookeContact::contact(coeffs[itype][type[j]], dx, rsq, radi, radius[j], v + 3 * i, v + 3 * j,
                            omega + 3 * i, omega + 3 * j, meff, dt, advance, xi_history, out);
      const bool to_j = newton_pair || j < nlocal;
      for (int k = 0; k < 3; k++) {
        const double fk = factor * out.force[k];
        fi[k] += fk;
        ti[k] += factor * out.torque_i[k];
        if (to_j) {
          f[3 * j + k] -= fk;
          torque[3 * j + k] += factor * out.torque_j[k];
        }
      }
      if (evflag)
        ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, factor * out.force[0],
                     factor * out.force[1], factor * out.force[2], dx[0], dx[1], dx[2]);
    }
    for (int k = 0; k < 3; k++) {
      f[3 * i + k] = fi[k];
      torque[3 * i + k] = ti[k];
    }
  }
}

// "contact_pairs": the list of the pairs in contact (common/pair_contact_list.h),
// for fix rotation/retard; null in molecular systems, where it is not kept.
void *PairGranularOpt::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "contact_pairs") == 0 && atom->molecular == Atom::ATOMIC) return &contacts;
  return nullptr;
}

double PairGranularOpt::memory_usage()
{
  const double n = atom->ntypes + 1;
  return Pair::memory_usage() + n * n * (sizeof(HookeContact::Coeffs) + (NGIVEN + 1) * sizeof(double)) +
      static_cast<double>(contacts.capacity) * sizeof(int);
}
