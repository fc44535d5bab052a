/* region chute/bed x0 z0 angle L1 LA [side in|out] [units box|lattice] ...
 *
 * The bed of study 001's chute (section 3.2) without the union of three
 * pieces LAMMPS needs for it (decks/include/chute_bed.in before): one region,
 * no sub-region calls, one contact wherever the ball is, and one wall id, so
 * that a ball's tangential history carries on over the tangent points as it
 * would over a smooth bed (the union starts a new history on each piece).
 * The curve is in chute_bed_profile.h. The bed does not depend on y. */

#include "region_chute_bed.h"

#include "error.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

static constexpr int NARGS = 7;    // ID style x0 z0 angle L1 LA

RegChuteBed::RegChuteBed(LAMMPS *lmp, int narg, char **arg) : Region(lmp, narg, arg)
{
  if (narg < NARGS)
    error->all(FLERR, "region chute/bed: expected x0 z0 angle L1 LA, got {} argument(s)", narg - 2);
  options(narg - NARGS, &arg[NARGS]);
  if (openflag) error->all(FLERR, "region chute/bed has no faces to open");
  if (xscale != zscale)
    error->all(FLERR, "region chute/bed needs equal x and z lattice spacings (or units box)");
  const double x0 = xscale * utils::numeric(FLERR, arg[2], false, lmp);
  const double z0 = zscale * utils::numeric(FLERR, arg[3], false, lmp);
  const double angle = utils::numeric(FLERR, arg[4], false, lmp);
  const double L1 = xscale * utils::numeric(FLERR, arg[5], false, lmp);
  const double LA = xscale * utils::numeric(FLERR, arg[6], false, lmp);
  if (!(angle > 0.0 && angle < 90.0))
    error->all(FLERR, "region chute/bed: angle must be between 0 and 90 degrees, got {}", angle);
  if (!(L1 >= 0.0)) error->all(FLERR, "region chute/bed: L1 must be >= 0, got {}", L1);
  if (!(LA > 0.0)) error->all(FLERR, "region chute/bed: LA must be > 0, got {}", LA);
  profile = ChuteBed::Profile(x0, z0, angle * M_PI / 180.0, L1, LA);

  bboxflag = 0;    // the bed is unbounded
  cmax = 1;        // the region above the bed is convex: one nearest point
  contact = new Contact[cmax];
  tmax = 1;
}

RegChuteBed::~RegChuteBed()
{
  delete[] contact;
}

int RegChuteBed::inside(double x, double /*y*/, double z)
{
  return profile.nearest(x, z).distance >= 0.0 ? 1 : 0;
}

void RegChuteBed::set_contact(const ChuteBed::Nearest &near, double distance, double radius)
{
  // del points from the bed point to the ball: along the normal, on the ball's side
  const double sign = near.distance >= 0.0 ? 1.0 : -1.0;
  contact[0].r = distance;
  contact[0].delx = sign * distance * near.nx;
  contact[0].dely = 0.0;
  contact[0].delz = sign * distance * near.nz;
  contact[0].radius = radius;
  contact[0].iwall = 0;
  contact[0].varflag = 0;
}

// A ball above the bed: the arc is concave seen from it, radius -2R as
// LAMMPS's own cylinder interior gives; the planes are flat (0).
int RegChuteBed::surface_interior(double *x, double cutoff)
{
  const ChuteBed::Nearest near = profile.nearest(x[0], x[2]);
  if (near.distance < 0.0 || near.distance >= cutoff) return 0;
  set_contact(near, near.distance, near.piece == ChuteBed::ARC ? -2.0 * profile.radius : 0.0);
  return 1;
}

// A ball below the bed (side out): the arc is convex seen from it (radius R).
// Neither surface function has a contact at a point match() rejects (their
// first test is inside()'s), so fix wall/gran/opt calls them without it
// (common/region_contacts.h).
int RegChuteBed::surface_exterior(double *x, double cutoff)
{
  const ChuteBed::Nearest near = profile.nearest(x[0], x[2]);
  if (near.distance >= 0.0 || -near.distance >= cutoff) return 0;
  set_contact(near, -near.distance, near.piece == ChuteBed::ARC ? profile.radius : 0.0);
  return 1;
}
