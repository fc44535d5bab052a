#include "fix_wall_gran_opt.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "region.h"
#include "update.h"

#include "model_args.h"
#include "contact_law_batch.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr double BIG = 1.0e20;    // fix wall/gran's position of a NULL plane
}    // namespace

// With `suffix opt` LAMMPS builds this fix for `fix ... wall/gran` and
// `fix ... wall/gran/region` (arg[2] keeps the stock name); named directly,
// arg[2] is the /opt name. Either way the stock style decides the wall:
//   fix ID group wall/gran[/opt] granular hooke kn e damping D tangential
//       linear_history kt xt mu xplane|yplane|zplane lo hi [contacts]
//   fix ID group wall/gran/region[/opt] granular hooke ... mu region ID [contacts]
FixWallGranOpt::FixWallGranOpt(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, store_layout(lmp, narg, arg)), idregion(nullptr), region(nullptr),
    slots(1), dt(0.0), state0(0), slot_of(nullptr), dynamic_groups(false), members_nlocal(-1),
    batch(new HookeContact::Batch)
{
  const bool region_style = utils::strmatch(arg[2], "^wall/gran/region");
  const std::string stock = region_style ? "wall/gran/region" : "wall/gran";
  what = "Fix " + stock + "/opt";
  const std::string use_stock = "(stock fix " + stock + " has it: `suffix off` before the fix, or -var accel off)";
  if (narg < 6 || strcmp(arg[3], "granular") != 0 || strcmp(arg[4], "hooke") != 0)
    error->all(FLERR, "{}: expects granular hooke kn e damping coeff_restitution|mass_velocity "
               "tangential linear_history kt xt mu, then {} {}; other models: {}", what,
               region_style ? "region ID" : "xplane|yplane|zplane lo hi", "[contacts]", use_stock);
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "{} requires atom style sphere", what);
  if (narg < 7) error->all(FLERR, "{}: hooke needs kn and e", what);
  const HookeArgs::Model model = HookeArgs::parse(error, what, narg, arg, 4, true);
  coeffs = HookeArgs::coeffs(model.numbers, model.damping);

  int iarg = model.next;
  if (iarg >= narg)
    error->all(FLERR, "{}: the wall is missing: {}", what, region_style ? "region ID" : "xplane|yplane|zplane lo hi");
  const char *style = arg[iarg];
  const bool plane = strcmp(style, "xplane") == 0 || strcmp(style, "yplane") == 0 || strcmp(style, "zplane") == 0;
  if (!region_style && plane) {
    wallstyle = style[0] - 'x';
    if (iarg + 2 >= narg) error->all(FLERR, "{}: {} needs lo and hi (a number or NULL)", what, style);
    lo = strcmp(arg[iarg + 1], "NULL") == 0 ? -BIG
        : PluginArgs::number(error, what + ": " + style + " lo", arg[iarg + 1]);
    hi = strcmp(arg[iarg + 2], "NULL") == 0 ? BIG
        : PluginArgs::number(error, what + ": " + style + " hi", arg[iarg + 2]);
    if (lo == -BIG && hi == BIG) error->all(FLERR, "{}: {} NULL NULL is no wall", what, style);
    if (lo != -BIG && hi != BIG && lo >= hi)
      error->all(FLERR, "{}: {} lo must be below hi, got {} {}", what, style, arg[iarg + 1], arg[iarg + 2]);
    iarg += 3;
  } else if (region_style && strcmp(style, "region") == 0) {
    wallstyle = REGION;
    if (iarg + 1 >= narg) error->all(FLERR, "{}: region needs a region ID", what);
    region = domain->get_region_by_id(arg[iarg + 1]);
    if (!region) error->all(FLERR, "{}: region {} does not exist", what, arg[iarg + 1]);
    idregion = utils::strdup(arg[iarg + 1]);
    slots = region->tmax;
    iarg += 2;
  } else if (region_style) {
    error->all(FLERR, "{}: the wall must be region ID, got '{}'", what, style);
  } else {
    error->all(FLERR, "{}: the wall must be xplane, yplane or zplane, got '{}'{}", what, style,
               strcmp(style, "zcylinder") == 0 ? " " + use_stock
               : strcmp(style, "region") == 0 ? " (a region wall is fix wall/gran/region's)" : "");
  }
  bool contacts = false;
  for (; iarg < narg; iarg++) {
    if (strcmp(arg[iarg], "contacts") == 0) {
      if (contacts) error->all(FLERR, "{}: contacts given twice", what);
      contacts = true;
    } else {
      error->all(FLERR, "{}: keyword '{}' is not supported (only contacts; wiggle, shear and "
                 "temperature: {})", what, arg[iarg], use_stock);
    }
  }

  state0 = contacts ? ROW : 0;
  if (width != state0 + 2 + slots * (1 + HISTORY))
    error->all(FLERR, "{}: the per-atom row does not fit the wall (region {} changed?)", what,
               idregion ? idregion : "none");
  slot_of = new int[slots];
  allocate();
  if (contacts) size_peratom_cols = ROW;    // the stock fixes' contact row; the state follows it
}

