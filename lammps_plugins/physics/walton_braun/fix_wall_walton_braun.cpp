#include "fix_wall_walton_braun.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include "contact_kinematics.h"
#include "walton_braun_args.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace FixConst;
static constexpr double MY_PI = 3.14159265358979323846;

// fix ID group wall/walton-braun k_L e mu [kt k_S] piece [piece ...]
//   piece = plane px py pz nx ny nz
//         | halfplane px py pz nx ny nz tx ty tz [edge]
//         | arc cx cy R from to          (2-d; angles in degrees)
//   each optionally followed by: move vx vy vz
int FixWallWaltonBraun::count_planes(int narg, char **arg)
{
  int n = 0;
  for (int i = 3; i < narg; i++)
    if (strcmp(arg[i], "plane") == 0 || strcmp(arg[i], "halfplane") == 0 || strcmp(arg[i], "arc") == 0) n++;
  return n > 0 ? n : 1;    // width must be >= 1; a missing piece is reported below
}

static StoreLayout wall_layout(int narg, char **arg)
{
  StoreLayout layout;
  layout.width = FixWallWaltonBraun::RECORD * FixWallWaltonBraun::count_planes(narg, arg);
  layout.restart_columns = StoreLayout::all_columns(layout.width);
  return layout;
}

static double unit(double *v)
{
  double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (len > 0)
    for (int k = 0; k < 3; k++) v[k] /= len;
  return len;
}

FixWallWaltonBraun::FixWallWaltonBraun(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, wall_layout(narg, arg)), force_reduced(false)
{
  const std::string style = "fix wall/walton-braun";
  if (narg < 6)
    error->all(FLERR, "Illegal fix wall/walton-braun command: expected k_L e mu [kt k_S] "
                      "plane|halfplane|arc ... [piece ...]");
  WaltonBraun::Coefficients c = WaltonBraun::read_coefficients(error, style, arg + 3);
  auto number = [&](const std::string &what, int i) {
    return PluginArgs::number(error, fmt::format("{}: {}", style, what), arg[i]);
  };
  auto need = [&](int iarg, int count, const char *usage) {
    if (iarg + count >= narg) error->all(FLERR, "{}: {}", style, usage);
  };
  int iarg = 6;
  while (iarg < narg) {
    const int index = static_cast<int>(planes.size()) + 1;
    if (strcmp(arg[iarg], "kt") == 0) {
      need(iarg, 1, "kt needs a value");
      c.k_shear = number("kt", iarg + 1);
      iarg += 2;
    } else if (strcmp(arg[iarg], "plane") == 0 || strcmp(arg[iarg], "halfplane") == 0) {
      const bool half = strcmp(arg[iarg], "halfplane") == 0;
      need(iarg, half ? 9 : 6, half ? "halfplane needs px py pz nx ny nz tx ty tz" : "plane needs px py pz nx ny nz");
      Piece p;
      p.kind = half ? HALFPLANE : PLANE;
      const char *names[9] = {"px", "py", "pz", "nx", "ny", "nz", "tx", "ty", "tz"};
      for (int k = 0; k < 3; k++) {
        p.point[k] = number(fmt::format("{} {}", arg[iarg], names[k]), iarg + 1 + k);
        p.normal[k] = number(fmt::format("{} {}", arg[iarg], names[3 + k]), iarg + 4 + k);
        if (half) p.tangent[k] = number(fmt::format("{} {}", arg[iarg], names[6 + k]), iarg + 7 + k);
      }
      if (!(unit(p.normal) > 0)) error->all(FLERR, "{}: {} {} has a zero normal", style, arg[iarg], index);
      iarg += half ? 10 : 7;
      if (half) {
        // the face's direction from its edge, made normal to the plane
        double tn = p.tangent[0] * p.normal[0] + p.tangent[1] * p.normal[1] + p.tangent[2] * p.normal[2];
        for (int k = 0; k < 3; k++) p.tangent[k] -= tn * p.normal[k];
        if (!(unit(p.tangent) > 1e-12))
          error->all(FLERR, "{}: halfplane {} needs a direction t not along its normal", style, index);
        p.edge_line[0] = p.normal[1] * p.tangent[2] - p.normal[2] * p.tangent[1];
        p.edge_line[1] = p.normal[2] * p.tangent[0] - p.normal[0] * p.tangent[2];
        p.edge_line[2] = p.normal[0] * p.tangent[1] - p.normal[1] * p.tangent[0];
        if (iarg < narg && strcmp(arg[iarg], "edge") == 0) {
          p.edge = true;
          iarg++;
        }
      }
      planes.push_back(p);
    } else if (strcmp(arg[iarg], "arc") == 0) {
      need(iarg, 5, "arc needs cx cy R from to");
      if (domain->dimension != 2) error->all(FLERR, "{}: arc {} needs a 2-d simulation", style, index);
      Piece p;
      p.kind = ARC;
      p.point[0] = number("arc cx", iarg + 1);
      p.point[1] = number("arc cy", iarg + 2);
      p.radius = number("arc R", iarg + 3);
      p.from = number("arc from", iarg + 4) * MY_PI / 180.0;
      p.to = number("arc to", iarg + 5) * MY_PI / 180.0;
      if (!(p.radius > 0)) error->all(FLERR, "{}: arc {} needs R > 0", style, index);
      if (!(p.to > p.from && p.to - p.from <= 2 * MY_PI))
        error->all(FLERR, "{}: arc {} needs from < to <= from + 360 (degrees)", style, index);
      planes.push_back(p);
      iarg += 6;
    } else if (strcmp(arg[iarg], "move") == 0) {
      need(iarg, 3, "move needs vx vy vz");
      if (planes.empty()) error->all(FLERR, "{}: move must follow the piece it moves", style);
      for (int k = 0; k < 3; k++) planes.back().velocity[k] = number(fmt::format("move v{}", "xyz"[k]), iarg + 1 + k);
      iarg += 4;
    } else {
      error->all(FLERR, "{}: unknown keyword {} (use kt, plane, halfplane, arc or move)", style, arg[iarg]);
    }
  }
  if (planes.empty()) error->all(FLERR, "{}: give at least one plane, halfplane or arc", style);
  law = WaltonBraun::checked_params(error, style, c);

  vector_flag = 1;
  size_vector = 3 * static_cast<int>(planes.size());
  global_freq = 1;
  extvector = 1;
  local_force.assign(size_vector, 0.0);
  total_force.assign(size_vector, 0.0);
  allocate();
}

