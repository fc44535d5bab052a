/* fix wall/reach (see fix_wall_reach.h and doc/fix_wall_reach.rst).
 *
 * Why leaving an atom out changes nothing: LAMMPS rebuilds the neighbour
 * lists (and so these groups) as soon as any atom has moved more than half
 * the skin since the last build, checked on every step before the forces
 * (neigh_modify every 1 delay 0 check yes, required). An atom left out was
 * more than r_i + margin from the wall at the build, with margin >= skin/2,
 * so at every force call until the next build it is still more than r_i
 * away: not in contact, and the wall fix would have computed nothing for it.
 * Its wall history, if any, is zero, as the wall fix zeroes it when the
 * contact ends and an atom in contact is within reach. Atoms on the wall's
 * far side (a region's outside: wall/gran/region skips them; a plane's far
 * side: wall/gran acts on a ball pushed up to its radius through) are kept. */

#include "fix_wall_reach.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "neighbor.h"
#include "region.h"

#include "plugin_args.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr double INF = std::numeric_limits<double>::infinity();

double bound(Error *error, const std::string &what, const char *text, double if_null)
{
  if (strcmp(text, "NULL") == 0) return if_null;
  return PluginArgs::number(error, what, text);
}
}    // namespace

// fix ID group wall/reach [margin M|skin|inf] group1 style args [group2 style args ...]
// (margin inf: every atom of the fix's group in every group, the walls as on group all)
//   style = xplane|yplane|zplane lo hi (NULL: no wall at that end) | region region-ID
FixWallReach::FixWallReach(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), margin_given(-1.0), margin(0.0), counted(false)
{
  const std::string usage = "fix ID group wall/reach [margin M|skin|inf] group1 xplane|yplane|zplane "
                            "lo hi | region region-ID [group2 ...]";
  if (!atom->radius_flag)
    error->all(FLERR, "Fix wall/reach requires per-atom radius (atom_style sphere)");
  int iarg = 3;
  if (iarg < narg && strcmp(arg[iarg], "margin") == 0) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix wall/reach: margin needs a distance, 'skin' or 'inf'");
    if (strcmp(arg[iarg + 1], "skin") != 0) {
      margin_given = PluginArgs::number(error, "Fix wall/reach: margin", arg[iarg + 1], true);
      if (margin_given < 0.0)
        error->all(FLERR, "Fix wall/reach: margin must be >= 0, got {}", arg[iarg + 1]);
    }
    iarg += 2;
  }
  while (iarg < narg) {
    Reach r;
    r.group = arg[iarg];
    if (r.group == "all") error->all(FLERR, "Fix wall/reach: group 'all' cannot be a reach group");
    for (const Reach &seen : reaches)
      if (seen.group == r.group)
        error->all(FLERR, "Fix wall/reach: group {} is given twice (one group per wall)", r.group);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix wall/reach: group {} needs a wall: {}", r.group, usage);
    const char *style = arg[iarg + 1];
    if (strcmp(style, "region") == 0) {
      if (iarg + 2 >= narg) error->all(FLERR, "Fix wall/reach: region needs a region ID");
      r.style = REGION;
      r.region_id = arg[iarg + 2];
      iarg += 3;
    } else if (strcmp(style, "xplane") == 0 || strcmp(style, "yplane") == 0 ||
               strcmp(style, "zplane") == 0) {
      if (iarg + 3 >= narg) error->all(FLERR, "Fix wall/reach: {} needs lo and hi", style);
      r.style = style[0] == 'x' ? XPLANE : (style[0] == 'y' ? YPLANE : ZPLANE);
      r.lo = bound(error, fmt::format("Fix wall/reach: {} lo", style), arg[iarg + 2], -INF);
      r.hi = bound(error, fmt::format("Fix wall/reach: {} hi", style), arg[iarg + 3], INF);
      if (!(r.lo < r.hi)) error->all(FLERR, "Fix wall/reach: {} lo must be below hi", style);
      iarg += 4;
    } else {
      error->all(FLERR, "Fix wall/reach: group {} has wall '{}', expected xplane, yplane, zplane "
                 "or region", r.group, style);
    }
    const int igroup = group->find_or_create(r.group.c_str());
    r.bit = group->bitmask[igroup];
    reaches.push_back(r);
  }
  if (reaches.empty()) error->all(FLERR, "Fix wall/reach needs at least one wall: {}", usage);

  vector_flag = 1;
  size_vector = static_cast<int>(reaches.size());
  global_freq = 1;
  extvector = 1;
  counts.assign(reaches.size(), 0.0);
}