FixWallGranOpt::~FixWallGranOpt()
{
  if (copymode) return;
  delete[] idregion;
  delete[] slot_of;
  memory->destroy(touched.atoms);
}

int FixWallGranOpt::setmask()
{
  return POST_FORCE;
}

void FixWallGranOpt::init()
{
  dt = update->dt;
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "{} does not support run_style respa: use the stock style (`suffix off` or -var accel off)", what);
  for (const char *rigid : {"^rigid", "^poems"})
    if (!modify->get_fix_by_style(rigid).empty())
      error->all(FLERR, "{} does not support rigid bodies (their masses): use the stock style (`suffix off` "
                 "or -var accel off)", what);
  // a dynamic group (fix GROUP) may change members between rebuilds
  dynamic_groups = !modify->get_fix_by_style("^GROUP$").empty();
  members_nlocal = -1;
  if (wallstyle == REGION) {
    region = domain->get_region_by_id(idregion);
    if (!region) error->all(FLERR, "{}: region {} does not exist", what, idregion);
    if (region->tmax != slots)
      error->all(FLERR, "{}: region {} changed since the fix was defined", what, idregion);
    if (region->dynamic_check())
      error->all(FLERR, "{}: region {} moves; this fix takes fixed walls (stock fix wall/gran/region "
                 "moves with it: `suffix off` before the fix, or -var accel off)", what, idregion);
    region_contacts.bind(region);
  }
}

void FixWallGranOpt::setup(int vflag)
{
  post_force(vflag);
}

void FixWallGranOpt::reset_dt()
{
  dt = update->dt;
}

// The contact rows are cleared where they were set (fix wall/gran clears
// every atom's row at every step, the larger part of its cost with many
// walls and few atoms touching each).
void FixWallGranOpt::post_force(int)
{
  const int nlocal = atom->nlocal;
  if (touched.capacity < nlocal) {
    touched.capacity = nlocal + nlocal / 2 + 64;
    memory->grow(touched.atoms, touched.capacity, "wall/gran/opt:touched");
  }
  touched.count = 0;
  touched.step = update->ntimestep;
  touched.nlocal = nlocal;
  if (wallstyle == REGION)
    region_forces();
  else
    plane_forces();
}

