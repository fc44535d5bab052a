/* fix rotne/prager: overdamped RPY dynamics (study 000), the group's integrator. */

#include "fix_rotne_prager.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include "plugin_args.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int PACKED = 8;    // tag, x, y, z, radius, fx, fy, fz
const std::string STYLE = "Fix rotne/prager";

StoreLayout hydro_layout()
{
  StoreLayout layout;
  layout.width = 3;
  layout.expose = true;
  return layout;
}
}    // namespace

FixRotnePrager::FixRotnePrager(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, hydro_layout()), mu(0.0), kn(0.0), have_kn(false), wall(false),
    wall_z(0.0), method(RPY::DIRECT), theta(0.0), cutoff(0.0), self_only(false), dtcheck(true), dtfactor(0.5),
    vector_out{0, 0, 0, 0, 0}, eval_ms(0.0)
{
  if (!atom->radius_flag)
    error->all(FLERR, "Fix rotne/prager requires per-atom radius (atom_style sphere)");

  bool have_mu = false;
  int iarg = 3;
  while (iarg < narg) {
    const char *key = arg[iarg];
    const char *value = iarg + 1 < narg ? arg[iarg + 1] : nullptr;
    if (strcmp(key, "mu") == 0) {
      if (!value) error->all(FLERR, "Fix rotne/prager: mu is missing its value");
      mu = PluginArgs::positive(error, STYLE + ": mu", value);
      have_mu = true;
      iarg += 2;
    } else if (strcmp(key, "kn") == 0) {
      if (!value) error->all(FLERR, "Fix rotne/prager: kn is missing its value");
      kn = PluginArgs::positive(error, STYLE + ": kn", value);
      have_kn = true;
      iarg += 2;
    } else if (strcmp(key, "wall") == 0) {
      if (!value) error->all(FLERR, "Fix rotne/prager: wall needs none or noslip Z0");
      if (strcmp(value, "none") == 0) {
        wall = false;
        iarg += 2;
      } else if (strcmp(value, "noslip") == 0) {
        if (iarg + 2 >= narg) error->all(FLERR, "Fix rotne/prager: wall noslip is missing Z0");
        wall_z = PluginArgs::number(error, STYLE + ": wall noslip Z0", arg[iarg + 2]);
        wall = true;
        iarg += 3;
      } else {
        error->all(FLERR, "Fix rotne/prager: wall must be none or noslip, got '{}'", value);
      }
    } else if (strcmp(key, "method") == 0) {
      if (!value) error->all(FLERR, "Fix rotne/prager: method needs direct, tree THETA or cutoff RC");
      if (strcmp(value, "direct") == 0) {
        method = RPY::DIRECT;
        iarg += 2;
      } else if (strcmp(value, "tree") == 0 || strcmp(value, "cutoff") == 0) {
        const bool tree = strcmp(value, "tree") == 0;
        if (iarg + 2 >= narg)
          error->all(FLERR, "Fix rotne/prager: method {} is missing its {}", value, tree ? "THETA" : "RC");
        const double v = PluginArgs::positive(error, STYLE + (tree ? ": tree THETA" : ": cutoff RC"),
                                              arg[iarg + 2]);
        if (tree) {
          if (v > 1.0) error->all(FLERR, "Fix rotne/prager: tree THETA must be in (0, 1], got {}", arg[iarg + 2]);
          method = RPY::TREE;
          theta = v;
        } else {
          method = RPY::CUTOFF;
          cutoff = v;
        }
        iarg += 3;
      } else {
        error->all(FLERR, "Fix rotne/prager: method must be direct, tree or cutoff, got '{}'", value);
      }
    } else if (strcmp(key, "interaction") == 0) {
      if (!value) error->all(FLERR, "Fix rotne/prager: interaction needs full or self");
      if (strcmp(value, "full") == 0)
        self_only = false;
      else if (strcmp(value, "self") == 0)
        self_only = true;
      else
        error->all(FLERR, "Fix rotne/prager: interaction must be full or self, got '{}'", value);
      iarg += 2;
    } else if (strcmp(key, "dtcheck") == 0) {
      if (!value) error->all(FLERR, "Fix rotne/prager: dtcheck needs no or yes FACTOR");
      if (strcmp(value, "no") == 0) {
        dtcheck = false;
        iarg += 2;
      } else if (strcmp(value, "yes") == 0) {
        if (iarg + 2 >= narg) error->all(FLERR, "Fix rotne/prager: dtcheck yes is missing FACTOR");
        dtcheck = true;
        dtfactor = PluginArgs::positive(error, STYLE + ": dtcheck FACTOR", arg[iarg + 2]);
        iarg += 3;
      } else {
        error->all(FLERR, "Fix rotne/prager: dtcheck must be no or yes FACTOR, got '{}'", value);
      }
    } else {
      error->all(FLERR, "Fix rotne/prager: unknown keyword '{}' (expected mu, kn, wall, method, interaction or dtcheck)", key);
    }
  }
  if (!have_mu) error->all(FLERR, "Fix rotne/prager: missing required keyword mu (fluid viscosity)");
  if (method == RPY::CUTOFF && !wall)
    error->all(FLERR, "Fix rotne/prager: method cutoff needs wall noslip: in free space the RPY sum "
               "decays too slowly to truncate");
  if (method == RPY::TREE && wall)
    error->all(FLERR, "Fix rotne/prager: method tree is for free space; use cutoff RC with wall noslip");
  if (dtcheck && !have_kn)
    error->all(FLERR, "Fix rotne/prager: dtcheck yes needs the contact stiffness: add kn K, or use dtcheck no");

  time_integrate = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 0;
  allocate();
}

