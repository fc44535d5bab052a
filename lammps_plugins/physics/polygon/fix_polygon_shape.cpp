#include "fix_polygon_shape.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "modify.h"
#include "utils.h"

#include "plugin_args.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <vector>

using namespace LAMMPS_NS;
using PolygonContact::Polygon;
using PolygonContact::Vec2;

static StoreLayout shape_layout()
{
  StoreLayout layout;
  layout.width = FixPolygonShape::WIDTH;
  layout.restart_columns = StoreLayout::all_columns(layout.width);
  layout.expose = true;    // f_ID[1] theta, f_ID[2] the moment of inertia, for outputs
  return layout;
}

FixPolygonShape::FixPolygonShape(LAMMPS *lmp, int narg, char **arg) :
    FixPerAtomStore(lmp, narg, arg, shape_layout()), density(0.0)
{
  if (narg != 6 || strcmp(arg[4], "density") != 0)
    error->all(FLERR, "Illegal fix polygon/shape command: expected ID group polygon/shape FILE density RHO");
  if (domain->dimension != 2) error->all(FLERR, "Fix polygon/shape needs a 2-d simulation (dimension 2)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix polygon/shape requires atom style sphere");
  file = arg[3];
  density = PluginArgs::positive(error, "Fix polygon/shape: density", arg[5]);
  comm_border = WIDTH;
  comm_forward = 1;
  allocate();
  atom->add_callback(Atom::BORDER);

  std::string text;
  if (comm->me == 0) {
    FILE *fp = fopen(file.c_str(), "r");
    if (!fp) error->one(FLERR, "Fix polygon/shape: cannot open {}: {}", file, utils::getsyserror());
    char chunk[4096];
    size_t got;
    while ((got = fread(chunk, 1, sizeof(chunk), fp)) > 0) text.append(chunk, got);
    fclose(fp);
  }
  long size = static_cast<long>(text.size());
  MPI_Bcast(&size, 1, MPI_LONG, 0, world);
  text.resize(size);
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, world);
  assign(text);
}

FixPolygonShape::~FixPolygonShape()
{
  atom->delete_callback(id, Atom::BORDER);
}

void FixPolygonShape::init()
{
  if (domain->dimension != 2) error->all(FLERR, "Fix polygon/shape needs a 2-d simulation (dimension 2)");
}

