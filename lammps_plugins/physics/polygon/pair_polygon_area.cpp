#include "pair_polygon_area.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peratom_store.h"
#include "pair_type_flags.h"
#include "fix_polygon_shape.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "plugin_args.h"
#include "size_list_cutoff.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace PolygonContact;

static const char HISTORY_ID[] = "POLYGON_AREA_HISTORY";
// precedes the clip order in a restart file ("POLY" in ASCII)
static constexpr int CLIP_MARKER = 0x504F4C59;

PairPolygonArea::PairPolygonArea(LAMMPS *lmp) :
    Pair(lmp), law{0.0, 0.0, 0.0, 1.0 / 3.0}, max_contacts(48), wallbit(0), history(nullptr), shape(nullptr),
    scratch(nullptr), placed(nullptr), placed_call(nullptr), nplaced(0), call(0)
{
  single_enable = 0;
  no_virial_fdotr_compute = 1;    // ghosts get no force: the virial is tallied per contact
  finitecutflag = 1;
  restartinfo = 1;
}

PairPolygonArea::~PairPolygonArea()
{
  TypeFlags::destroy(this, memory);
  delete[] scratch;
  delete[] placed;
  delete[] placed_call;
  if (history && modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
}

void PairPolygonArea::allocate()
{
  TypeFlags::allocate(this, memory, atom->ntypes);
}

// pair_style polygon/area Y gamma mu [kt_ratio R] [contacts N] [walls GROUP] [clip ordered|facing]
void PairPolygonArea::settings(int narg, char **arg)
{
  const std::string style = "pair_style polygon/area";
  if (narg < 3 || narg % 2 == 0)
    error->all(FLERR, "Illegal {} command: expected Y gamma mu [kt_ratio R] [contacts N] [walls GROUP] [clip ordered|facing]",
               style);
  law.youngs = PluginArgs::positive(error, style + ": Y", arg[0]);
  law.gamma = PluginArgs::number(error, style + ": gamma", arg[1]);
  law.mu = PluginArgs::number(error, style + ": mu", arg[2]);
  if (law.gamma < 0.0) error->all(FLERR, "{}: gamma must be >= 0, got {}", style, arg[1]);
  if (law.mu < 0.0) error->all(FLERR, "{}: mu must be >= 0, got {}", style, arg[2]);
  law.kt_ratio = 1.0 / 3.0;
  law.clip = ClipOrder::ordered;
  max_contacts = 48;
  walls.clear();
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "walls") == 0)
      walls = arg[iarg + 1];
    else if (strcmp(arg[iarg], "kt_ratio") == 0)
      law.kt_ratio = PluginArgs::number(error, style + ": kt_ratio", arg[iarg + 1]);
    else if (strcmp(arg[iarg], "contacts") == 0)
      max_contacts = static_cast<int>(PluginArgs::integer(error, style + ": contacts", arg[iarg + 1]));
    else if (strcmp(arg[iarg], "clip") == 0) {
      if (strcmp(arg[iarg + 1], "ordered") == 0)
        law.clip = ClipOrder::ordered;
      else if (strcmp(arg[iarg + 1], "facing") == 0)
        law.clip = ClipOrder::facing;
      else
        error->all(FLERR, "{}: clip must be ordered or facing, got {}", style, arg[iarg + 1]);
    } else
      error->all(FLERR, "{}: unknown keyword {} (use kt_ratio, contacts, walls or clip)", style, arg[iarg]);
  }
  if (law.kt_ratio < 0.0) error->all(FLERR, "{}: kt_ratio must be >= 0, got {}", style, law.kt_ratio);
  if (max_contacts < 1 || max_contacts > 1000)
    error->all(FLERR, "{}: contacts must be in 1..1000, got {}", style, max_contacts);
}

void PairPolygonArea::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  TypeFlags::set(this, error, atom->ntypes, narg, arg, "polygon/area");
}

