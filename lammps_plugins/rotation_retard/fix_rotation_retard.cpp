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

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int FORWARD_SIZE = 7;    // v, omega and speed flag of ghosts
constexpr int REVERSE_SIZE = 3;    // count, sum |v_rel|, sum |v_shear|
// sphere moment of inertia factor; 2-D discs are treated as spheres too,
// as LAMMPS atom_style sphere does unless told "disc"
constexpr double INERTIA_SPHERE = 0.4;
const char *const KEYS[5] = {"zeta", "kv", "lambda", "vstart", "vstop"};
}    // namespace

FixRotationRetard::FixRotationRetard(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), bb_reads_speeds(true), bw_reads_speeds(true), speeds_used(true),
    list(nullptr), peratom(nullptr), nmax_sums(0), sums(nullptr), speed_flag(nullptr),
    local_rolling(0.0), local_contacts(0.0),
    local_group(0.0), local_removed(0.0), vector_reduced(false), global_vector{0.0, 0.0, 0.0}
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
      char *end = nullptr;
      long n = strtol(arg[iarg + 1], &end, 10);
      if (*end != '\0' || n < 1)
        error->all(FLERR, "Fix rotation/retard: walls count must be an integer >= 1, got '{}'",
                   arg[iarg + 1]);
      if (iarg + 1 + n > narg - 1)
        error->all(FLERR, "Fix rotation/retard: walls {} needs {} fix IDs, found {}", n, n,
                   narg - iarg - 2);
      for (long k = 0; k < n; k++) wall_ids.emplace_back(arg[iarg + 2 + k]);
      iarg += 2 + static_cast<int>(n);
    } else {
      error->all(FLERR, "Fix rotation/retard: unknown keyword '{}' (expected bb, bw or walls)",
                 arg[iarg]);
    }
  }
  if (!have_bb) error->all(FLERR, "Fix rotation/retard: missing ball-ball parameter set 'bb'");
  if (!have_bw) error->all(FLERR, "Fix rotation/retard: missing ball-wall parameter set 'bw'");

  peratom_flag = 1;
  size_peratom_cols = NCOLS;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;
  restart_peratom = 1;
  create_attribute = 1;
  comm_forward = FORWARD_SIZE;
  comm_reverse = REVERSE_SIZE;

  FixRotationRetard::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixRotationRetard::set_arrays(i);
}

FixRotationRetard::~FixRotationRetard()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(peratom);
  memory->destroy(sums);
  memory->destroy(speed_flag);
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
    double value = parse_value(name, KEYS[key], arg[iarg + 1], key == 0);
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

// A number or "inf"; every parameter but zeta must be >= 0.
double FixRotationRetard::parse_value(const char *set, const char *key, const char *text,
                                      bool allow_negative)
{
  double value;
  if (strcmp(text, "inf") == 0 || strcmp(text, "INF") == 0) {
    value = RetardLaw::INF;
  } else {
    char *end = nullptr;
    errno = 0;
    value = strtod(text, &end);
    if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(value))
      error->all(FLERR, "Fix rotation/retard: {} {} expects a number or inf, got '{}'", set, key,
                 text);
  }
  if (!allow_negative && value < 0.0)
    error->all(FLERR, "Fix rotation/retard: {} {} must be >= 0 or inf, got {}", set, key, text);
  return value;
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
    if (strcmp(wall->style, "wall/gran") != 0 && strcmp(wall->style, "wall/gran/region") != 0)
      error->all(FLERR, "Fix rotation/retard: walls fix '{}' has style {}, expected wall/gran or "
                 "wall/gran/region", wid, wall->style);
    if (!wall->peratom_flag || wall->size_peratom_cols < 8)
      error->all(FLERR, "Fix rotation/retard: wall fix '{}' has no per-atom contact data; add "
                 "the 'contacts' keyword to it", wid);
    walls.push_back(wall);
  }
  // a half, size-aware list; identical to the granular pair's, so LAMMPS copies it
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