FixRotnePrager::~FixRotnePrager() = default;

int FixRotnePrager::setmask()
{
  return INITIAL_INTEGRATE;
}

// Radii must be positive; with a wall every particle must be above it; the
// explicit Euler step on the contact spring must be stable.
void FixRotnePrager::check_atoms()
{
  double *radius = atom->radius;
  double **x = atom->x;
  int *mask = atom->mask;
  double rmin = INFINITY;
  int below = 0;
  tagint below_tag = 0;
  double below_z = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    rmin = std::min(rmin, radius[i]);
    if (wall && x[i][2] - wall_z <= 0.0 && !below) {
      below = 1;
      below_tag = atom->tag[i];
      below_z = x[i][2];
    }
  }
  double rmin_all;
  MPI_Allreduce(&rmin, &rmin_all, 1, MPI_DOUBLE, MPI_MIN, world);
  int below_any;
  MPI_Allreduce(&below, &below_any, 1, MPI_INT, MPI_MAX, world);
  if (below_any) {
    if (below)
      error->one(FLERR, "Fix rotne/prager: atom {} at z = {} is not above the no-slip wall at z = {}",
                 below_tag, below_z, wall_z);
    MPI_Barrier(world);
    error->all(FLERR, "Fix rotne/prager: atoms below the no-slip wall");
  }
  if (rmin_all <= 0.0) error->all(FLERR, "Fix rotne/prager: every atom needs a radius > 0");
  if (dtcheck && std::isfinite(rmin_all)) {
    // free-space self mobility of the smallest particle bounds every diagonal entry
    const double bound = 2.0 / (kn * RPY::self_mobility(rmin_all, mu));
    if (update->dt > dtfactor * bound)
      error->all(FLERR, "Fix rotne/prager: dt = {} exceeds {} x the explicit-Euler bound "
                 "2/(kn max M_ii) = {} (kn = {}, smallest radius {}, mu = {}); lower dt, or "
                 "use dtcheck no", update->dt, dtfactor, bound, kn, rmin_all, mu);
  }
}

// checked once per run, before the first step: radii, wall, time step; then
// the velocities of the configuration as it stands (M F from the setup
// forces), so that a run 0 reports them and not zeros
void FixRotnePrager::setup(int)
{
  check_atoms();
  evaluate(false);
}

// Gather the group by atom ID, compute the owned rows, move the owned atoms.
void FixRotnePrager::initial_integrate(int)
{
  evaluate(true);
}

