#include "pair_gran_walton_braun.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_peratom_store.h"
#include "pair_type_flags.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include "contact_kinematics.h"
#include "size_list_cutoff.h"
#include "walton_braun_args.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;

static const char HISTORY_ID[] = "WALTON_BRAUN_HISTORY";

PairGranWaltonBraun::PairGranWaltonBraun(LAMMPS *lmp) :
    Pair(lmp), k_load(0), restitution(0), k_shear(0), mu(0), max_contacts(24), history(nullptr),
    scratch(nullptr)
{
  single_enable = 0;
  no_virial_fdotr_compute = 1;    // ghosts get no force: the virial is tallied per contact
  finitecutflag = 1;
  restartinfo = 1;
}

PairGranWaltonBraun::~PairGranWaltonBraun()
{
  TypeFlags::destroy(this, memory);
  delete[] scratch;
  if (history && modify->get_fix_by_id(HISTORY_ID)) modify->delete_fix(HISTORY_ID);
}

void PairGranWaltonBraun::allocate()
{
  TypeFlags::allocate(this, memory, atom->ntypes);
}

// pair_style gran/walton-braun k_L e mu [kt k_S] [contacts N]
void PairGranWaltonBraun::settings(int narg, char **arg)
{
  if (narg < 3)
    error->all(FLERR, "Illegal pair_style gran/walton-braun command: expected k_L e mu "
                      "[kt k_S] [contacts N]");
  const std::string style = "pair_style gran/walton-braun";
  WaltonBraun::Coefficients c = WaltonBraun::read_coefficients(error, style, arg);
  max_contacts = 24;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "kt") != 0 && strcmp(arg[iarg], "contacts") != 0)
      error->all(FLERR, "{}: unknown keyword {} (use kt or contacts)", style, arg[iarg]);
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword {} needs a value", style, arg[iarg]);
    if (strcmp(arg[iarg], "kt") == 0)
      c.k_shear = PluginArgs::number(error, style + ": kt", arg[iarg + 1]);
    else
      max_contacts = static_cast<int>(PluginArgs::integer(error, style + ": contacts", arg[iarg + 1]));
  }
  law = WaltonBraun::checked_params(error, style, c);
  if (max_contacts < 1 || max_contacts > 1000)
    error->all(FLERR, "{}: contacts must be in 1..1000, got {}", style, max_contacts);
  k_load = c.k_load;
  restitution = c.restitution;
  k_shear = c.k_shear;
  mu = c.mu;
}

void PairGranWaltonBraun::coeff(int narg, char **arg)
{
  if (!allocated) allocate();
  TypeFlags::set(this, error, atom->ntypes, narg, arg, "gran/walton-braun");
}

void PairGranWaltonBraun::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair gran/walton-braun requires atom style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR, "Pair gran/walton-braun requires ghost atoms store velocity "
                      "(comm_modify vel yes)");
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_SIZE);

  int width = 1 + RECORD * max_contacts;
  Fix *fix = modify->get_fix_by_id(HISTORY_ID);
  if (fix && static_cast<FixPerAtomStore *>(fix)->width != width) {
    modify->delete_fix(HISTORY_ID);
    fix = nullptr;
  }
  if (!fix) fix = modify->add_fix(fmt::format("{} all walton-braun/history {}", HISTORY_ID, width));
  history = static_cast<FixPerAtomStore *>(fix);
  delete[] scratch;
  scratch = new double[width];
}

double PairGranWaltonBraun::init_one(int i, int j)
{
  return twice_the_largest_radius(atom, world);
}

