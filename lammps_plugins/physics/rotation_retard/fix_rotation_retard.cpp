/* fix rotation/retard: contact-count rotation retarder (study 001, eqs. 2-3).
 * The physics lives in retard_law.h; this file parses, gathers contact data,
 * calls the law and scatters the result back to omega. */

#include "fix_rotation_retard.h"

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

#include "pair.h"
#include "pair_contact_list.h"
#include "wall_contact_atoms.h"
#include "plugin_args.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int FORWARD_SIZE = 7;    // v, omega and speed flag of ghosts
constexpr int REVERSE_SIZE = 3;    // count, sum |v_rel|, sum |v_shear|
const char *const KEYS[5] = {"zeta", "kv", "lambda", "vstart", "vstop"};
}    // namespace

static StoreLayout retard_layout()
{
  StoreLayout layout;
  layout.width = FixRotationRetard::NCOLS;
  layout.restart_columns = {FixRotationRetard::STATE};
  layout.expose = true;
  // a new atom starts sliding, with no contacts recorded
  layout.initial = {0.0, 0.0, 1.0, RetardLaw::INF, 0.0};
  return layout;
}

FixRotationRetard::FixRotationRetard(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, retard_layout()), bb_reads_speeds(true), bw_reads_speeds(true),
    speeds_used(true), list(nullptr), pair_contacts(PairContacts::AUTO), from_touch(false),
    contact_list(nullptr),
    nmax_sums(0), contact_count(nullptr), speed_sums(nullptr), reads_speeds(nullptr),
    wall_count(nullptr),
    local_rolling(0.0), local_contacts(0.0), local_group(0.0), local_removed(0.0),
    vector_reduced(false), global_vector{0.0, 0.0, 0.0}
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Fix rotation/retard requires per-atom radius, rmass and omega (atom_style sphere)");

  bool have_bb = false, have_bw = false;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "bb") == 0) {
      if (have_bb) error->all(FLERR, "Fix rotation/retard: parameter set 'bb' given twice");
      parse_set("bb", iarg, narg, arg, ball_ball);
      have_bb = true;
    } else if (strcmp(arg[iarg], "bw") == 0) {
      if (have_bw) error->all(FLERR, "Fix rotation/retard: parameter set 'bw' given twice");
      parse_set("bw", iarg, narg, arg, ball_wall);
      have_bw = true;
    } else if (strcmp(arg[iarg], "walls") == 0) {
      if (!wall_ids.empty()) error->all(FLERR, "Fix rotation/retard: keyword 'walls' given twice");
      if (iarg + 1 >= narg)
        error->all(FLERR, "Fix rotation/retard: keyword 'walls' needs a count N and N fix IDs");
      const long n = PluginArgs::integer_at_least(error, "Fix rotation/retard: walls count", arg[iarg + 1], 1);
      if (iarg + 1 + n > narg - 1)
        error->all(FLERR, "Fix rotation/retard: walls {} needs {} fix IDs, found {}", n, n,
                   narg - iarg - 2);
      for (long k = 0; k < n; k++) wall_ids.emplace_back(arg[iarg + 2 + k]);
      iarg += 2 + static_cast<int>(n);
    } else if (strcmp(arg[iarg], "pair_contacts") == 0) {
      if (iarg + 1 >= narg)
        error->all(FLERR, "Fix rotation/retard: keyword 'pair_contacts' needs auto, list, touch or "
                   "sweep");
      const char *how = arg[iarg + 1];
      if (strcmp(how, "auto") == 0) pair_contacts = PairContacts::AUTO;
      else if (strcmp(how, "list") == 0) pair_contacts = PairContacts::LIST;
      else if (strcmp(how, "touch") == 0) pair_contacts = PairContacts::TOUCH;
      else if (strcmp(how, "sweep") == 0) pair_contacts = PairContacts::SWEEP;
      else
        error->all(FLERR, "Fix rotation/retard: pair_contacts must be auto, list, touch or sweep, "
                   "got '{}'", how);
      iarg += 2;
    } else {
      error->all(FLERR, "Fix rotation/retard: unknown keyword '{}' (expected bb, bw, walls or "
                 "pair_contacts)", arg[iarg]);
    }
  }
  if (!have_bb) error->all(FLERR, "Fix rotation/retard: missing ball-ball parameter set 'bb'");
  if (!have_bw) error->all(FLERR, "Fix rotation/retard: missing ball-wall parameter set 'bw'");

  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
  comm_forward = FORWARD_SIZE;
  comm_reverse = REVERSE_SIZE;
  allocate();
}