void FixRotnePrager::evaluate(bool move)
{
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *radius = atom->radius;
  int *mask = atom->mask;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  const bool two_d = domain->dimension == 2;

  const double start = MPI_Wtime();
  int nmine = 0;
  sendbuf.clear();
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    sendbuf.insert(sendbuf.end(), {static_cast<double>(tag[i]), x[i][0], x[i][1], x[i][2],
                                   radius[i], f[i][0], f[i][1], two_d ? 0.0 : f[i][2]});
    nmine++;
  }
  int nprocs;
  MPI_Comm_size(world, &nprocs);
  counts.assign(nprocs, 0);
  displs.assign(nprocs, 0);
  int nsend = PACKED * nmine;
  MPI_Allgather(&nsend, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  const int total = (displs[nprocs - 1] + counts[nprocs - 1]) / PACKED;
  recvbuf.resize(static_cast<size_t>(PACKED) * total);
  MPI_Allgatherv(sendbuf.data(), nsend, MPI_DOUBLE, recvbuf.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);

  // order by atom ID: the same j order, so the same sums, on any rank count
  std::vector<int> order(total);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int p, int q) {
    return recvbuf[PACKED * p] < recvbuf[PACKED * q];
  });
  gx.resize(3 * total);
  ga.resize(total);
  gf.resize(3 * total);
  std::vector<int> row_of_rank(total);
  for (int k = 0; k < total; k++) {
    const double *r = &recvbuf[PACKED * order[k]];
    for (int d = 0; d < 3; d++) {
      gx[3 * k + d] = r[1 + d];
      gf[3 * k + d] = r[5 + d];
    }
    ga[k] = r[4];
    row_of_rank[order[k]] = k;
  }

  RPY::System sys;
  sys.n = total;
  sys.x = gx.data();
  sys.a = ga.data();
  sys.f = gf.data();
  sys.mu = mu;
  sys.wall = wall;
  sys.wall_z = wall_z;

  // my atoms occupy one contiguous run of the gather; compute their rows
  int me;
  MPI_Comm_rank(world, &me);
  const int first_packed = displs[me] / PACKED;
  gv.assign(3 * static_cast<size_t>(nmine), 0.0);
  std::vector<int> rows(nmine);
  for (int k = 0; k < nmine; k++) rows[k] = row_of_rank[first_packed + k];
  if (self_only) {
    // free-draining control: v_i = M_ii F_i, set below with the self term
  } else if (method == RPY::DIRECT && !wall) {
    // free space: M_ij = M_ji, so the ranks share the pairs and sum the rows
    std::vector<double> part(3 * static_cast<size_t>(total), 0.0), all(3 * static_cast<size_t>(total));
    RPY::product_symmetric(sys, me, nprocs, part.data());
    MPI_Allreduce(part.data(), all.data(), 3 * total, MPI_DOUBLE, MPI_SUM, world);
    for (int k = 0; k < nmine; k++)
      for (int d = 0; d < 3; d++) gv[3 * k + d] = all[3 * rows[k] + d];
  } else {
    RPY::product(sys, method, method == RPY::TREE ? theta : cutoff, rows.data(), nmine, gv.data());
  }

  // velocities, the move (unless at setup) and the report
  const double dt = update->dt;
  double vmax = 0.0, vsum[3] = {0.0, 0.0, 0.0};
  int k = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int row = row_of_rank[first_packed + k];
    const RPY::Block self = RPY::self_block(sys, row);
    double vself[3] = {0.0, 0.0, 0.0};
    self.apply_add(&gf[3 * row], vself);
    for (int d = 0; d < 3; d++) {
      double vd = self_only ? vself[d] : gv[3 * k + d];
      if (two_d && d == 2) vd = 0.0;
      v[i][d] = vd;
      store[i][d] = (two_d && d == 2) ? 0.0 : vd - vself[d];
      if (move) x[i][d] += dt * vd;
      vsum[d] += vd;
    }
    vmax = std::max(vmax, std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]));
    k++;
  }
  double vmax_all, vsum_all[3];
  MPI_Allreduce(&vmax, &vmax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(vsum, vsum_all, 3, MPI_DOUBLE, MPI_SUM, world);
  vector_out[0] = vmax_all;
  for (int d = 0; d < 3; d++) vector_out[1 + d] = total ? vsum_all[d] / total : 0.0;
  double elapsed = 1000.0 * (MPI_Wtime() - start);
  MPI_Allreduce(&elapsed, &eval_ms, 1, MPI_DOUBLE, MPI_MAX, world);
  vector_out[4] = eval_ms;
}

// [1] max |v|, [2-4] mean vx, vy, vz, [5] time of the last evaluation [ms]
double FixRotnePrager::compute_vector(int n)
{
  return vector_out[n];
}

double FixRotnePrager::memory_usage()
{
  return FixPerAtomStore::memory_usage() +
      sizeof(double) * (gx.capacity() + ga.capacity() + gf.capacity() + gv.capacity() +
                        recvbuf.capacity() + sendbuf.capacity());
}
