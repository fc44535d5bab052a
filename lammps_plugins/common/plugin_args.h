/* Numbers from a style's arguments, with errors that name the style and the
 * keyword (LAMMPS's own utils::numeric says only "Expected floating point
 * parameter"). `what` is the message's subject, e.g. "Fix rotne/prager: mu". */

#ifndef GRANULAR_AVALANCHES_PLUGIN_ARGS_H
#define GRANULAR_AVALANCHES_PLUGIN_ARGS_H

#include "error.h"
#include "utils.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace PluginArgs {

// A finite number, or +infinity for "inf"/"INF" where allow_inf.
inline double number(LAMMPS_NS::Error *error, const std::string &what, const char *text,
                     bool allow_inf = false)
{
  if (allow_inf && (std::strcmp(text, "inf") == 0 || std::strcmp(text, "INF") == 0))
    return std::numeric_limits<double>::infinity();
  double value = 0.0;
  bool ok = LAMMPS_NS::utils::is_double(text);
  if (ok) {
    errno = 0;
    value = std::strtod(text, nullptr);
    ok = errno != ERANGE && std::isfinite(value);
  }
  if (!ok)
    error->all(FLERR, "{} expects a number{}, got '{}'", what, allow_inf ? " or inf" : "", text);
  return value;
}

// A number > 0.
inline double positive(LAMMPS_NS::Error *error, const std::string &what, const char *text)
{
  const double value = number(error, what, text);
  if (value <= 0.0) error->all(FLERR, "{} must be > 0, got {}", what, text);
  return value;
}

// An integer (no sign of a fraction, no trailing text).
inline long integer(LAMMPS_NS::Error *error, const std::string &what, const char *text)
{
  long value = 0;
  bool ok = LAMMPS_NS::utils::is_integer(text);
  if (ok) {
    errno = 0;
    value = std::strtol(text, nullptr, 10);
    ok = errno != ERANGE;
  }
  if (!ok) error->all(FLERR, "{} expects an integer, got '{}'", what, text);
  return value;
}

// An integer >= lo; the message says so for any other text.
inline long integer_at_least(LAMMPS_NS::Error *error, const std::string &what, const char *text, long lo)
{
  long value = 0;
  bool ok = LAMMPS_NS::utils::is_integer(text);
  if (ok) {
    errno = 0;
    value = std::strtol(text, nullptr, 10);
    ok = errno != ERANGE && value >= lo;
  }
  if (!ok) error->all(FLERR, "{} must be an integer >= {}, got '{}'", what, lo, text);
  return value;
}

}    // namespace PluginArgs

#endif