FixRotationRetard::~FixRotationRetard()
{
  memory->destroy(contact_count);
  memory->destroy(speed_sums);
  memory->destroy(reads_speeds);
  memory->destroy(wall_count);
}

// One set: "bb|bw zeta Z kv KV lambda LC vstart VSR vstop VRS", keys in any order.
void FixRotationRetard::parse_set(const char *name, int &iarg, int narg, char **arg,
                                  RetardLaw::Params &p)
{
  bool seen[5] = {false, false, false, false, false};
  iarg++;
  while (iarg < narg) {
    int key = -1;
    for (int k = 0; k < 5; k++)
      if (strcmp(arg[iarg], KEYS[k]) == 0) key = k;
    if (key < 0) break;
    if (seen[key])
      error->all(FLERR, "Fix rotation/retard: {} {} given twice", name, KEYS[key]);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix rotation/retard: {} {} is missing its value", name, KEYS[key]);
    const std::string what = fmt::format("Fix rotation/retard: {} {}", name, KEYS[key]);
    const double value = PluginArgs::number(error, what, arg[iarg + 1], true);
    if (key != 0 && value < 0.0)    // every parameter but zeta is >= 0
      error->all(FLERR, "{} must be >= 0 or inf, got {}", what, arg[iarg + 1]);
    switch (key) {
      case 0: p.zeta = value; break;
      case 1: p.kv = value; break;
      case 2: p.lambda_c = value; break;
      case 3: p.vstart = value; break;
      case 4: p.vstop = value; break;
    }
    seen[key] = true;
    iarg += 2;
  }
  for (int k = 0; k < 5; k++)
    if (!seen[k])
      error->all(FLERR, "Fix rotation/retard: {} set is missing {} (needs zeta, kv, lambda, "
                 "vstart and vstop)", name, KEYS[k]);
  if (p.vstop > p.vstart)
    error->all(FLERR, "Fix rotation/retard: {} vstop ({}) must not exceed vstart ({})", name,
               p.vstop, p.vstart);
}

int FixRotationRetard::setmask()
{
  return END_OF_STEP;
}