void PairPolygonArea::init_style()
{
  if (domain->dimension != 2) error->all(FLERR, "Pair polygon/area needs a 2-d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair polygon/area requires atom style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair polygon/area requires ghost atoms store velocity (comm_modify vel yes)");
  shape = FixPolygonShape::find(modify, error, "Pair polygon/area");
  wallbit = 0;
  if (!walls.empty()) {
    const int g = group->find(walls);
    if (g < 0) error->all(FLERR, "Pair polygon/area: no group {} for walls", walls);
    wallbit = group->bitmask[g];
  }
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_SIZE);

  const int width = 1 + RECORD * max_contacts;
  Fix *fix = modify->get_fix_by_id(HISTORY_ID);
  if (fix && static_cast<FixPerAtomStore *>(fix)->width != width) {
    modify->delete_fix(HISTORY_ID);
    fix = nullptr;
  }
  if (!fix) fix = modify->add_fix(fmt::format("{} all polygon/area/history {}", HISTORY_ID, width));
  history = static_cast<FixPerAtomStore *>(fix);
  delete[] scratch;
  scratch = new double[width];
}

double PairPolygonArea::init_one(int, int)
{
  return twice_the_largest_radius(atom, world);
}

const PreparedPolygon *PairPolygonArea::parts_of(int i)
{
  PreparedPolygon *own = placed + FixPolygonShape::MAX_PARTS * i;
  if (placed_call[i] == call) return own;
  placed_call[i] = call;
  for (int k = 0; k < shape->parts(i); k++) {
    shape->world_part(i, k, own[k].outline);
    prepare(own[k]);
  }
  return own;
}

void PairPolygonArea::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  shape->forward_theta();

  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  double *radius = atom->radius, *rmass = atom->rmass;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  double **store = history->store;
  // the setup force call re-evaluates the step the history already holds
  // (after a restart, or between runs): it must not slip the springs again
  const double dt = update->setupflag ? 0.0 : update->dt;

  const int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;
  const int nall = atom->nlocal + atom->nghost;
  if (nall > nplaced) {
    delete[] placed;
    delete[] placed_call;
    nplaced = nall + nall / 4 + 16;
    placed = new PreparedPolygon[static_cast<size_t>(FixPolygonShape::MAX_PARTS) * nplaced];
    placed_call = new int[nplaced];
    for (int k = 0; k < nplaced; k++) placed_call[k] = -1;
    call = 0;
  }
  call = call == 0x7fffffff ? 0 : call + 1;
  if (call == 0)
    for (int k = 0; k < nplaced; k++) placed_call[k] = -1;

  const int nlocal = atom->nlocal;
  handed.clear();
  inbox.assign(nlocal, -1);
  done.assign(nlocal, 0);

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    done[i] = 1;
    double *old = store[i];
    const int nold = static_cast<int>(old[0]);
    int nnew = 0;
    const int nown = shape->parts(i);
    const PreparedPolygon *own = parts_of(i);
    const Body bi{{x[i][0], x[i][1]}, {v[i][0], v[i][1]}, omega[i][2]};
    const bool wall_i = mask[i] & wallbit;
    int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool wall_j = mask[j] & wallbit;
      if (wall_i && wall_j) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1];
      const double radsum = radius[i] + radius[j];
      if (dx * dx + dy * dy >= radsum * radsum) continue;
      const int nother = shape->parts(j);
      const PreparedPolygon *other = parts_of(j);
      const Body bj{{x[j][0], x[j][1]}, {v[j][0], v[j][1]}, omega[j][2]};
      // a wall is a body of infinite mass: the contact's reduced mass is the particle's
      const double m_reduced = wall_i ? rmass[j] : wall_j ? rmass[i] : rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
      const bool i_first = tag[i] < tag[j];
      for (int a = 0; a < nown; a++)
        for (int b = 0; b < nother; b++) {
          // parts whose circles about their corners' mean do not meet cannot touch
          const Vec2 gap = own[a].centre - other[b].centre;
          const double reach = own[a].reach + other[b].reach;
          if (dot(gap, gap) >= reach * reach) continue;
          double xi = 0.0;
          for (int m = 0; m < nold; m++) {
            const double *o = old + 1 + RECORD * m;
            if (static_cast<tagint>(o[TAG]) == tag[j] && o[OWN_PART] == a && o[PARTNER_PART] == b) {
              xi = o[XI];
              break;
            }
          }
          // the same arithmetic from both sides: the particle of the smaller ID is "1"
          const Handed *given = nullptr;
          if (j < nlocal && done[j])
            for (int h = inbox[i]; h >= 0; h = handed[h].next)
              if (handed[h].from == j && handed[h].own_part == a && handed[h].from_part == b) {
                if (handed[h].xi_in == xi) given = &handed[h];
                break;
              }
          const double xi_in = xi;
          ContactForce c;
          if (given) {
            c = given->c;
            xi = given->xi_out;
          } else {
            c = i_first ? contact(law, own[a], other[b], bi, bj, m_reduced, dt, xi)
                        : contact(law, other[b], own[a], bj, bi, m_reduced, dt, xi);
            if (j < nlocal && !done[j]) {
              handed.push_back({i, b, a, inbox[j], xi_in, xi, c});
              inbox[j] = static_cast<int>(handed.size()) - 1;
            }
          }
          if (!c.touching) continue;
          if (nnew == max_contacts)
            error->one(FLERR, "Pair polygon/area: atom {} has more than {} part contacts; raise "
                              "pair_style ... contacts N", tag[i], max_contacts);
          double *rec = scratch + 1 + RECORD * nnew++;
          rec[TAG] = static_cast<double>(tag[j]);
          rec[OWN_PART] = a;
          rec[PARTNER_PART] = b;
          rec[XI] = xi;
          // c.force acts on "2"
          const double sign = i_first ? -1.0 : 1.0;
          const double fx = sign * c.force.x, fy = sign * c.force.y;
          f[i][0] += fx;
          f[i][1] += fy;
          torque[i][2] += i_first ? c.torque1 : c.torque2;
          if (vflag_global) {    // each contact is met twice, once from each side
            virial[0] += 0.5 * dx * fx;
            virial[1] += 0.5 * dy * fy;
            virial[3] += 0.5 * dx * fy;
          }
        }
    }
    scratch[0] = nnew;
    std::memcpy(old, scratch, sizeof(double) * (1 + RECORD * nnew));
  }
}