// The atoms of the group, in order, in `members`. Atoms change places, and
// fix wall/reach's groups their members, only where the neighbour lists are
// rebuilt (or between runs), so the list is kept between rebuilds unless a
// dynamic group may change it at any step. Rows set on the last step belong
// to its members; at a rebuild every atom's flag is read.
void FixWallGranOpt::gather_members()
{
  const int nlocal = atom->nlocal;
  const bool same_atoms = neighbor->ago > 0 && !update->setupflag && !dynamic_groups &&
      members_nlocal == nlocal;
  if (same_atoms) {
    if (peratom_flag)
      for (const int i : members)
        if (row_set(i)) clear_row(i);
    return;
  }
  const int *mask = atom->mask;
  members.resize(nlocal);
  int count = 0;
  for (int i = 0; i < nlocal; i++) {
    if (peratom_flag && row_set(i)) clear_row(i);
    members[count] = i;
    count += (mask[i] & groupbit) != 0;
  }
  members.resize(count);
  members_nlocal = nlocal;
}

void FixWallGranOpt::clear_row(int i)
{
  for (int m = 0; m < ROW; m++) array_atom[i][m] = 0.0;
  row_set(i) = 0;
}

void FixWallGranOpt::store_row(int i, const double *force, const double *dx)
{
  if (!row_set(i)) touched.atoms[touched.count++] = i;    // (a second region contact: once)
  double *row = array_atom[i];
  const double *xi = atom->x[i];
  row[0] = 1.0;
  row[1] = force[0];
  row[2] = force[1];
  row[3] = force[2];
  row[4] = xi[0] - dx[0];
  row[5] = xi[1] - dx[1];
  row[6] = xi[2] - dx[2];
  row[7] = atom->radius[i];
  row_set(i) = 1;
}

// fix wall/gran's planes (FixWallGran::post_force): the nearer of the two
// planes, as a signed distance along the axis, one history per atom.
void FixWallGranOpt::plane_forces()
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const bool rows = peratom_flag != 0;
  const bool advance = !update->setupflag;
  const double still[3] = {0.0, 0.0, 0.0};    // the wall's velocity and spin
  const int axis = wallstyle;
  HookeContact::Result out;

  gather_members();
  for (const int i : members) {
    double d[3] = {0.0, 0.0, 0.0};
    const double del1 = x[i][axis] - lo, del2 = hi - x[i][axis];
    d[axis] = del1 < del2 ? del1 : -del2;
    const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double radi = radius[i];
    double *xi = history_of(i);    // (planes: one slot)
    if (!(rsq < radi * radi)) {
      xi[0] = xi[1] = xi[2] = 0.0;
      continue;
    }
    HookeContact::contact_at<true>(coeffs, d, std::sqrt(rsq), radi, radi, 0.0, v[i], still, omega[i], still,
                                   rmass[i], dt, advance, xi, out);
    for (int k = 0; k < 3; k++) {
      f[i][k] += out.force[k];
      torque[i][k] += out.torque_i[k];
    }
    if (rows) store_row(i, out.force, d);
  }
}