int FixWallReach::setmask()
{
  return POST_NEIGHBOR;
}

void FixWallReach::init()
{
  if (neighbor->every != 1 || neighbor->delay != 0 || !neighbor->dist_check)
    error->all(FLERR, "Fix wall/reach requires neigh_modify every 1 delay 0 check yes (the groups "
               "hold only while no atom has moved more than half the skin since the last build)");
  margin = margin_given < 0.0 ? neighbor->skin : margin_given;
  if (margin < 0.5 * neighbor->skin)
    error->all(FLERR, "Fix wall/reach: margin {} is below half the neighbour skin ({})", margin,
               0.5 * neighbor->skin);
  for (Reach &r : reaches) {
    if (r.style != REGION) continue;
    r.region = domain->get_region_by_id(r.region_id);
    if (!r.region) error->all(FLERR, "Fix wall/reach: region {} does not exist", r.region_id);
    // (margin inf reads no geometry: any region will do)
    if (!std::isinf(margin) && (r.region->dynamic_check() || r.region->varshape))
      error->all(FLERR, "Fix wall/reach: region {} moves or changes shape; only fixed walls "
                 "can be prefiltered", r.region_id);
  }
}

void FixWallReach::setup_post_neighbor()
{
  post_neighbor();
}

void FixWallReach::post_neighbor()
{
  update_groups();
}

void FixWallReach::update_groups()
{
  for (const Reach &r : reaches) {
    if (std::isinf(margin)) {    // every atom of the fix's group is within reach
      int *mask = atom->mask;
      for (int i = 0; i < atom->nlocal; i++)
        mask[i] = (mask[i] & groupbit) ? (mask[i] | r.bit) : (mask[i] & ~r.bit);
      continue;
    }
    switch (r.style) {
      case XPLANE: update_plane<0>(r); break;
      case YPLANE: update_plane<1>(r); break;
      case ZPLANE: update_plane<2>(r); break;
      case REGION: update_region(r); break;
    }
  }
  counted = false;
}

// Within reach of a plane pair at lo and hi: closer than r_i + margin to
// either, or past one (a negative distance).
template <int AXIS>
void FixWallReach::update_plane(const Reach &r)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int bit = r.bit;
  for (int i = 0; i < nlocal; i++) {
    const double reach = radius[i] + margin;
    const bool near = (mask[i] & groupbit) && (x[i][AXIS] - r.lo < reach || r.hi - x[i][AXIS] < reach);
    mask[i] = near ? (mask[i] | bit) : (mask[i] & ~bit);
  }
}

// Within reach of a region's surface: on its far side (match false: the
// wall fix decides, as it does), or a surface point closer than r_i + margin.
void FixWallReach::update_region(const Reach &r)
{
  double **x = atom->x;
  const double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int bit = r.bit;
  Region *region = r.region;
  for (int i = 0; i < nlocal; i++) {
    bool near = false;
    if (mask[i] & groupbit)
      near = !region->match(x[i][0], x[i][1], x[i][2]) ||
          region->surface(x[i][0], x[i][1], x[i][2], radius[i] + margin) > 0;
    mask[i] = near ? (mask[i] | bit) : (mask[i] & ~bit);
  }
}

// [k] atoms in the k-th group after the last build
double FixWallReach::compute_vector(int k)
{
  if (!counted) {
    const int *mask = atom->mask;
    const int nlocal = atom->nlocal;
    std::vector<double> local(reaches.size(), 0.0);
    for (size_t k2 = 0; k2 < reaches.size(); k2++)
      for (int i = 0; i < nlocal; i++) local[k2] += (mask[i] & reaches[k2].bit) ? 1.0 : 0.0;
    MPI_Allreduce(local.data(), counts.data(), static_cast<int>(counts.size()), MPI_DOUBLE, MPI_SUM,
                  world);
    counted = true;
  }
  return counts[k];
}
