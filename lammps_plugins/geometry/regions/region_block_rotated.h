/* region block/rotated: a block turned once, at set-up, about an axis; the
 * static counterpart of `region block ... rotate v_theta ...`.
 * Doc: lammps_plugins/doc/region_block_rotated.rst */

#ifndef GRANULAR_AVALANCHES_REGION_BLOCK_ROTATED_H
#define GRANULAR_AVALANCHES_REGION_BLOCK_ROTATED_H

#include "region.h"

namespace LAMMPS_NS {

class RegBlockRotated : public Region {
 public:
  RegBlockRotated(class LAMMPS *, int, char **);
  ~RegBlockRotated() override;

  int inside(double, double, double) override;
  int surface_interior(double *, double) override;
  int surface_exterior(double *, double) override;

 private:
  double lo[3], hi[3];    // the block (copy 0) in its own frame
  double origin[3];       // a point on the rotation axis
  double rot[3][3];       // own frame -> box frame: x_box = origin + rot (x_own - origin)
  int ncopies;            // repeat N: copies k = 0..N-1 shifted by k * shift (own frame)
  double shift[3], shift_len, inv_shift_len, shift_unit[3];
  double extent_lo, extent_hi;    // copy 0 along shift_unit, from lo
  double bound_lo[3], bound_hi[3];    // box-frame bounding box of all copies

  bool beyond_bounds(const double *x, double reach) const;
  bool in_copy(const double *own, int k, double *c) const;
  bool in_some_copy(const double *own) const;

  void to_own(const double *x, double *own) const;
  void copies_near(const double *own, double reach, int &kfirst, int &klast) const;
  void add_rotated_contact(int n, const double *x, const double *own_surface, double r, int iwall);
};

}    // namespace LAMMPS_NS

#endif