// fix wall/gran/region's walls (FixWallGranRegion::post_force): every
// sub-surface of the region within the ball's radius is a contact, each with
// its own history, matched to the last step's by the sub-surface's index
// (the region's match() and surface() as that fix calls them, or one call
// where the region's style makes match() redundant: region_contacts.h).
// The contacts are solved in batches (contact_law_batch.h, the scalar
// law's bits) and added in the order found: a ball's forces only add to its
// own rows, and no contact reads another's.
void FixWallGranOpt::region_forces()
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const bool rows = peratom_flag != 0;
  const bool advance = !update->setupflag;
  const double still[3] = {0.0, 0.0, 0.0};
  HookeContact::Batch &b = *batch;
  b.wall = coeffs;
  int owner[HookeContact::Batch::SIZE];
  double *spring[HookeContact::Batch::SIZE];
  b.n = 0;

  auto add_batch = [&]() {
    HookeContact::solve_walls(b, dt, advance);
    for (int k = 0; k < b.n; k++) {
      const int i = owner[k];
      for (int c = 0; c < 3; c++) spring[k][c] = b.xi[c][k];
      const double force[3] = {b.force[0][k], b.force[1][k], b.force[2][k]};
      for (int c = 0; c < 3; c++) {
        f[i][c] += force[c];
        torque[i][c] += b.torque_i[c][k];
      }
      if (rows) {    // (the last contact's, as fix wall/gran/region)
        const double d[3] = {b.dx[0][k], b.dx[1][k], b.dx[2][k]};
        store_row(i, force, d);
      }
    }
    b.n = 0;
  };

  gather_members();
  for (const int i : members) {
    const double radi = radius[i];
    const int nc = region_contacts.find(x[i], radi);
    if (nc > slots) error->one(FLERR, "{}: more contacts of one ball with region {} than it allows", what, idregion);
    if (nc == 0) {
      contact_count(i) = 0;
      continue;
    }
    match_slots(i, nc);
    for (int ic = 0; ic < nc; ic++) {
      const Region::Contact &c = region->contact[ic];
      double *xi = history_of(i) + HISTORY * slot_of[ic];
      const double r = c.r;
      if (!(r * r < radi * radi)) {
        xi[0] = xi[1] = xi[2] = 0.0;
        continue;
      }
      if (b.n == HookeContact::Batch::SIZE) add_batch();
      const int k = b.n++;
      const double d[3] = {c.delx, c.dely, c.delz};
      for (int dim = 0; dim < 3; dim++) {
        b.dx[dim][k] = d[dim];
        b.vr[dim][k] = v[i][dim] - still[dim];
        b.wr[dim][k] = radi * omega[i][dim] + c.radius * still[dim];
        b.xi[dim][k] = xi[dim];
      }
      b.r[k] = r;
      b.radi[k] = radi;
      b.radj[k] = c.radius;
      b.meff[k] = rmass[i];
      owner[k] = i;
      spring[k] = xi;
    }
  }
  add_batch();
}

// The slot of each of atom i's nc contacts (slot_of), as
// FixWallGranRegion::update_contacts keeps them: a slot whose sub-surface is
// no longer touched takes the last slot's place; a newly touched sub-surface
// gets a new slot with a zero spring.
void FixWallGranOpt::match_slots(int i, int nc)
{
  double *w = walls_of(i);
  double *h = history_of(i);
  const Region::Contact *contact = region->contact;
  if (nc == 1) {
    slot_of[0] = 0;
    if (contact_count(i) == 0) {
      contact_count(i) = 1;
      w[0] = contact[0].iwall;
      h[0] = h[1] = h[2] = 0.0;
      return;
    }
    if (contact_count(i) == 1 && contact[0].iwall == w[0]) return;
  }
  int kept = 0;
  while (kept < contact_count(i)) {
    int m = 0;
    while (m < nc && contact[m].iwall != w[kept]) m++;
    if (m < nc) {
      kept++;
      continue;
    }
    const int last = static_cast<int>(--contact_count(i));
    for (int k = 0; k < HISTORY; k++) h[HISTORY * kept + k] = h[HISTORY * last + k];
    w[kept] = w[last];
  }
  // (LAMMPS files slot -> contact here and reads it as contact -> slot; the
  // two agree for up to two contacts, the most a ball meets in these scenes.
  // Kept as LAMMPS has it, so that the forces are LAMMPS's to the bit.)
  const int old = static_cast<int>(contact_count(i));
  for (int inew = 0; inew < nc; inew++) {
    int m = 0;
    while (m < old && w[m] != contact[inew].iwall) m++;
    if (m < old) {
      slot_of[m] = inew;
    } else {
      const int add = static_cast<int>(contact_count(i)++);
      slot_of[add] = inew;
      for (int k = 0; k < HISTORY; k++) h[HISTORY * add + k] = 0.0;
      w[add] = contact[inew].iwall;
    }
  }
}

// "contact_atoms": the atoms in contact on the last force call
// (common/wall_contact_atoms.h), kept only with contacts, as the rows are.
void *FixWallGranOpt::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "contact_atoms") == 0 && peratom_flag) return &touched;
  return nullptr;
}