// Sum over overlapping neighbour pairs of the contact count and, where the
// parameter set of either atom reads them, the centre relative speed
// |v_i - v_j| and the shear speed at the contact point. Skipping the speeds
// where no set reads them (e.g. the ball-ball rows of Table 2) is what keeps
// this loop cheap next to the pair style's own.
void FixRotationRetard::accumulate_pair_contacts()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const bool any_speeds = speeds_used;
  double *flat = nmax_sums ? &sums[0][0] : nullptr;    // contiguous rows: no pointer chase per j

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2], ri = radius[i];
    const bool i_reads = any_speeds && speed_flag[i] != 0.0;
    double count_i = 0.0, vrel_i = 0.0, vshear_i = 0.0;    // kept in registers
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = ri + radius[j];
      if (rsq >= radsum * radsum) continue;

      const bool to_j = newton_pair || j < nlocal;
      count_i += 1.0;
      if (to_j) flat[NSUMS * j + COUNT] += 1.0;
      if (!i_reads && !(any_speeds && speed_flag[j] != 0.0)) continue;

      const double vrx = v[i][0] - v[j][0], vry = v[i][1] - v[j][1], vrz = v[i][2] - v[j][2];
      const double r = sqrt(rsq);
      const double rinv = r > 0.0 ? 1.0 / r : 0.0;
      const double nx = dx * rinv, ny = dy * rinv, nz = dz * rinv;    // from j to i
      const double vn = vrx * nx + vry * ny + vrz * nz;
      // contact-point slip: v_t - (r_i w_i + r_j w_j) x n
      const double wx = ri * omega[i][0] + radius[j] * omega[j][0];
      const double wy = ri * omega[i][1] + radius[j] * omega[j][1];
      const double wz = ri * omega[i][2] + radius[j] * omega[j][2];
      const double sx = vrx - vn * nx - (wy * nz - wz * ny);
      const double sy = vry - vn * ny - (wz * nx - wx * nz);
      const double sz = vrz - vn * nz - (wx * ny - wy * nx);
      const double vrel = sqrt(vrx * vrx + vry * vry + vrz * vrz);
      const double vshear = sqrt(sx * sx + sy * sy + sz * sz);
      vrel_i += vrel;
      vshear_i += vshear;
      if (to_j) {
        flat[NSUMS * j + VREL] += vrel;
        flat[NSUMS * j + VSHEAR] += vshear;
      }
    }
    sums[i][COUNT] += count_i;
    sums[i][VREL] += vrel_i;
    sums[i][VSHEAR] += vshear_i;
  }
}

// Owned atoms, one pass: wall contacts (column 1 of each wall fix's per-atom
// array), the speed flag, and the wall terms of the sums. Walls are taken as
// stationary, as every wall of the study-001 scenes is; the contact normal
// comes from the contact point on the wall (columns 5-7).
void FixRotationRetard::start_sums_with_walls()
{
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int nwalls = static_cast<int>(walls.size());

  for (int i = 0; i < nlocal; i++) {
    double *s = sums[i];
    int nwall = 0;
    for (int w = 0; w < nwalls; w++) {
      double **contact = walls[w]->array_atom;
      if (contact && contact[i][0] > 0.0) nwall++;
    }
    peratom[i][WALL_CONTACTS] = nwall;
    s[COUNT] = nwall;
    s[VREL] = s[VSHEAR] = 0.0;
    const bool reads = nwall > 0 ? bw_reads_speeds : bb_reads_speeds;
    speed_flag[i] = reads ? 1.0 : 0.0;
    if (!reads || nwall == 0) continue;

    for (int w = 0; w < nwalls; w++) {
      double **contact = walls[w]->array_atom;
      if (!contact || contact[i][0] <= 0.0) continue;
      double nx = x[i][0] - contact[i][4], ny = x[i][1] - contact[i][5],
             nz = x[i][2] - contact[i][6];
      const double d = sqrt(nx * nx + ny * ny + nz * nz);
      const double dinv = d > 0.0 ? 1.0 / d : 0.0;
      nx *= dinv;
      ny *= dinv;
      nz *= dinv;
      const double vn = v[i][0] * nx + v[i][1] * ny + v[i][2] * nz;
      const double wx = radius[i] * omega[i][0], wy = radius[i] * omega[i][1],
                   wz = radius[i] * omega[i][2];
      const double sx = v[i][0] - vn * nx - (wy * nz - wz * ny);
      const double sy = v[i][1] - vn * ny - (wz * nx - wx * nz);
      const double sz = v[i][2] - vn * nz - (wx * ny - wy * nx);
      s[VREL] += sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
      s[VSHEAR] += sqrt(sx * sx + sy * sy + sz * sz);
    }
  }
  // ghosts collect pair terms for their owners (reverse comm, newton on)
  const int nall = nlocal + atom->nghost;
  if (force->newton_pair && nall > nlocal)
    memset(&sums[nlocal][0], 0, sizeof(double) * NSUMS * (nall - nlocal));
}

