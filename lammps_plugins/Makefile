# Builds one <name>plugin.so per style folder, with the venv's MPICH compiler
# wrapper against the headers the lammps wheel ships (see ../shared/DESIGN.md).
VENV    ?= ../.venv
PYTHON  := $(VENV)/bin/python
CXX     := $(VENV)/bin/mpicxx
BUILD   := build
PURELIB := $(shell $(PYTHON) -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
LMPINC  := $(PURELIB)/lammps/include/lammps
VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' ../pyproject.toml)
CXXFLAGS := -std=c++17 -O2 -fPIC -DLAMMPS_SMALLBIG -Wall -Wextra -Wno-unused-parameter \
            -Icommon -I$(LMPINC) -I$(VENV)/include -I$(BUILD)

PLUGINS := $(BUILD)/rotationretardplugin.so $(BUILD)/rotnepragerplugin.so $(BUILD)/waltonbraunplugin.so \
           $(BUILD)/regionsplugin.so $(BUILD)/wallforceplugin.so $(BUILD)/granularoptplugin.so \
           $(BUILD)/wallreachplugin.so $(BUILD)/polygonplugin.so

all: $(PLUGINS) prune

# LAMMPS loads every *plugin.so in the folder: one a renamed style left behind
# would register its old names next to the new ones.
prune:
	@for f in $(BUILD)/*plugin.so; do case " $(PLUGINS) " in *" $$f "*) ;; *) if [ -e "$$f" ]; then echo "removing stale $$f"; rm -f "$$f"; fi;; esac; done

# LAMMPS compares this string with its own; take it from the installed lmp.
$(BUILD)/lammps_version.h: $(PURELIB)/lammps/liblammps.so
	@mkdir -p $(BUILD)
	@v=$$($(VENV)/bin/lmp -h | sed -n 's/.*Simulator - \([0-9]* [A-Za-z]* [0-9]*\).*/\1/p' | head -n1); \
	  test -n "$$v" || { echo "cannot read the LAMMPS version from $(VENV)/bin/lmp -h" >&2; exit 1; }; \
	  printf '#define LAMMPS_VERSION "%s"\n#define GRANULAR_AVALANCHES_VERSION "v%s"\n' "$$v" "$(VERSION)" > $@.tmp && mv $@.tmp $@

COMMON_SRC := common/fix_peratom_store.cpp
COMMON_H   := $(wildcard common/*.h)

ROTATION_RETARD_SRC := physics/rotation_retard/fix_rotation_retard.cpp physics/rotation_retard/fix_rotation_retard_law.cpp \
                       physics/rotation_retard/fix_rotation_retard_sums.cpp physics/rotation_retard/fix_rotation_retard_walls.cpp \
                       physics/rotation_retard/pair_touch_flags.cpp \
                       physics/rotation_retard/rotation_retard_plugin.cpp $(COMMON_SRC)
# (-fno-semantic-interposition: the pair passes' helper is then inlined, not
# called through the PLT for every pair whose speeds are read; the contact
# speeds' lanes, contact_speed_lanes.h, vectorised as the plugin's batched
# contacts are, GRANULAR_OPT_FLAGS below: the same bits)
$(BUILD)/rotationretardplugin.so: $(ROTATION_RETARD_SRC) physics/rotation_retard/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) $(GRANULAR_OPT_FLAGS) -fno-semantic-interposition -shared -o $@.tmp $(ROTATION_RETARD_SRC) && mv $@.tmp $@

ROTNE_PRAGER_SRC := physics/rotne_prager/fix_rotne_prager.cpp physics/rotne_prager/rotne_prager_plugin.cpp $(COMMON_SRC)
$(BUILD)/rotnepragerplugin.so: $(ROTNE_PRAGER_SRC) physics/rotne_prager/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) -O3 -march=native -fno-math-errno -fno-trapping-math -fopenmp-simd -shared -o $@.tmp $(ROTNE_PRAGER_SRC) && mv $@.tmp $@

WALTON_BRAUN_SRC := physics/walton_braun/pair_gran_walton_braun.cpp physics/walton_braun/fix_wall_walton_braun.cpp \
                    physics/walton_braun/walton_braun_plugin.cpp $(COMMON_SRC)
$(BUILD)/waltonbraunplugin.so: $(WALTON_BRAUN_SRC) physics/walton_braun/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) -O3 -shared -o $@.tmp $(WALTON_BRAUN_SRC) && mv $@.tmp $@

POLYGON_SRC := physics/polygon/pair_polygon_area.cpp physics/polygon/fix_polygon_shape.cpp \
               physics/polygon/fix_nve_polygon.cpp physics/polygon/fix_polygon_orbit.cpp \
               physics/polygon/polygon_plugin.cpp $(COMMON_SRC)
# (-fno-math-errno -fno-trapping-math change no result and inline sqrt; no
# -march=native: the polygon drum ran 10-15 % slower with it, same bits)
$(BUILD)/polygonplugin.so: $(POLYGON_SRC) physics/polygon/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) -O3 -fno-math-errno -fno-trapping-math -shared -o $@.tmp $(POLYGON_SRC) && mv $@.tmp $@

REGIONS_SRC := geometry/regions/region_chute_bed.cpp geometry/regions/region_block_rotated.cpp geometry/regions/regions_plugin.cpp
# (-fno-semantic-interposition: the regions' helpers are called for every ball
# on every step; without it each call goes through the PLT and is never
# inlined. -march=native: ceil/floor inline as one instruction, not libm calls.)
$(BUILD)/regionsplugin.so: $(REGIONS_SRC) geometry/regions/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) -O3 -march=native -fno-semantic-interposition -shared -o $@.tmp $(REGIONS_SRC) && mv $@.tmp $@

WALL_FORCE_SRC := helpers/wall_force/compute_wall_gran_force.cpp helpers/wall_force/wall_force_plugin.cpp
$(BUILD)/wallforceplugin.so: $(WALL_FORCE_SRC) helpers/wall_force/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) -O3 -shared -o $@.tmp $(WALL_FORCE_SRC) && mv $@.tmp $@

WALL_REACH_SRC := helpers/wall_reach/fix_wall_reach.cpp helpers/wall_reach/wall_reach_plugin.cpp
$(BUILD)/wallreachplugin.so: $(WALL_REACH_SRC) helpers/wall_reach/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) -O3 -shared -o $@.tmp $(WALL_REACH_SRC) && mv $@.tmp $@

GRANULAR_OPT_SRC := opt/granular/pair_granular_opt.cpp opt/granular/pair_granular_opt_batch.cpp \
                      opt/granular/pair_granular_opt_restart.cpp \
                      opt/granular/fix_wall_gran_opt.cpp opt/granular/fix_wall_gran_opt_atoms.cpp \
                      opt/granular/granular_opt_plugin.cpp $(COMMON_SRC)
# The contact must round as pair granular's does: no -ffast-math, and no
# fused multiply-adds (-ffp-contract=off). The batched contacts' loop
# (contact_law_batch.h) is vectorised only without errno from sqrt and
# with IEEE non-stop arithmetic assumed (-fno-math-errno -fno-trapping-math:
# neither changes a result); -march=native for the machine's widest lanes.
GRANULAR_OPT_FLAGS := -O3 -march=native -ffp-contract=off -fno-math-errno -fno-trapping-math -fopenmp-simd
$(BUILD)/granularoptplugin.so: $(GRANULAR_OPT_SRC) opt/granular/*.h $(COMMON_H) $(BUILD)/lammps_version.h
	$(CXX) $(CXXFLAGS) $(GRANULAR_OPT_FLAGS) -shared -o $@.tmp $(GRANULAR_OPT_SRC) && mv $@.tmp $@

# The RPY kernels as a plain shared library, for tests against pygrpy (ctypes).
$(BUILD)/librpykernel.so: physics/rotne_prager/rpy_capi.cpp physics/rotne_prager/*.h
	@mkdir -p $(BUILD)
	g++ -std=c++17 -O3 -march=native -fno-math-errno -fno-trapping-math -fopenmp-simd -fPIC -shared -Wall -Wextra -o $@.tmp $< && mv $@.tmp $@

all: $(BUILD)/librpykernel.so

# Native tests of the kernels (no LAMMPS), on common/native_test.h; run by
# tests/plugins/test_native_kernels.py.
NATIVE_TESTS := $(BUILD)/test_retard_law $(BUILD)/test_walton_braun_law $(BUILD)/test_rpy_blocks \
                $(BUILD)/test_chute_bed_profile $(BUILD)/test_contact_law_batch $(BUILD)/test_polygon_overlap \
                $(BUILD)/test_polygon_clip_skip
$(BUILD)/test_retard_law: physics/rotation_retard/test_retard_law.cpp physics/rotation_retard/retard_law.h common/native_test.h
$(BUILD)/test_walton_braun_law: physics/walton_braun/test_walton_braun_law.cpp physics/walton_braun/walton_braun_law.h $(COMMON_H)
$(BUILD)/test_rpy_blocks: physics/rotne_prager/test_rpy_blocks.cpp physics/rotne_prager/rpy_blocks.h common/native_test.h
$(BUILD)/test_chute_bed_profile: geometry/regions/test_chute_bed_profile.cpp geometry/regions/chute_bed_profile.h common/native_test.h
$(BUILD)/test_polygon_overlap: physics/polygon/test_polygon_overlap.cpp physics/polygon/polygon_overlap.h \
                               physics/polygon/test_polygon_shapes.h \
                               physics/polygon/polygon_contact_law.h common/native_test.h
$(BUILD)/test_polygon_clip_skip: physics/polygon/test_polygon_clip_skip.cpp physics/polygon/polygon_overlap.h \
                                 physics/polygon/test_polygon_shapes.h \
                                 common/native_test.h
$(filter-out $(BUILD)/test_contact_law_batch,$(NATIVE_TESTS)):
	@mkdir -p $(BUILD)
	g++ -std=c++17 -O2 -Wall -Wextra -Icommon -o $@ $<
# the batched contacts are tested as the plugin compiles them
$(BUILD)/test_contact_law_batch: opt/granular/test_contact_law_batch.cpp opt/granular/contact_law.h \
                           opt/granular/contact_law_batch.h common/native_test.h
	@mkdir -p $(BUILD)
	g++ -std=c++17 -Wall -Wextra $(GRANULAR_OPT_FLAGS) -Icommon -o $@ $<

native-tests: $(NATIVE_TESTS)

unit: $(NATIVE_TESTS)
	@for t in $(NATIVE_TESTS); do echo "== $$t"; $$t || exit 1; done

clean:
	rm -rf $(BUILD)

.PHONY: all prune unit native-tests clean