// Whether the ball centred at x (at `time`) is on the piece's side where the piece has a surface,
// and if so its centre's distance d from that surface and the unit normal n from the surface to
// the centre. A plane: everywhere. A half-plane: where the centre's foot lies on its face, else
// (with `edge`) the edge line is the nearest point of the plate. An arc: where the centre lies in
// the arc's sector, touching it from inside (d = R - |x - c|, n towards the arc's centre).
bool FixWallWaltonBraun::touch(const Piece &p, const double *x, double time, double &d, double *n) const
{
  double r[3];
  for (int k = 0; k < 3; k++) r[k] = x[k] - (p.point[k] + p.velocity[k] * time);
  if (p.kind == ARC) {
    const double rho = std::sqrt(r[0] * r[0] + r[1] * r[1]);
    if (!(rho > 0)) return false;
    double angle = std::atan2(r[1], r[0]);
    while (angle < p.from) angle += 2 * MY_PI;
    while (angle >= p.from + 2 * MY_PI) angle -= 2 * MY_PI;
    // (open at both ends: where an arc meets a half-plane tangentially, the half-plane's face holds
    // the boundary, so a ball there touches one piece)
    if (angle <= p.from || angle >= p.to) return false;
    d = p.radius - rho;
    n[0] = -r[0] / rho;
    n[1] = -r[1] / rho;
    n[2] = 0.0;
    return true;
  }
  if (p.kind == HALFPLANE && r[0] * p.tangent[0] + r[1] * p.tangent[1] + r[2] * p.tangent[2] < 0.0) {
    if (!p.edge) return false;
    const double along = r[0] * p.edge_line[0] + r[1] * p.edge_line[1] + r[2] * p.edge_line[2];
    for (int k = 0; k < 3; k++) n[k] = r[k] - along * p.edge_line[k];
    d = unit(n);
    return d > 0;
  }
  d = r[0] * p.normal[0] + r[1] * p.normal[1] + r[2] * p.normal[2];
  for (int k = 0; k < 3; k++) n[k] = p.normal[k];
  return true;
}

int FixWallWaltonBraun::setmask()
{
  return POST_FORCE;
}

void FixWallWaltonBraun::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix wall/walton-braun requires atom style sphere");
}

void FixWallWaltonBraun::setup(int vflag)
{
  post_force(vflag);
}

void FixWallWaltonBraun::post_force(int)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **omega = atom->omega,
         **torque = atom->torque;
  double *radius = atom->radius;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  double dt = update->dt;
  // the time of this force evaluation (moving pieces: point + velocity x time)
  const double time = update->atime + static_cast<double>(update->ntimestep - update->atimestep) * dt;
  std::fill(local_force.begin(), local_force.end(), 0.0);
  force_reduced = false;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (std::size_t p = 0; p < planes.size(); p++) {
      double *rec = store[i] + RECORD * p;
      const Piece &piece = planes[p];
      double n[3], d;
      if (!touch(piece, x[i], time, d, n) || d >= radius[i] || d <= 0.0) {
        // no contact (or the centre went through)
        rec[DMAX] = rec[XI] = rec[XI + 1] = rec[XI + 2] = 0.0;
        continue;
      }
      // the contact point's velocity relative to the wall's (zero for a resting one)
      double w[3] = {radius[i] * omega[i][0], radius[i] * omega[i][1], radius[i] * omega[i][2]};
      double v_rel[3] = {v[i][0] - piece.velocity[0], v[i][1] - piece.velocity[1], v[i][2] - piece.velocity[2]};
      double u[3], ft[3];
      Contact::contact_point_velocity(v_rel, w, n, u);
      // setup re-evaluates the step the history holds
      double fn = WaltonBraun::contact_step(law, radius[i] - d, n, u, dt, !update->setupflag, rec[DMAX],
                                            rec + XI, ft);
      double force[3] = {fn * n[0] + ft[0], fn * n[1] + ft[1], fn * n[2] + ft[2]};
      for (int k = 0; k < 3; k++) {
        f[i][k] += force[k];
        local_force[3 * p + k] -= force[k];
      }
      torque[i][0] -= radius[i] * (n[1] * ft[2] - n[2] * ft[1]);
      torque[i][1] -= radius[i] * (n[2] * ft[0] - n[0] * ft[2]);
      torque[i][2] -= radius[i] * (n[0] * ft[1] - n[1] * ft[0]);
    }
  }
}

double FixWallWaltonBraun::compute_vector(int n)
{
  if (!force_reduced) {
    MPI_Allreduce(local_force.data(), total_force.data(), size_vector, MPI_DOUBLE, MPI_SUM, world);
    force_reduced = true;
  }
  return total_force[n];
}
