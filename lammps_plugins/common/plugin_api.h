/* Registration interface between a LAMMPS executable and a plugin.
 *
 * The LAMMPS wheel ships the class headers but not lammpsplugin.h, so this
 * file declares the same C layout that LAMMPS's plugin loader (src/PLUGIN)
 * reads: lammpsplugin_init() is looked up by name in the shared object and
 * handed a callback, to which each style registers one descriptor.
 * The field order and types must match LAMMPS's own, or the loader reads
 * garbage; tests/plugins/test_plugin_loading.py proves the match on every build.
 *
 * register_style<T>() fills in one descriptor for style T; a plugin's
 * lammpsplugin_init() calls it once per style it adds. */

#ifndef GRANULAR_AVALANCHES_PLUGIN_API_H
#define GRANULAR_AVALANCHES_PLUGIN_API_H

extern "C" {

typedef void *(lammpsplugin_factory1)(void *lmp);
typedef void *(lammpsplugin_factory2)(void *lmp, int argc, char **argv);

typedef struct {
  const char *version;    // LAMMPS version the plugin was built for
  const char *style;      // "pair", "fix", "compute", "command", ...
  const char *name;       // style name as written in an input deck
  const char *info;       // one-line description shown by "plugin list"
  const char *author;
  union {
    lammpsplugin_factory1 *v1;    // pair, bond, ..., command
    lammpsplugin_factory2 *v2;    // fix, compute, region (take arguments)
  } creator;
  void *handle;    // dlopen() handle, passed through from the loader
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);

void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
}

#ifdef __cplusplus
#include <type_traits>

#include "lammps_version.h"

#include "compute.h"
#include "fix.h"
#include "pair.h"
#include "region.h"

namespace granular_avalanches {

// How LAMMPS constructs a style of each kind: pair styles from the LAMMPS
// instance alone (creator v1), fixes, computes and regions with their
// arguments (creator v2). Each creator returns the base-class pointer that
// LAMMPS's style maps hold.
template <class T, class Base> Base *create_v1(LAMMPS_NS::LAMMPS *lmp) { return new T(lmp); }
template <class T, class Base> Base *create_v2(LAMMPS_NS::LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

// Register style T under `name` with the callback lammpsplugin_init() was
// given; the kind ("pair", "fix", "compute", "region") follows from T's base.
template <class T>
void register_style(void *regfunc, void *lmp, void *handle, const char *name, const char *info)
{
  lammpsplugin_t plugin{};
  plugin.version = LAMMPS_VERSION;
  plugin.author = "granular-avalanches project";
  plugin.handle = handle;
  plugin.name = name;
  plugin.info = info;
  if constexpr (std::is_base_of_v<LAMMPS_NS::Pair, T>) {
    plugin.style = "pair";
    plugin.creator.v1 = (lammpsplugin_factory1 *) &create_v1<T, LAMMPS_NS::Pair>;
  } else {
    using Base = std::conditional_t<std::is_base_of_v<LAMMPS_NS::Fix, T>, LAMMPS_NS::Fix,
                 std::conditional_t<std::is_base_of_v<LAMMPS_NS::Compute, T>, LAMMPS_NS::Compute,
                                    LAMMPS_NS::Region>>;
    static_assert(std::is_base_of_v<Base, T>, "register_style: T is no pair, fix, compute or region");
    plugin.style = std::is_same_v<Base, LAMMPS_NS::Fix> ? "fix"
        : std::is_same_v<Base, LAMMPS_NS::Compute>      ? "compute"
                                                        : "region";
    plugin.creator.v2 = (lammpsplugin_factory2 *) &create_v2<T, Base>;
  }
  (*reinterpret_cast<lammpsplugin_regfunc>(regfunc))(&plugin, lmp);
}

}    // namespace granular_avalanches
#endif

#endif
