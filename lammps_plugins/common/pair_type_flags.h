/* The type-pair bookkeeping of a pair style whose law is set once in
 * pair_style and whose pair_coeff only names the types it applies to
 * (pair_coeff * *): the setflag and cutsq arrays, their setting from the two
 * type ranges, and their restart. Shared by pair gran/walton-braun and pair
 * polygon/area. */

#ifndef GRANULAR_AVALANCHES_PAIR_TYPE_FLAGS_H
#define GRANULAR_AVALANCHES_PAIR_TYPE_FLAGS_H

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"
#include "pair.h"
#include "utils.h"

#include <cstdio>
#include <string>

namespace TypeFlags {

inline void allocate(LAMMPS_NS::Pair *pair, LAMMPS_NS::Memory *memory, int ntypes)
{
  pair->allocated = 1;
  const int n = ntypes + 1;
  memory->create(pair->setflag, n, n, "pair:setflag");
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) pair->setflag[i][j] = 0;
  memory->create(pair->cutsq, n, n, "pair:cutsq");
}

inline void destroy(LAMMPS_NS::Pair *pair, LAMMPS_NS::Memory *memory)
{
  if (!pair->allocated) return;
  memory->destroy(pair->setflag);
  memory->destroy(pair->cutsq);
}

// pair_coeff I J (no coefficients): mark the type pairs of the two ranges
inline void set(LAMMPS_NS::Pair *pair, LAMMPS_NS::Error *error, int ntypes, int narg, char **arg,
                const std::string &style)
{
  if (narg != 2)
    error->all(FLERR, "pair_coeff for {} takes only the two types (the law is set by pair_style)", style);
  int ilo, ihi, jlo, jhi;
  LAMMPS_NS::utils::bounds(FLERR, arg[0], 1, ntypes, ilo, ihi, error);
  LAMMPS_NS::utils::bounds(FLERR, arg[1], 1, ntypes, jlo, jhi, error);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = (jlo > i ? jlo : i); j <= jhi; j++) {
      pair->setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

inline void write(const LAMMPS_NS::Pair *pair, int ntypes, FILE *fp)
{
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) fwrite(&pair->setflag[i][j], sizeof(int), 1, fp);
}

inline void read(LAMMPS_NS::Pair *pair, LAMMPS_NS::Error *error, int ntypes, int me, MPI_Comm world, FILE *fp)
{
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (me == 0) LAMMPS_NS::utils::sfread(FLERR, &pair->setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&pair->setflag[i][j], 1, MPI_INT, 0, world);
    }
}

}    // namespace TypeFlags

#endif