// Read every line on every rank; each rank fills the rows of the atoms it owns.
void FixPolygonShape::assign(const std::string &text)
{
  if (atom->map_style == Atom::MAP_NONE) error->all(FLERR, "Fix polygon/shape needs an atom map (atom_modify map yes)");
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bigint lines = 0, mine = 0;
  std::vector<char> seen(atom->nlocal, 0);
  while (std::getline(in, line)) {
    lineno++;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::vector<std::string> words = utils::split_words(line);
    if (words.empty()) continue;
    lines++;
    size_t w = 0;
    auto next = [&](const char *what) -> const char * {
      if (w >= words.size())
        error->all(FLERR, "Fix polygon/shape: {} line {}: ends before {}", file, lineno, what);
      return words[w++].c_str();
    };
    const std::string where = fmt::format("Fix polygon/shape: {} line {}", file, lineno);
    const tagint id = static_cast<tagint>(PluginArgs::integer(error, where + ": atom ID", next("the atom ID")));
    const long nparts = PluginArgs::integer(error, where + ": nparts", next("nparts"));
    if (nparts < 1 || nparts > MAX_PARTS)
      error->all(FLERR, "{}: a particle has 1..{} convex parts, got {}", where, MAX_PARTS, nparts);
    double row[WIDTH] = {0.0};
    row[NPARTS] = static_cast<double>(nparts);
    double area = 0.0, mx = 0.0, my = 0.0, polar = 0.0, size = 0.0, reach = 0.0;
    for (long k = 0; k < nparts; k++) {
      const long nv = PluginArgs::integer(error, where + ": corners", next("a part's corner count"));
      if (nv < 3 || nv > MAX_CORNERS)
        error->all(FLERR, "{}: part {} has {} corners; a part has 3..{}", where, k + 1, nv, MAX_CORNERS);
      row[NCORNERS + k] = static_cast<double>(nv);
      Polygon p;
      p.n = static_cast<int>(nv);
      for (long c = 0; c < nv; c++) {
        p.v[c].x = PluginArgs::number(error, where + ": x", next("a corner's x"));
        p.v[c].y = PluginArgs::number(error, where + ": y", next("a corner's y"));
        row[CORNERS + 2 * (MAX_CORNERS * k + c)] = p.v[c].x;
        row[CORNERS + 2 * (MAX_CORNERS * k + c) + 1] = p.v[c].y;
      }
      for (int c = 0; c < p.n; c++) {
        const Vec2 a = p.v[c], b = p.v[(c + 1) % p.n], d = p.v[(c + 2) % p.n];
        if (PolygonContact::cross(b - a, d - b) <= 0.0)
          error->all(FLERR, "{}: part {} is not convex and counter-clockwise at corner {}", where, k + 1,
                     (c + 1) % p.n + 1);
        reach = std::fmax(reach, PolygonContact::norm(a));
        size = std::fmax(size, PolygonContact::norm(b - a));
      }
      // area, first and polar moments about the origin, triangle by triangle (origin, a, b)
      for (int c = 0; c < p.n; c++) {
        const Vec2 a = p.v[c], b = p.v[(c + 1) % p.n];
        const double t = PolygonContact::cross(a, b);
        area += 0.5 * t;
        mx += t * (a.x + b.x) / 6.0;
        my += t * (a.y + b.y) / 6.0;
        polar += t * (a.x * a.x + a.x * b.x + b.x * b.x + a.y * a.y + a.y * b.y + b.y * b.y) / 12.0;
      }
    }
    if (w + 2 == words.size() && words[w] == "theta") {
      row[THETA] = PluginArgs::number(error, where + ": theta", words[w + 1].c_str());
      w += 2;
    }
    if (w != words.size())
      error->all(FLERR, "{}: {} words after the last corner (only 'theta T' may follow)", where, words.size() - w);
    if (std::hypot(mx, my) / area > 1e-9 * size)
      error->all(FLERR, "{}: the parts' centroid is at ({:.6g}, {:.6g}), not at 0: give the corners "
                        "relative to the particle's centre of mass", where, mx / area, my / area);
    row[INERTIA] = density * polar;
    const int i = atom->map(id);
    if (i < 0 || i >= atom->nlocal) continue;
    if (!(atom->mask[i] & groupbit)) error->one(FLERR, "{}: atom {} is not in group {}", where, id, group->names[igroup]);
    if (seen[i]) error->one(FLERR, "{}: atom {} has a second line", where, id);
    seen[i] = 1;
    mine++;
    std::memcpy(store[i], row, sizeof(row));
    atom->rmass[i] = density * area;
    atom->radius[i] = reach;
  }
  bigint missing = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !seen[i]) missing++;
  bigint all_missing = 0, all_mine = 0;
  MPI_Allreduce(&missing, &all_missing, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&mine, &all_mine, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all_missing) error->all(FLERR, "Fix polygon/shape: {} atoms of group {} have no line in {}", all_missing,
                              group->names[igroup], file);
  if (all_mine != lines)
    error->all(FLERR, "Fix polygon/shape: {} has {} lines, {} of them for atoms that exist", file, lines, all_mine);
}

int FixPolygonShape::pack_border(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) std::memcpy(buf + k * WIDTH, store[list[k]], sizeof(double) * WIDTH);
  return n * WIDTH;
}

int FixPolygonShape::unpack_border(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) std::memcpy(store[first + k], buf + k * WIDTH, sizeof(double) * WIDTH);
  return n * WIDTH;
}

int FixPolygonShape::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  for (int k = 0; k < n; k++) buf[k] = store[list[k]][THETA];
  return n;
}

void FixPolygonShape::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) store[first + k][THETA] = buf[k];
}

void FixPolygonShape::forward_theta()
{
  comm->forward_comm(this);
}

void FixPolygonShape::world_part(int i, int k, Polygon &out) const
{
  const double *row = store[i];
  const double c = std::cos(row[THETA]), s = std::sin(row[THETA]);
  const double *x = atom->x[i];
  out.n = static_cast<int>(row[NCORNERS + k]);
  const double *v = row + CORNERS + 2 * MAX_CORNERS * k;
  for (int m = 0; m < out.n; m++) {
    out.v[m].x = x[0] + c * v[2 * m] - s * v[2 * m + 1];
    out.v[m].y = x[1] + s * v[2 * m] + c * v[2 * m + 1];
  }
}

FixPolygonShape *FixPolygonShape::find(Modify *modify, Error *error, const char *who)
{
  auto fixes = modify->get_fix_by_style("^polygon/shape$");
  if (fixes.size() != 1) error->all(FLERR, "{} needs exactly one fix polygon/shape, found {}", who, fixes.size());
  return static_cast<FixPolygonShape *>(fixes[0]);
}