void FixRotationRetard::init()
{
  if (force->pair == nullptr)
    error->all(FLERR, "Fix rotation/retard requires a granular pair style to define contacts");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Fix rotation/retard requires ghost velocities: use 'comm_modify vel yes'");

  walls.clear();
  for (const auto &wid : wall_ids) {
    Fix *wall = modify->get_fix_by_id(wid);
    if (!wall) error->all(FLERR, "Fix rotation/retard: walls names fix ID '{}', which does not exist", wid);
    if (!is_wall_gran(wall->style))
      error->all(FLERR, "Fix rotation/retard: walls fix '{}' has style {}, expected wall/gran or "
                 "wall/gran/region (or their /opt)", wid, wall->style);
    if (!wall->peratom_flag || wall->size_peratom_cols < 8)
      error->all(FLERR, "Fix rotation/retard: wall fix '{}' has no per-atom contact data; add "
                 "the 'contacts' keyword to it", wid);
    walls.push_back(wall);
  }
  wall_lists.clear();
  for (Fix *wall : walls) {
    int dim = 0;
    auto *listed = lists_contact_atoms(wall->style)
        ? static_cast<WallContactAtoms *>(wall->extract("contact_atoms", dim)) : nullptr;
    if (!listed || listed->layout != WallContactAtoms::LAYOUT) {
      wall_lists.clear();
      break;
    }
    wall_lists.push_back(listed);
  }
  if (!wall_lists.empty() && comm->me == 0)
    utils::logmesg(lmp, "fix rotation/retard: wall contacts from the wall fixes' lists of their atoms "
                   "in contact\n");
  // the pair style's contact list first (auto or list), then its touch flags.
  // (The pair style's init, which comes before this one, forgets who wanted
  // the list: a fix that is gone, or a pair style deleted since, leaves no
  // request or pointer behind.)
  contact_list = nullptr;
  std::string why_no_list = "asked for";
  if (pair_contacts == PairContacts::AUTO || pair_contacts == PairContacts::LIST) {
    int dim = 0;
    auto *offered = static_cast<PairContactList *>(force->pair->extract("contact_pairs", dim));
    if (!offered)
      why_no_list = fmt::format("pair style {} keeps no contact list (granular/opt does, in "
                                "atomic systems)", force->pair_style);
    else if (offered->layout != PairContactList::LAYOUT)
      why_no_list = fmt::format("pair style {}'s contact list has layout {}, this fix reads {}",
                                force->pair_style, offered->layout, PairContactList::LAYOUT);
    else
      contact_list = offered;
  }
  if (!contact_list && pair_contacts == PairContacts::LIST)
    error->all(FLERR, "Fix rotation/retard: pair_contacts list cannot read the pair style's "
               "contact list: {}", why_no_list);
  if (contact_list) contact_list->wanted = true;
  const std::string why_not = (contact_list || pair_contacts == PairContacts::SWEEP ||
                               pair_contacts == PairContacts::LIST)
      ? "asked for" : touch.attach(lmp);
  from_touch = why_not.empty();
  if (!from_touch && pair_contacts == PairContacts::TOUCH)
    error->all(FLERR, "Fix rotation/retard: pair_contacts touch cannot read the pair style's "
               "touch flags: {}", why_not);
  if (comm->me == 0 && contact_list)
    utils::logmesg(lmp, "fix rotation/retard: pair contacts from pair style {}'s contact list\n",
                   force->pair_style);
  else if (comm->me == 0 && from_touch)
    utils::logmesg(lmp, "fix rotation/retard: pair contacts from pair style {}'s touch flags\n",
                   force->pair_style);
  else if (comm->me == 0 && pair_contacts == PairContacts::AUTO)
    utils::logmesg(lmp, "fix rotation/retard: pair contacts from a sweep of the pair list ({})\n",
                   why_not);
  // the sweep: a half, size-aware list; identical to the granular pair's, so LAMMPS copies it
  if (!contact_list && !from_touch)
    neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
  build_tables();
}

void FixRotationRetard::reset_dt()
{
  build_tables();
}

// Contact counts above this use the plain formulas (slower, same result).
static constexpr int TABLE_CONTACTS = 64;

void FixRotationRetard::build_tables()
{
  table_bb = RetardLaw::StepTable(ball_ball, update->dt, TABLE_CONTACTS);
  table_bw = RetardLaw::StepTable(ball_wall, update->dt, TABLE_CONTACTS);
  bb_reads_speeds = table_bb.uses_relative_speed() || table_bb.uses_shear_speed();
  bw_reads_speeds = table_bw.uses_relative_speed() || table_bw.uses_shear_speed();
  speeds_used = bb_reads_speeds || bw_reads_speeds;
}

void FixRotationRetard::init_list(int, NeighList *ptr)
{
  list = ptr;
}

// Fill the output columns for step 0 without touching omega or the states.
void FixRotationRetard::setup(int)
{
  evaluate(false);
}

void FixRotationRetard::end_of_step()
{
  evaluate(true);
}

// [1] rolling count, [2] mean contacts per group atom, [3] rotational KE removed last step
double FixRotationRetard::compute_vector(int n)
{
  if (!vector_reduced) {
    double local[4] = {local_rolling, local_contacts, local_group, local_removed};
    double total[4];
    MPI_Allreduce(local, total, 4, MPI_DOUBLE, MPI_SUM, world);
    global_vector[0] = total[0];
    global_vector[1] = total[2] > 0.0 ? total[1] / total[2] : 0.0;
    global_vector[2] = total[3];
    vector_reduced = true;
  }
  return global_vector[n];
}

double FixRotationRetard::memory_usage()
{
  return FixPerAtomStore::memory_usage() +
      static_cast<double>(nmax_sums) * (NSPEEDS * sizeof(double) + 3 * sizeof(int));
}
