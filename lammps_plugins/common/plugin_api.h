/* Registration interface between a LAMMPS executable and a plugin.
 *
 * The LAMMPS wheel ships the class headers but not lammpsplugin.h, so this
 * file declares the same C layout that LAMMPS's plugin loader (src/PLUGIN)
 * reads: lammpsplugin_init() is looked up by name in the shared object and
 * handed a callback, to which each style registers one descriptor.
 * The field order and types must match LAMMPS's own, or the loader reads
 * garbage; tests/plugins/test_plugin_loading.py proves the match on every build. */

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

#endif