void PairPolygonArea::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  TypeFlags::write(this, atom->ntypes, fp);
}

void PairPolygonArea::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  TypeFlags::read(this, error, atom->ntypes, comm->me, world, fp);
}

void PairPolygonArea::write_restart_settings(FILE *fp)
{
  double values[4] = {law.youngs, law.gamma, law.mu, law.kt_ratio};
  fwrite(values, sizeof(double), 4, fp);
  fwrite(&max_contacts, sizeof(int), 1, fp);
  int n = static_cast<int>(walls.size());
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(walls.data(), sizeof(char), n, fp);
  const int marker = CLIP_MARKER, facing = law.clip == ClipOrder::facing;
  fwrite(&marker, sizeof(int), 1, fp);
  fwrite(&facing, sizeof(int), 1, fp);
}

void PairPolygonArea::read_restart_settings(FILE *fp)
{
  double values[4];
  if (comm->me == 0) {
    utils::sfread(FLERR, values, sizeof(double), 4, fp, nullptr, error);
    utils::sfread(FLERR, &max_contacts, sizeof(int), 1, fp, nullptr, error);
  }
  int n = 0;
  if (comm->me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(values, 4, MPI_DOUBLE, 0, world);
  MPI_Bcast(&max_contacts, 1, MPI_INT, 0, world);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  walls.assign(n, ' ');
  if (comm->me == 0 && n) utils::sfread(FLERR, walls.data(), sizeof(char), n, fp, nullptr, error);
  MPI_Bcast(walls.data(), n, MPI_CHAR, 0, world);
  // the clip order follows a marker; a file written before the order existed
  // has the type flags there instead, and was clipped from edge 0
  int facing = 0;
  if (comm->me == 0) {
    int marker = 0;
    utils::sfread(FLERR, &marker, sizeof(int), 1, fp, nullptr, error);
    if (marker == CLIP_MARKER)
      utils::sfread(FLERR, &facing, sizeof(int), 1, fp, nullptr, error);
    else if (fseek(fp, -static_cast<long>(sizeof(int)), SEEK_CUR) != 0)
      error->one(FLERR, "Pair polygon/area: cannot step back in the restart file: {}", utils::getsyserror());
  }
  MPI_Bcast(&facing, 1, MPI_INT, 0, world);
  law = {values[0], values[1], values[2], values[3], facing ? ClipOrder::facing : ClipOrder::ordered};
}

double PairPolygonArea::memory_usage()
{
  return Pair::memory_usage() + sizeof(double) * (1 + RECORD * max_contacts);
}
