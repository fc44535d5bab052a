/* Pair granular/opt's restart files, in stock pair granular's layout: see
 * the comment below. */

#include "pair_granular_opt.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "utils.h"

#include "model_args.h"

#include <array>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using HookeArgs::E_OR_GAMMA;
using HookeArgs::KN;
using HookeArgs::KT;
using HookeArgs::MU;
using HookeArgs::NGIVEN;
using HookeArgs::XT;

// Restart files hold stock pair granular's layout (LAMMPS 22Jul2025,
// src/GRANULAR/pair_granular.cpp and granular_model.cpp): LAMMPS writes the
// style's name without its suffix, so a file written under `suffix opt` is
// read by the stock style, as for every accelerated style. One model per
// pair of types: the six sub-models (normal, damping, tangential, rolling,
// twisting, heat) each as name length, name, coefficient count and the
// coefficients as given, then limit_damping; then per pair setflag, the
// cutoff (-1: from the radii) and the model's index.
namespace {
const char *const SUBMODEL_KIND[6] = {"normal", "damping", "tangential", "rolling", "twisting", "heat"};

void write_submodel(FILE *fp, const std::string &name, const double *coeffs, int ncoeffs)
{
  const int nchar = static_cast<int>(name.size());
  fwrite(&nchar, sizeof(int), 1, fp);
  fwrite(name.data(), sizeof(char), nchar, fp);
  fwrite(&ncoeffs, sizeof(int), 1, fp);
  fwrite(coeffs, sizeof(double), ncoeffs, fp);
}
}    // namespace

void PairGranularOpt::write_restart(FILE *fp)
{
  const int n = atom->ntypes + 1;
  int nmodels = 0;
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) nmodels += setflag[i][j] ? 1 : 0;
  fwrite(&nmodels, sizeof(int), 1, fp);
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) {
      if (!setflag[i][j]) continue;
      const double *g = given[i * n + j];
      const double normal[2] = {g[KN], g[E_OR_GAMMA]};
      const double tangential[3] = {g[KT], g[XT], g[MU]};
      const bool restitution = static_cast<int>(g[NGIVEN]) == HookeContact::COEFF_RESTITUTION;
      write_submodel(fp, "hooke", normal, 2);
      write_submodel(fp, restitution ? "coeff_restitution" : "mass_velocity", normal, 0);
      write_submodel(fp, "linear_history", tangential, 3);
      for (int k = 0; k < 3; k++) write_submodel(fp, "none", normal, 0);
      const int limit_damping = 0;
      fwrite(&limit_damping, sizeof(int), 1, fp);
    }
  int index = 0;
  const double cutoff = -1.0;
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      fwrite(&cutoff, sizeof(double), 1, fp);
      fwrite(&index, sizeof(int), 1, fp);
      index++;
    }
}

void PairGranularOpt::read_restart(FILE *fp)
{
  allocate();
  const int n = atom->ntypes + 1;
  const int me = comm->me;
  auto read_ints = [&](int *v, int count) {
    if (me == 0) utils::sfread(FLERR, v, sizeof(int), count, fp, nullptr, error);
    MPI_Bcast(v, count, MPI_INT, 0, world);
  };
  auto read_doubles = [&](double *v, int count) {
    if (me == 0) utils::sfread(FLERR, v, sizeof(double), count, fp, nullptr, error);
    MPI_Bcast(v, count, MPI_DOUBLE, 0, world);
  };
  int nmodels = 0;
  read_ints(&nmodels, 1);
  std::vector<std::array<double, NGIVEN + 1>> models(nmodels);
  for (int m = 0; m < nmodels; m++) {
    std::string names[6];
    double coeffs[6][8] = {};
    for (int k = 0; k < 6; k++) {
      int nchar = 0, ncoeffs = 0;
      read_ints(&nchar, 1);
      if (nchar < 0 || nchar > 64) error->all(FLERR, "Pair granular/opt: restart file: unreadable model");
      names[k].assign(nchar, ' ');
      if (me == 0) utils::sfread(FLERR, names[k].data(), sizeof(char), nchar, fp, nullptr, error);
      MPI_Bcast(names[k].data(), nchar, MPI_CHAR, 0, world);
      read_ints(&ncoeffs, 1);
      if (ncoeffs < 0 || ncoeffs > 8) error->all(FLERR, "Pair granular/opt: restart file: unreadable model");
      read_doubles(coeffs[k], ncoeffs);
    }
    int limit_damping = 0;
    read_ints(&limit_damping, 1);
    const bool supported = names[0] == "hooke" &&
        (names[1] == "coeff_restitution" || names[1] == "mass_velocity") && names[2] == "linear_history" &&
        names[3] == "none" && names[4] == "none" && names[5] == "none" && limit_damping == 0;
    if (!supported) {
      std::string model;
      for (int k = 0; k < 6; k++) model += fmt::format(" {} {}", SUBMODEL_KIND[k], names[k]);
      error->all(FLERR, "Pair granular/opt: the restart file's model ({}{}) is not one granular/opt "
                 "computes: read it with the stock style (`suffix off` before read_restart)", model.substr(1),
                 limit_damping ? " limit_damping" : "");
    }
    auto &g = models[m];
    g[KN] = coeffs[0][0];
    g[E_OR_GAMMA] = coeffs[0][1];
    g[KT] = coeffs[2][0];
    g[XT] = coeffs[2][1];
    g[MU] = coeffs[2][2];
    g[NGIVEN] = names[1] == "coeff_restitution" ? HookeContact::COEFF_RESTITUTION : HookeContact::MASS_VELOCITY;
  }
  for (int i = 1; i < n; i++)
    for (int j = i; j < n; j++) {
      read_ints(&setflag[i][j], 1);
      if (!setflag[i][j]) continue;
      double cutoff = 0.0;
      int index = 0;
      read_doubles(&cutoff, 1);
      read_ints(&index, 1);
      if (cutoff >= 0.0)
        error->all(FLERR, "Pair granular/opt: the restart file sets a cutoff for types {} {}, which "
                   "granular/opt does not take: read it with the stock style", i, j);
      if (index < 0 || index >= nmodels) error->all(FLERR, "Pair granular/opt: restart file: unreadable model");
      set_coeffs(i, j, models[index].data(), static_cast<int>(models[index][NGIVEN]));
    }
}
