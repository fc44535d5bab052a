#include "fix_peratom_store.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

FixPerAtomStore::FixPerAtomStore(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, narg == 4 ? utils::inumeric(FLERR, arg[3], false, lmp) : -1)
{
  if (narg != 4) error->all(FLERR, "Illegal fix {} command: expected ID group {} width", style, style);
}

FixPerAtomStore::FixPerAtomStore(LAMMPS *lmp, int narg, char **arg, int width_) :
    Fix(lmp, narg, arg), width(width_), store(nullptr)
{
  if (width < 1) error->all(FLERR, "Fix {}: the width per atom must be >= 1, got {}", style, width);
  allocate();
}

void FixPerAtomStore::allocate()
{
  restart_peratom = 1;
  create_attribute = 1;
  FixPerAtomStore::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixPerAtomStore::set_arrays(i);
}

FixPerAtomStore::~FixPerAtomStore()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(store);
}

void FixPerAtomStore::grow_arrays(int nmax)
{
  memory->grow(store, nmax, width, "peratom/store");
}

void FixPerAtomStore::copy_arrays(int i, int j, int)
{
  std::memcpy(store[j], store[i], sizeof(double) * width);
}

void FixPerAtomStore::set_arrays(int i)
{
  std::memset(store[i], 0, sizeof(double) * width);
}

int FixPerAtomStore::pack_exchange(int i, double *buf)
{
  std::memcpy(buf, store[i], sizeof(double) * width);
  return width;
}

int FixPerAtomStore::unpack_exchange(int nlocal, double *buf)
{
  std::memcpy(store[nlocal], buf, sizeof(double) * width);
  return width;
}

int FixPerAtomStore::pack_restart(int i, double *buf)
{
  buf[0] = width + 1;    // LAMMPS convention: the count, itself included
  std::memcpy(buf + 1, store[i], sizeof(double) * width);
  return width + 1;
}

void FixPerAtomStore::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != width + 1)
    error->one(FLERR, "Fix {}: the restart file holds {} values per atom, this run needs {}",
               style, static_cast<int>(extra[nlocal][m]) - 1, width);
  std::memcpy(store[nlocal], &extra[nlocal][m + 1], sizeof(double) * width);
}

double FixPerAtomStore::memory_usage()
{
  return static_cast<double>(atom->nmax) * width * sizeof(double);
}
