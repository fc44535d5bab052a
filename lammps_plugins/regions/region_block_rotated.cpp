/* region block/rotated xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz [side in|out] [units ...]
 *
 * LAMMPS's region block with `rotate` is dynamic: every call transforms the
 * point back, calling sin and cos of the angle variable, for every ball on
 * every step (study 001's dam, buildings and protection-structure matrix
 * stand tilted to the bed, decks/include/bed_block.in). This region turns the
 * block once: the rotation matrix is built at set-up (Rodrigues' formula, the
 * right-hand rule about R, as region rotate), a point is taken into the
 * block's own frame with one matrix product, the nearest surface point is
 * found there exactly as region block does (outside: the clamped point, one
 * contact, which may be an edge or a corner; inside: one contact per face
 * within the cutoff, face k as wall k) and turned back. Angle in degrees. */

#include "region_block_rotated.h"

#include "error.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

static constexpr int NARGS = 15;    // ID style xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz

RegBlockRotated::RegBlockRotated(LAMMPS *lmp, int narg, char **arg) : Region(lmp, narg, arg)
{
  if (narg < NARGS)
    error->all(FLERR,
               "region block/rotated: expected xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz, got {} argument(s)",
               narg - 2);
  options(narg - NARGS, &arg[NARGS]);
  if (openflag) error->all(FLERR, "region block/rotated does not support open faces");
  const double scale[3] = {xscale, yscale, zscale};
  for (int d = 0; d < 3; d++) {
    lo[d] = scale[d] * utils::numeric(FLERR, arg[2 + 2 * d], false, lmp);
    hi[d] = scale[d] * utils::numeric(FLERR, arg[3 + 2 * d], false, lmp);
    if (!(lo[d] <= hi[d]))
      error->all(FLERR, "region block/rotated: {}lo {} is above {}hi {}", "xyz"[d], lo[d], "xyz"[d], hi[d]);
    origin[d] = scale[d] * utils::numeric(FLERR, arg[9 + d], false, lmp);
  }
  const double angle = utils::numeric(FLERR, arg[8], false, lmp) * M_PI / 180.0;
  double u[3];
  for (int d = 0; d < 3; d++) u[d] = utils::numeric(FLERR, arg[12 + d], false, lmp);
  const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  if (norm == 0.0) error->all(FLERR, "region block/rotated: the axis R must not be zero");
  for (double &c : u) c /= norm;

  // Rodrigues: rot = cos I + sin [u]x + (1 - cos) u u^T
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  rot[0][0] = c + t * u[0] * u[0];
  rot[0][1] = t * u[0] * u[1] - s * u[2];
  rot[0][2] = t * u[0] * u[2] + s * u[1];
  rot[1][0] = t * u[1] * u[0] + s * u[2];
  rot[1][1] = c + t * u[1] * u[1];
  rot[1][2] = t * u[1] * u[2] - s * u[0];
  rot[2][0] = t * u[2] * u[0] - s * u[1];
  rot[2][1] = t * u[2] * u[1] + s * u[0];
  rot[2][2] = c + t * u[2] * u[2];

  if (interior) {
    // the box frame's bounding box of the eight corners
    bboxflag = 1;
    double blo[3] = {INFINITY, INFINITY, INFINITY}, bhi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int corner = 0; corner < 8; corner++) {
      double own[3];
      for (int d = 0; d < 3; d++) own[d] = ((corner >> d) & 1) ? hi[d] : lo[d];
      for (int d = 0; d < 3; d++) {
        double box = origin[d];
        for (int e = 0; e < 3; e++) box += rot[d][e] * (own[e] - origin[e]);
        blo[d] = std::fmin(blo[d], box);
        bhi[d] = std::fmax(bhi[d], box);
      }
    }
    extent_xlo = blo[0];
    extent_xhi = bhi[0];
    extent_ylo = blo[1];
    extent_yhi = bhi[1];
    extent_zlo = blo[2];
    extent_zhi = bhi[2];
  } else
    bboxflag = 0;

  cmax = 6;    // inside, a ball may be near all six faces
  contact = new Contact[cmax];
  tmax = interior ? 3 : 1;
}

RegBlockRotated::~RegBlockRotated()
{
  delete[] contact;
}

void RegBlockRotated::to_own(const double *x, double *own) const
{
  const double d[3] = {x[0] - origin[0], x[1] - origin[1], x[2] - origin[2]};
  for (int k = 0; k < 3; k++)
    own[k] = origin[k] + rot[0][k] * d[0] + rot[1][k] * d[1] + rot[2][k] * d[2];
}

void RegBlockRotated::add_rotated_contact(int n, const double *x, const double *own_surface, double r,
                                          int iwall)
{
  double surface[3];
  for (int k = 0; k < 3; k++) {
    surface[k] = origin[k];
    for (int e = 0; e < 3; e++) surface[k] += rot[k][e] * (own_surface[e] - origin[e]);
  }
  contact[n].r = r;
  contact[n].delx = x[0] - surface[0];
  contact[n].dely = x[1] - surface[1];
  contact[n].delz = x[2] - surface[2];
  contact[n].radius = 0.0;
  contact[n].iwall = iwall;
  contact[n].varflag = 0;
}

int RegBlockRotated::inside(double x, double y, double z)
{
  const double p[3] = {x, y, z};
  double own[3];
  to_own(p, own);
  for (int d = 0; d < 3; d++)
    if (own[d] < lo[d] || own[d] > hi[d]) return 0;
  return 1;
}

int RegBlockRotated::surface_interior(double *x, double cutoff)
{
  double own[3];
  to_own(x, own);
  for (int d = 0; d < 3; d++)
    if (own[d] < lo[d] || own[d] > hi[d]) return 0;
  int n = 0;
  for (int d = 0; d < 3; d++) {
    for (int side = 0; side < 2; side++) {
      const double delta = side == 0 ? own[d] - lo[d] : hi[d] - own[d];
      if (delta >= cutoff) continue;
      double face[3] = {own[0], own[1], own[2]};
      face[d] = side == 0 ? lo[d] : hi[d];
      add_rotated_contact(n++, x, face, delta, 2 * d + side);
    }
  }
  return n;
}

int RegBlockRotated::surface_exterior(double *x, double cutoff)
{
  double own[3];
  to_own(x, own);
  bool strictly_inside = true;
  double nearest[3];
  for (int d = 0; d < 3; d++) {
    if (own[d] <= lo[d] - cutoff || own[d] >= hi[d] + cutoff) return 0;
    if (!(own[d] > lo[d] && own[d] < hi[d])) strictly_inside = false;
    nearest[d] = std::fmin(std::fmax(own[d], lo[d]), hi[d]);
  }
  if (strictly_inside) return 0;
  const double dx = own[0] - nearest[0], dy = own[1] - nearest[1], dz = own[2] - nearest[2];
  const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (r >= cutoff) return 0;
  add_rotated_contact(0, x, nearest, r, 0);
  return 1;
}