void FixRotationRetard::evaluate(bool apply)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  if (nall > nmax_sums) {
    nmax_sums = atom->nmax > nall ? atom->nmax : nall;
    memory->destroy(sums);
    memory->destroy(speed_flag);
    memory->create(sums, nmax_sums, NSUMS, "rotation/retard:sums");
    memory->create(speed_flag, nmax_sums, "rotation/retard:speed_flag");
  }
  start_sums_with_walls();
  // ghosts carry start-of-step velocities and no speed flags; refresh them so
  // a pair split across ranks sees the same v and omega as a pair inside one
  if (speeds_used) comm->forward_comm(this);
  accumulate_pair_contacts();
  if (force->newton_pair) comm->reverse_comm(this);

  double **omega = atom->omega;
  double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  local_rolling = local_contacts = local_group = 0.0;
  if (apply) local_removed = 0.0;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    local_group += 1.0;
    const int c = static_cast<int>(sums[i][COUNT]);
    peratom[i][CONTACTS] = c;
    local_contacts += c;
    if (c == 0) {    // free flight: spin and state are left alone
      peratom[i][COEFF_K] = 1.0;
      peratom[i][LAMBDA] = RetardLaw::INF;
      local_rolling += peratom[i][STATE];
      continue;
    }
    const RetardLaw::StepTable &set = peratom[i][WALL_CONTACTS] > 0.0 ? table_bw : table_bb;
    const double k = set.k(c);
    const double lambda = set.lambda(sums[i][VSHEAR] / c);
    peratom[i][COEFF_K] = k;
    peratom[i][LAMBDA] = lambda;
    if (!apply) {
      local_rolling += peratom[i][STATE];
      continue;
    }

    const bool rolling = RetardLaw::next_rolling_state(peratom[i][STATE] > 0.5, sums[i][VREL] / c,
                                                       set.parameters());
    peratom[i][STATE] = rolling ? 1.0 : 0.0;
    const double factor = rolling ? set.factor(c, lambda) : 0.0;
    if (factor != 1.0) {
      const double w2 = omega[i][0] * omega[i][0] + omega[i][1] * omega[i][1] +
          omega[i][2] * omega[i][2];
      const double inertia = INERTIA_SPHERE * rmass[i] * radius[i] * radius[i];
      local_removed += 0.5 * inertia * w2 * (1.0 - factor * factor);
      omega[i][0] *= factor;
      omega[i][1] *= factor;
      omega[i][2] *= factor;
    }
    local_rolling += peratom[i][STATE];
  }
  vector_reduced = false;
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

void FixRotationRetard::grow_arrays(int nmax)
{
  memory->grow(peratom, nmax, NCOLS, "rotation/retard:peratom");
  array_atom = peratom;
}

void FixRotationRetard::copy_arrays(int i, int j, int)
{
  for (int m = 0; m < NCOLS; m++) peratom[j][m] = peratom[i][m];
}

// New atoms start sliding, with no contacts recorded.
void FixRotationRetard::set_arrays(int i)
{
  for (int m = 0; m < NCOLS; m++) peratom[i][m] = 0.0;
  peratom[i][COEFF_K] = 1.0;
  peratom[i][LAMBDA] = RetardLaw::INF;
}

int FixRotationRetard::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < NCOLS; m++) buf[m] = peratom[i][m];
  return NCOLS;
}

int FixRotationRetard::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < NCOLS; m++) peratom[nlocal][m] = buf[m];
  return NCOLS;
}

// Only the sliding/rolling state persists; the rest is recomputed each step.
int FixRotationRetard::pack_restart(int i, double *buf)
{
  buf[0] = 2;    // LAMMPS convention: first value is the count, itself included
  buf[1] = peratom[i][STATE];
  return 2;
}

void FixRotationRetard::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  set_arrays(nlocal);
  peratom[nlocal][STATE] = extra[nlocal][m + 1];
}

int FixRotationRetard::size_restart(int)
{
  return 2;
}

int FixRotationRetard::maxsize_restart()
{
  return 2;
}

int FixRotationRetard::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  double **v = atom->v, **omega = atom->omega;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    buf[m++] = v[j][0];
    buf[m++] = v[j][1];
    buf[m++] = v[j][2];
    buf[m++] = omega[j][0];
    buf[m++] = omega[j][1];
    buf[m++] = omega[j][2];
    buf[m++] = speed_flag[j];
  }
  return m;
}

void FixRotationRetard::unpack_forward_comm(int n, int first, double *buf)
{
  double **v = atom->v, **omega = atom->omega;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    v[i][0] = buf[m++];
    v[i][1] = buf[m++];
    v[i][2] = buf[m++];
    omega[i][0] = buf[m++];
    omega[i][1] = buf[m++];
    omega[i][2] = buf[m++];
    speed_flag[i] = buf[m++];
  }
}

int FixRotationRetard::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = sums[i][COUNT];
    buf[m++] = sums[i][VREL];
    buf[m++] = sums[i][VSHEAR];
  }
  return m;
}

void FixRotationRetard::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list_[k];
    sums[j][COUNT] += buf[m++];
    sums[j][VREL] += buf[m++];
    sums[j][VSHEAR] += buf[m++];
  }
}

double FixRotationRetard::memory_usage()
{
  return static_cast<double>(atom->nmax) * NCOLS * sizeof(double) +
      static_cast<double>(NSUMS + 1) * nmax_sums * sizeof(double);
}