void PairGranWaltonBraun::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega,
         **torque = atom->torque;
  double *radius = atom->radius;
  tagint *tag = atom->tag;
  double dt = update->dt;
  double **store = history->store;
  // the setup force call re-evaluates the step the history already holds
  // (after a restart, or between runs): it must not slip the springs again
  const bool advance = !update->setupflag;

  int inum = list->inum;
  int *ilist = list->ilist, *numneigh = list->numneigh, **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    int i = ilist[ii];
    double *old = store[i];
    int nold = static_cast<int>(old[0]);
    int nnew = 0;
    int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      int j = jlist[jj] & NEIGHMASK;
      double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum || rsq == 0.0) continue;
      if (nnew == max_contacts)
        error->one(FLERR, "Pair gran/walton-braun: atom {} has more than {} contacts; raise "
                          "pair_style ... contacts N", tag[i], max_contacts);

      double r = std::sqrt(rsq);
      double n[3] = {del[0] / r, del[1] / r, del[2] / r};
      double delta = radsum - r;

      // this contact's record, or a new one
      double *rec = scratch + 1 + RECORD * nnew;
      rec[TAG] = static_cast<double>(tag[j]);
      rec[DMAX] = 0.0;
      rec[XI] = rec[XI + 1] = rec[XI + 2] = 0.0;
      for (int m = 0; m < nold; m++) {
        const double *o = old + 1 + RECORD * m;
        if (static_cast<tagint>(o[TAG]) == tag[j]) {
          std::memcpy(rec, o, sizeof(double) * RECORD);
          break;
        }
      }
      nnew++;

      double v_rel[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
      double w_sum[3] = {radius[i] * omega[i][0] + radius[j] * omega[j][0],
                         radius[i] * omega[i][1] + radius[j] * omega[j][1],
                         radius[i] * omega[i][2] + radius[j] * omega[j][2]};
      double u[3], ft[3];
      Contact::contact_point_velocity(v_rel, w_sum, n, u);
      double fn = WaltonBraun::contact_step(law, delta, n, u, dt, advance, rec[DMAX], rec + XI, ft);

      double fx = fn * n[0] + ft[0], fy = fn * n[1] + ft[1], fz = fn * n[2] + ft[2];
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      // torque on i about its centre from F_t at -r_i n
      torque[i][0] -= radius[i] * (n[1] * ft[2] - n[2] * ft[1]);
      torque[i][1] -= radius[i] * (n[2] * ft[0] - n[0] * ft[2]);
      torque[i][2] -= radius[i] * (n[0] * ft[1] - n[1] * ft[0]);
      if (vflag_global) {    // each contact is met twice, once from each side
        virial[0] += 0.5 * del[0] * fx;
        virial[1] += 0.5 * del[1] * fy;
        virial[2] += 0.5 * del[2] * fz;
        virial[3] += 0.5 * del[0] * fy;
        virial[4] += 0.5 * del[0] * fz;
        virial[5] += 0.5 * del[1] * fz;
      }
    }
    scratch[0] = nnew;
    std::memcpy(old, scratch, sizeof(double) * (1 + RECORD * nnew));
  }
}

void PairGranWaltonBraun::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  TypeFlags::write(this, atom->ntypes, fp);
}

void PairGranWaltonBraun::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  TypeFlags::read(this, error, atom->ntypes, comm->me, world, fp);
}

void PairGranWaltonBraun::write_restart_settings(FILE *fp)
{
  double values[4] = {k_load, restitution, k_shear, mu};
  fwrite(values, sizeof(double), 4, fp);
  fwrite(&max_contacts, sizeof(int), 1, fp);
}

void PairGranWaltonBraun::read_restart_settings(FILE *fp)
{
  double values[4];
  if (comm->me == 0) {
    utils::sfread(FLERR, values, sizeof(double), 4, fp, nullptr, error);
    utils::sfread(FLERR, &max_contacts, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(values, 4, MPI_DOUBLE, 0, world);
  MPI_Bcast(&max_contacts, 1, MPI_INT, 0, world);
  k_load = values[0];
  restitution = values[1];
  k_shear = values[2];
  mu = values[3];
  law = WaltonBraun::make_params(k_load, restitution, k_shear, mu);
}

double PairGranWaltonBraun::memory_usage()
{
  return Pair::memory_usage() + sizeof(double) * (1 + RECORD * max_contacts);
}
