/* fix wall/gran/opt's per-atom state (fix_wall_gran_opt.h): the
 * contact histories and rows, as they grow, move between atoms and ranks and
 * go into restart files. */

#include "fix_wall_gran_opt.h"

#include "atom.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;

double FixWallGranOpt::memory_usage()
{
  const double nmax = atom->nmax;
  double bytes = nmax * (2 * sizeof(int) + slots * (sizeof(int) + HISTORY * sizeof(double)));
  if (peratom_flag) bytes += nmax * ROW * sizeof(double);
  return bytes;
}

void FixWallGranOpt::grow_arrays(int nmax)
{
  memory->grow(ncontact, nmax, "wall/gran/opt:ncontact");
  memory->grow(row_set, nmax, "wall/gran/opt:row_set");
  memory->grow(walls, static_cast<bigint>(nmax) * slots, "wall/gran/opt:walls");
  memory->grow(history, static_cast<bigint>(nmax) * slots * HISTORY, "wall/gran/opt:history");
  if (peratom_flag) memory->grow(array_atom, nmax, ROW, "wall/gran/opt:array_atom");
}

void FixWallGranOpt::copy_arrays(int i, int j, int)
{
  ncontact[j] = ncontact[i];
  for (int s = 0; s < slots; s++) walls_of(j)[s] = walls_of(i)[s];
  for (int k = 0; k < slots * HISTORY; k++) history_of(j)[k] = history_of(i)[k];
  row_set[j] = row_set[i];
  if (peratom_flag)
    for (int m = 0; m < ROW; m++) array_atom[j][m] = array_atom[i][m];
}

// A new atom touches nothing: planes keep their one slot (zero spring).
void FixWallGranOpt::set_arrays(int i)
{
  ncontact[i] = wallstyle == REGION ? 0 : 1;
  for (int s = 0; s < slots; s++) walls_of(i)[s] = 0;
  for (int k = 0; k < slots * HISTORY; k++) history_of(i)[k] = 0.0;
  row_set[i] = 0;
  if (peratom_flag)
    for (int m = 0; m < ROW; m++) array_atom[i][m] = 0.0;
}

// Atom i's contacts into buf: their count, then per contact its sub-surface
// and spring. Returns the values written.
int FixWallGranOpt::pack_contacts(int i, double *buf) const
{
  int n = 0;
  buf[n++] = ubuf(ncontact[i]).d;
  for (int s = 0; s < ncontact[i]; s++) {
    buf[n++] = ubuf(walls_of(i)[s]).d;
    for (int k = 0; k < HISTORY; k++) buf[n++] = history_of(i)[HISTORY * s + k];
  }
  return n;
}

// The reverse of pack_contacts into atom i (set_arrays'd); returns the values read.
int FixWallGranOpt::unpack_contacts(int i, const double *buf)
{
  int n = 0;
  const int count = static_cast<int>(ubuf(buf[n++]).i);
  if (count < 0 || count > slots)
    error->one(FLERR, "{}: the restart file's contacts do not fit this wall ({} of at most {})", what,
               count, slots);
  ncontact[i] = count;
  for (int s = 0; s < count; s++) {
    walls_of(i)[s] = static_cast<int>(ubuf(buf[n++]).i);
    for (int k = 0; k < HISTORY; k++) history_of(i)[HISTORY * s + k] = buf[n++];
  }
  return n;
}

// exchange: the contacts, then the row
int FixWallGranOpt::pack_exchange(int i, double *buf)
{
  int n = pack_contacts(i, buf);
  if (peratom_flag)
    for (int m = 0; m < ROW; m++) buf[n++] = array_atom[i][m];
  return n;
}

int FixWallGranOpt::unpack_exchange(int nlocal, double *buf)
{
  set_arrays(nlocal);
  int n = unpack_contacts(nlocal, buf);
  if (peratom_flag) {
    for (int m = 0; m < ROW; m++) array_atom[nlocal][m] = buf[n++];
    row_set[nlocal] = array_atom[nlocal][0] != 0.0;
  }
  return n;
}

// restart: the contacts behind their length (buf[0]), as LAMMPS's per-atom
// restart data expects
int FixWallGranOpt::pack_restart(int i, double *buf)
{
  const int n = 1 + pack_contacts(i, buf + 1);
  buf[0] = n;
  return n;
}

void FixWallGranOpt::unpack_restart(int nlocal, int nth)
{
  const double *extra = atom->extra[nlocal];
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[m]);
  set_arrays(nlocal);
  unpack_contacts(nlocal, extra + m + 1);
}

int FixWallGranOpt::size_restart(int nlocal)
{
  return 2 + ncontact[nlocal] * (1 + HISTORY);
}

int FixWallGranOpt::maxsize_restart()
{
  return 2 + slots * (1 + HISTORY);
}
