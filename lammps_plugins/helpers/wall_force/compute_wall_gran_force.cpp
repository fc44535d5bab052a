/* compute wall/gran/force (see compute_wall_gran_force.h).
 *
 * Each wall/gran or wall/gran/region fix given the keyword `contacts` stores,
 * per atom, a contact flag and the force of the wall on the atom (columns
 * 1-4 of its per-atom array, cleared every step). The force of the balls on
 * the wall is minus the sum of those forces (Newton's third law). Stock
 * LAMMPS gets it with one `compute reduce sum` per wall, which walks every
 * atom once per component through a per-atom function call; this compute
 * walks each wall's array once, adds only the atoms in contact, and reduces
 * every wall over the ranks in one MPI_Allreduce. The sums run over the atoms
 * in the same order as compute reduce's, so the values are the same to the
 * last bit (tests/plugins/wall_force/). A fix wall/gran/opt keeps the list
 * of its atoms in contact (common/wall_contact_atoms.h), in atom order: its
 * sums run over that list alone, the same atoms in the same order. */

#include "compute_wall_gran_force.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "update.h"

#include "wall_contact_atoms.h"

#include <cstring>

using namespace LAMMPS_NS;

ComputeWallGranForce::ComputeWallGranForce(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), local(nullptr)
{
  if (narg < 4)
    error->all(FLERR, "Compute wall/gran/force needs at least one wall fix: "
                      "compute ID group wall/gran/force fix-ID [fix-ID ...]");
  for (int k = 3; k < narg; k++) {
    for (const std::string &seen : wall_ids)
      if (seen == arg[k]) error->all(FLERR, "Compute wall/gran/force: fix {} is listed twice", arg[k]);
    wall_ids.emplace_back(arg[k]);
  }
  vector_flag = 1;
  size_vector = 3 * static_cast<int>(wall_ids.size());
  extvector = 1;    // a sum over atoms
  vector = new double[size_vector];
  local = new double[size_vector];
}

ComputeWallGranForce::~ComputeWallGranForce()
{
  delete[] vector;
  delete[] local;
}

void ComputeWallGranForce::init()
{
  walls.clear();
  for (const std::string &wall_id : wall_ids) {
    Fix *wall = modify->get_fix_by_id(wall_id);
    if (!wall) error->all(FLERR, "Compute wall/gran/force: no fix with ID {}", wall_id);
    if (!is_wall_gran(wall->style))
      error->all(FLERR, "Compute wall/gran/force: fix {} is {}, not wall/gran or wall/gran/region (or their /opt)",
                 wall_id, wall->style);
    if (!wall->peratom_flag || wall->size_peratom_cols < 4)
      error->all(FLERR, "Compute wall/gran/force: fix {} stores no contacts (give it the keyword contacts)",
                 wall_id);
    walls.push_back(wall);
  }
  wall_lists.assign(walls.size(), nullptr);
  for (std::size_t w = 0; w < walls.size(); w++) {
    if (!lists_contact_atoms(walls[w]->style)) continue;
    int dim = 0;
    auto *listed = static_cast<WallContactAtoms *>(walls[w]->extract("contact_atoms", dim));
    if (listed && listed->layout == WallContactAtoms::LAYOUT) wall_lists[w] = listed;
  }
}

void ComputeWallGranForce::compute_vector()
{
  invoked_vector = update->ntimestep;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (std::size_t w = 0; w < walls.size(); w++) {
    Fix *wall = walls[w];
    if (update->ntimestep % wall->peratom_freq)
      error->all(FLERR, "Compute wall/gran/force: fix {} has no contact data at step {}", wall->id,
                 update->ntimestep);
    double fx = 0.0, fy = 0.0, fz = 0.0;
    double **contact = wall->array_atom;
    // the wall fills only the rows of the atoms of its own group (the rest
    // are cleared): both bits are read from the mask before any row
    const int both = groupbit | wall->groupbit;
    const WallContactAtoms *listed = wall_lists[w];
    if (contact && listed && listed->current(update->ntimestep, nlocal)) {
      for (int k = 0; k < listed->count; k++) {
        const int i = listed->atoms[k];
        if ((mask[i] & both) != both || contact[i][0] <= 0.0) continue;
        fx += contact[i][1];
        fy += contact[i][2];
        fz += contact[i][3];
      }
    } else if (contact) {
      for (int i = 0; i < nlocal; i++) {
        if ((mask[i] & both) != both || contact[i][0] <= 0.0) continue;
        fx += contact[i][1];
        fy += contact[i][2];
        fz += contact[i][3];
      }
    }
    local[3 * w] = -fx;
    local[3 * w + 1] = -fy;
    local[3 * w + 2] = -fz;
  }
  MPI_Allreduce(local, vector, size_vector, MPI_DOUBLE, MPI_SUM, world);
}
