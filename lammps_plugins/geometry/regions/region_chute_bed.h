/* region chute/bed: the study-001 chute bed (incline, circular transition,
 * run-out) as one static, smooth region. Doc: lammps_plugins/doc/region_chute_bed.rst */

#ifndef GRANULAR_AVALANCHES_REGION_CHUTE_BED_H
#define GRANULAR_AVALANCHES_REGION_CHUTE_BED_H

#include "chute_bed_profile.h"
#include "region.h"

namespace LAMMPS_NS {

class RegChuteBed : public Region {
 public:
  RegChuteBed(class LAMMPS *, int, char **);
  ~RegChuteBed() override;

  int inside(double, double, double) override;
  int surface_interior(double *, double) override;
  int surface_exterior(double *, double) override;

 private:
  ChuteBed::Profile profile;
  void set_contact(const ChuteBed::Nearest &near, double distance, double radius);
};

}    // namespace LAMMPS_NS

#endif
