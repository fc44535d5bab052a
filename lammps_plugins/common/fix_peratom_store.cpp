#include "fix_peratom_store.h"

#include "atom.h"
#include "error.h"
#include "memory.h"
#include "plugin_args.h"

#include <cstring>
#include <numeric>

using namespace LAMMPS_NS;

std::vector<int> StoreLayout::all_columns(int width)
{
  std::vector<int> columns(width > 0 ? width : 0);
  std::iota(columns.begin(), columns.end(), 0);
  return columns;
}

static StoreLayout history_layout(LAMMPS *lmp, int narg, char **arg)
{
  if (narg != 4)
    lmp->error->all(FLERR, "Illegal fix {} command: expected ID group {} width", arg[2], arg[2]);
  StoreLayout layout;
  layout.width = static_cast<int>(
      PluginArgs::integer(lmp->error, fmt::format("Fix {}: width", arg[2]), arg[3]));
  layout.restart_columns = StoreLayout::all_columns(layout.width);
  return layout;
}

FixPerAtomStore::FixPerAtomStore(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, history_layout(lmp, narg, arg))
{
  allocate();
}

FixPerAtomStore::FixPerAtomStore(LAMMPS *lmp, int narg, char **arg, const StoreLayout &layout_) :
    Fix(lmp, narg, arg), width(layout_.width), store(nullptr), layout(layout_),
    nrestart(static_cast<int>(layout_.restart_columns.size())), allocated(false)
{
  if (width < 1) error->all(FLERR, "Fix {}: the width per atom must be >= 1, got {}", style, width);
  if (!layout.initial.empty() && static_cast<int>(layout.initial.size()) != width)
    error->all(FLERR, "Fix {}: {} initial values for a width of {}", style, layout.initial.size(), width);
  for (int c : layout.restart_columns)
    if (c < 0 || c >= width) error->all(FLERR, "Fix {}: restart column {} outside 0..{}", style, c, width - 1);
}

void FixPerAtomStore::allocate()
{
  restart_peratom = nrestart > 0;
  create_attribute = 1;
  if (layout.expose) {
    peratom_flag = 1;
    size_peratom_cols = width;
    peratom_freq = 1;
  }
  FixPerAtomStore::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  if (nrestart) atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixPerAtomStore::set_arrays(i);
  allocated = true;
}

FixPerAtomStore::~FixPerAtomStore()
{
  if (allocated) {
    atom->delete_callback(id, Atom::GROW);
    if (nrestart) atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(store);
}

void FixPerAtomStore::grow_arrays(int nmax)
{
  memory->grow(store, nmax, width, "peratom/store");
  if (layout.expose) array_atom = store;
}

void FixPerAtomStore::copy_arrays(int i, int j, int)
{
  std::memcpy(store[j], store[i], sizeof(double) * width);
}

void FixPerAtomStore::set_arrays(int i)
{
  if (layout.initial.empty())
    std::memset(store[i], 0, sizeof(double) * width);
  else
    std::memcpy(store[i], layout.initial.data(), sizeof(double) * width);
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
  buf[0] = nrestart + 1;    // LAMMPS convention: the count, itself included
  for (int k = 0; k < nrestart; k++) buf[1 + k] = store[i][layout.restart_columns[k]];
  return nrestart + 1;
}

void FixPerAtomStore::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != nrestart + 1)
    error->one(FLERR, "Fix {}: the restart file holds {} values per atom, this run needs {}",
               style, static_cast<int>(extra[nlocal][m]) - 1, nrestart);
  set_arrays(nlocal);
  for (int k = 0; k < nrestart; k++) store[nlocal][layout.restart_columns[k]] = extra[nlocal][m + 1 + k];
}

double FixPerAtomStore::memory_usage()
{
  return static_cast<double>(atom->nmax) * width * sizeof(double);
}
