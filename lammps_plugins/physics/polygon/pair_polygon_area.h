/* pair_style polygon/area: study 002's contact between rigid polygon
 * particles (seeds/002_*.txt, section 2.1, eqs. 1-2; polygon_contact_law.h),
 * on the outlines of fix polygon/shape. See doc/pair_polygon_area.rst.
 *
 *   pair_style polygon/area Y gamma mu [kt_ratio R] [contacts N] [walls GROUP] [clip ordered|facing]
 *   pair_coeff * *
 *
 * The atoms of GROUP are walls: bodies of infinite mass (a contact's
 * reduced mass is the particle's), moved by other fixes, which do not
 * touch each other.
 *
 * Every convex part of a particle meets every part of each neighbour whose
 * circumcircle it reaches. Each owned atom keeps a record of each part
 * contact (partner ID, its own part, the partner's part, the tangential
 * slip) in an internal per-atom store that follows the atom through
 * exchanges and restarts. The style uses a full neighbour list and meets
 * each contact from both sides, each time with the particle of the smaller
 * ID as "1": both sides do the same arithmetic, so the two forces are exact
 * negatives and the two slip records stay equal, with no history sent
 * between ranks, and the answer does not depend on the rank count. Between
 * two owned atoms the arithmetic is done once and handed over. */

#ifndef GRANULAR_AVALANCHES_PAIR_POLYGON_AREA_H
#define GRANULAR_AVALANCHES_PAIR_POLYGON_AREA_H

#include "pair.h"
#include "polygon_contact_law.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairPolygonArea : public Pair {
 public:
  PairPolygonArea(class LAMMPS *);
  ~PairPolygonArea() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

  // one record: partner tag, own part, partner's part, the slip xi
  enum { TAG, OWN_PART, PARTNER_PART, XI, RECORD = 4 };

 private:
  PolygonContact::Params law;
  int max_contacts;
  std::string walls;    // the group of wall atoms, or empty
  int wallbit;
  class FixPerAtomStore *history;
  class FixPolygonShape *shape;
  double *scratch;    // one atom's new records

  // An atom's parts in world coordinates, prepared for the clip (circle,
  // centroid, size) once per force call on first use: an atom meets several
  // neighbours, each from both sides.
  PolygonContact::PreparedPolygon *placed;    // MAX_PARTS per atom, local and ghost
  int *placed_call;      // the force call an atom's entry was placed in
  int nplaced, call;
  const PolygonContact::PreparedPolygon *parts_of(int i);

  // A contact between two owned atoms is met from both sides with the same
  // arithmetic (above): the first side hands its result to the second
  // through the second's inbox, which takes it when its own slip record is
  // the one the first side started from (always, unless records disagree).
  struct Handed {
    int from, own_part, from_part, next;
    double xi_in, xi_out;
    PolygonContact::ContactForce c;
  };
  std::vector<Handed> handed;
  std::vector<int> inbox, done;
  void allocate();
};

}    // namespace LAMMPS_NS

#endif
