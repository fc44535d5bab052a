/* fix polygon/shape: the outline of each particle of study 002's polygonal
 * DEM (seeds/002_*.txt, section 2.1), carried with its atom. See
 * doc/pair_polygon_area.rst.
 *
 * One atom is one particle: a convex polygon, or a rigid cluster of up to
 * MAX_PARTS convex polygons (the non-convex set). The atom sits at the
 * particle's centre of mass; its row holds the orientation theta (turned by
 * fix nve/polygon), the moment of inertia about the centre of mass, and each
 * part's corners in the body frame (relative to the centre of mass, at
 * theta = 0). A particle is rigid, so a cluster needs no fix rigid: its
 * parts turn with the one angle of its atom.
 *
 * The row is the fix's per-atom output (f_ID[1] theta, f_ID[2] inertia,
 * ...), and travels with the atom (exchanges, sorting, restart files) and to
 * the ghost atoms when borders are built; theta alone is sent to the ghosts
 * on every step (forward_theta()).
 *
 *   fix ID group polygon/shape FILE density RHO
 *
 * FILE, one particle per line ('#' starts a comment):
 *   atom-ID  nparts  nv x1 y1 ... x_nv y_nv  [nv x1 y1 ...]  [theta T]
 * each part counter-clockwise and convex, 3..MAX_CORNERS corners, in the
 * body frame, and the particle's angle T (default 0). The fix sets each atom's mass rho * area, its radius (the
 * largest distance of a corner from the centre of mass: the neighbour
 * lists' contact range) and its moment of inertia rho * J. It refuses a
 * part that is not convex or is clockwise, and a particle whose area
 * centroid is not at 0 (the atom must be the centre of mass). Every atom of
 * the group must have a line, and every line an atom. */

#ifndef GRANULAR_AVALANCHES_FIX_POLYGON_SHAPE_H
#define GRANULAR_AVALANCHES_FIX_POLYGON_SHAPE_H

#include "fix_peratom_store.h"
#include "polygon_overlap.h"

#include <string>

namespace LAMMPS_NS {

class FixPolygonShape : public FixPerAtomStore {
 public:
  static constexpr int MAX_PARTS = 3;
  static constexpr int MAX_CORNERS = PolygonContact::MAX_VERTICES;
  // the row: theta, inertia, nparts, each part's corner count, then each part's corners
  enum { THETA, INERTIA, NPARTS, NCORNERS, CORNERS = NCORNERS + MAX_PARTS };
  static constexpr int WIDTH = CORNERS + MAX_PARTS * MAX_CORNERS * 2;

  FixPolygonShape(class LAMMPS *, int, char **);
  ~FixPolygonShape() override;
  int setmask() override { return 0; }
  void init() override;

  int pack_border(int, int *, double *) override;
  int unpack_border(int, int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // the one fix polygon/shape of the run; an error naming `who` otherwise
  static FixPolygonShape *find(class Modify *, class Error *, const char *who);
  // theta of the owned atoms to their ghosts
  void forward_theta();
  // part k of atom i in the world frame: turned by theta, moved to x
  void world_part(int i, int k, PolygonContact::Polygon &out) const;
  int parts(int i) const { return static_cast<int>(store[i][NPARTS]); }
  double inertia(int i) const { return store[i][INERTIA]; }
  double &theta(int i) { return store[i][THETA]; }

 private:
  std::string file;
  double density;
  void assign(const std::string &text);
};

}    // namespace LAMMPS_NS

#endif
