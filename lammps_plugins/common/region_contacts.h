/* A ball's contacts with a fixed region's wall, found as fix wall/gran/region
 * finds them (FixWallGranRegion::post_force: Region::match, then
 * Region::surface), in one virtual call where the region's style promises
 * that its surface_interior (side in) or surface_exterior (side out) has no
 * contact at a point that match() rejects. match()'s inside() test is then
 * the same work done twice (the chute bed's nearest point, twice for every
 * ball on every step): the chute's Modify 13.0 -> 12.2 s, small, serial, the
 * whole flow (doc/fix_wall_gran_opt.rst).
 *
 * region chute/bed and region block/rotated keep the promise (their
 * surface_* functions begin with their inside() test, to the bit). LAMMPS's
 * intersect does not (a face of one sub-region can lie within the cutoff of
 * a point outside another sub-region), nor is it known for other styles, so
 * every other style, and every dynamic or open region, keeps match(). */

#ifndef GRANULAR_AVALANCHES_REGION_CONTACTS_H
#define GRANULAR_AVALANCHES_REGION_CONTACTS_H

#include "region.h"

#include <cstring>

namespace LAMMPS_NS {

class RegionContacts {
 public:
  void bind(Region *r)
  {
    region = r;
    sided = !r->dynamic && !r->varshape && !r->openflag &&
        (strcmp(r->style, "chute/bed") == 0 || strcmp(r->style, "block/rotated") == 0);
  }

  // the number of contacts, in region->contact[], of a ball at x with the cutoff
  int find(const double *x, double cutoff) const
  {
    if (!sided) {
      if (!region->match(x[0], x[1], x[2])) return 0;
      return region->surface(x[0], x[1], x[2], cutoff);
    }
    double at[3] = {x[0], x[1], x[2]};    // (surface_* take a writable point, as Region::surface gives)
    return region->interior ? region->surface_interior(at, cutoff) : region->surface_exterior(at, cutoff);
  }

 private:
  Region *region = nullptr;
  bool sided = false;
};

}    // namespace LAMMPS_NS

#endif
