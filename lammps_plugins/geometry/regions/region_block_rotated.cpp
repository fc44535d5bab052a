/* region block/rotated xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz [repeat N dx dy dz]
 *                      [side in|out] [units ...]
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
 * within the cutoff, face k as wall k) and turned back. Angle in degrees.
 *
 * repeat N dx dy dz: N copies of the block, copy k shifted by k (dx, dy, dz)
 * in the block's own frame before the turn (a row of obstacles); the region
 * is their union, and a point is tested only against the copies within
 * reach along the shift, so a row of ten costs about one block, where
 * stock LAMMPS needs an intersect of ten exteriors that tests every one.
 * Copy k's contacts carry wall ids 6k + face (inside) or k (outside), as
 * an intersect numbers its sub-regions' walls. The copies may not overlap. */

#include "region_block_rotated.h"

#include "error.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static constexpr int NARGS = 15;    // ID style xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz

RegBlockRotated::RegBlockRotated(LAMMPS *lmp, int narg, char **arg) : Region(lmp, narg, arg)
{
  if (narg < NARGS)
    error->all(FLERR,
               "region block/rotated: expected xlo xhi ylo yhi zlo zhi angle Px Py Pz Rx Ry Rz, got {} argument(s)",
               narg - 2);
  // take `repeat N dx dy dz` out of the keywords; the rest are every region's
  ncopies = 1;
  shift[0] = shift[1] = shift[2] = 0.0;
  std::vector<char *> keywords;
  bool repeat_given = false;
  for (int iarg = NARGS; iarg < narg; iarg++) {
    if (strcmp(arg[iarg], "repeat") != 0) {
      keywords.push_back(arg[iarg]);
      continue;
    }
    if (repeat_given) error->all(FLERR, "region block/rotated: repeat given twice");
    if (iarg + 4 >= narg) error->all(FLERR, "region block/rotated: repeat needs N dx dy dz");
    repeat_given = true;
    ncopies = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    if (ncopies < 1) error->all(FLERR, "region block/rotated: repeat N must be >= 1, got {}", ncopies);
    for (int d = 0; d < 3; d++) shift[d] = utils::numeric(FLERR, arg[iarg + 2 + d], false, lmp);
    iarg += 4;
  }
  options(static_cast<int>(keywords.size()), keywords.data());
  if (openflag) error->all(FLERR, "region block/rotated does not support open faces");
  shift[0] *= xscale;
  shift[1] *= yscale;
  shift[2] *= zscale;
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

  shift_len = std::sqrt(shift[0] * shift[0] + shift[1] * shift[1] + shift[2] * shift[2]);
  inv_shift_len = shift_len > 0.0 ? 1.0 / shift_len : 0.0;
  if (ncopies > 1 && shift_len == 0.0) error->all(FLERR, "region block/rotated: repeat shift must not be zero");
  extent_lo = extent_hi = 0.0;
  for (int d = 0; d < 3; d++) {
    shift_unit[d] = shift_len > 0.0 ? shift[d] / shift_len : 0.0;
    const double span = shift_unit[d] * (hi[d] - lo[d]);
    extent_lo += std::fmin(0.0, span);
    extent_hi += std::fmax(0.0, span);
  }
  if (ncopies > 1 && !(shift_len > extent_hi - extent_lo))
    error->all(FLERR, "region block/rotated: repeat shift {} must exceed the block's extent {} along it", shift_len,
               extent_hi - extent_lo);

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

  // the box frame's bounding box of every copy's corners: points beyond it
  // (most balls, for a dam or an obstacle row) are turned away before the
  // transform
  for (int d = 0; d < 3; d++) {
    bound_lo[d] = INFINITY;
    bound_hi[d] = -INFINITY;
  }
  for (int corner = 0; corner < 16; corner++) {
    double own[3];
    const double k = (corner >> 3) ? ncopies - 1 : 0;
    for (int d = 0; d < 3; d++) own[d] = (((corner >> d) & 1) ? hi[d] : lo[d]) + k * shift[d];
    for (int d = 0; d < 3; d++) {
      double box = origin[d];
      for (int e = 0; e < 3; e++) box += rot[d][e] * (own[e] - origin[e]);
      bound_lo[d] = std::fmin(bound_lo[d], box);
      bound_hi[d] = std::fmax(bound_hi[d], box);
    }
  }
  if (interior) {
    bboxflag = 1;
    extent_xlo = bound_lo[0];
    extent_xhi = bound_hi[0];
    extent_ylo = bound_lo[1];
    extent_yhi = bound_hi[1];
    extent_zlo = bound_lo[2];
    extent_zhi = bound_hi[2];
  } else
    bboxflag = 0;

  // inside one copy: up to six faces; outside: one contact per copy in reach
  cmax = ncopies > 6 ? ncopies : 6;
  contact = new Contact[cmax];
  tmax = interior ? 3 : ncopies;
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

// Copies k = kfirst..klast are the only ones within `reach` of the point
// (own frame), from its projection on the shift; none when kfirst > klast.
void RegBlockRotated::copies_near(const double *own, double reach, int &kfirst, int &klast) const
{
  if (ncopies == 1) {
    kfirst = klast = 0;
    return;
  }
  const double t = (own[0] - lo[0]) * shift_unit[0] + (own[1] - lo[1]) * shift_unit[1] +
      (own[2] - lo[2]) * shift_unit[2];
  const double first = std::ceil((t - extent_hi - reach) * inv_shift_len);
  const double last = std::floor((t - extent_lo + reach) * inv_shift_len);
  // (clamped as doubles first: a point far away must not overflow the int)
  kfirst = static_cast<int>(std::fmax(0.0, first));
  klast = static_cast<int>(std::fmin(ncopies - 1.0, last));
}

bool RegBlockRotated::beyond_bounds(const double *x, double reach) const
{
  return x[0] < bound_lo[0] - reach || x[0] > bound_hi[0] + reach || x[1] < bound_lo[1] - reach ||
      x[1] > bound_hi[1] + reach || x[2] < bound_lo[2] - reach || x[2] > bound_hi[2] + reach;
}

// Whether copy k holds the point (own frame); c = the point in copy 0's frame.
bool RegBlockRotated::in_copy(const double *own, int k, double *c) const
{
  bool in = true;
  for (int d = 0; d < 3; d++) {
    c[d] = own[d] - k * shift[d];
    if (c[d] < lo[d] || c[d] > hi[d]) in = false;
  }
  return in;
}

// Whether a copy holds the point (own frame): inside()'s test past its bounding box
bool RegBlockRotated::in_some_copy(const double *own) const
{
  int kfirst, klast;
  copies_near(own, 0.0, kfirst, klast);
  double c[3];
  for (int k = kfirst; k <= klast; k++)
    if (in_copy(own, k, c)) return true;
  return false;
}

int RegBlockRotated::inside(double x, double y, double z)
{
  const double p[3] = {x, y, z};
  if (beyond_bounds(p, 0.0)) return 0;
  double own[3];
  to_own(p, own);
  return in_some_copy(own) ? 1 : 0;
}

// Neither surface function has a contact at a point match() rejects:
// surface_interior's first tests are inside()'s, and surface_exterior takes
// inside()'s test itself, so fix wall/gran/opt calls them without match()
// (common/region_contacts.h).

int RegBlockRotated::surface_interior(double *x, double cutoff)
{
  if (beyond_bounds(x, 0.0)) return 0;
  double own[3];
  to_own(x, own);
  int kfirst, klast;
  copies_near(own, 0.0, kfirst, klast);
  for (int k = kfirst; k <= klast; k++) {
    double c[3];
    if (!in_copy(own, k, c)) continue;
    // inside copy k (copies do not overlap): its faces within the cutoff
    int n = 0;
    for (int d = 0; d < 3; d++) {
      for (int side = 0; side < 2; side++) {
        const double delta = side == 0 ? c[d] - lo[d] : hi[d] - c[d];
        if (delta >= cutoff) continue;
        double face[3] = {own[0], own[1], own[2]};
        face[d] = (side == 0 ? lo[d] : hi[d]) + k * shift[d];
        add_rotated_contact(n++, x, face, delta, 6 * k + 2 * d + side);
      }
    }
    return n;
  }
  return 0;
}

int RegBlockRotated::surface_exterior(double *x, double cutoff)
{
  if (beyond_bounds(x, cutoff)) return 0;
  double own[3];
  to_own(x, own);
  // inside a block (its surface included), as inside() finds it: not in the exterior
  if (!beyond_bounds(x, 0.0) && in_some_copy(own)) return 0;
  int kfirst, klast;
  copies_near(own, cutoff, kfirst, klast);
  int n = 0;
  for (int k = kfirst; k <= klast; k++) {
    bool strictly_inside = true, beyond = false;
    double c[3], nearest[3];
    for (int d = 0; d < 3; d++) {
      c[d] = own[d] - k * shift[d];
      if (c[d] <= lo[d] - cutoff || c[d] >= hi[d] + cutoff) beyond = true;
      if (!(c[d] > lo[d] && c[d] < hi[d])) strictly_inside = false;
      nearest[d] = std::fmin(std::fmax(c[d], lo[d]), hi[d]);
    }
    if (strictly_inside) return 0;    // inside a block: not in the region's exterior
    if (beyond) continue;
    const double dx = c[0] - nearest[0], dy = c[1] - nearest[1], dz = c[2] - nearest[2];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r >= cutoff) continue;
    for (int d = 0; d < 3; d++) nearest[d] += k * shift[d];
    add_rotated_contact(n++, x, nearest, r, k);
  }
  return n;
}
