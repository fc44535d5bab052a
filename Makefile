# granular-avalanches: the two commands a fresh clone needs are `make demo`
# and `make test`; each sets up what it needs first.
SHELL   := /bin/bash
PY      ?= python3
VENV    := .venv
VPY     := $(VENV)/bin/python
STAMP   := $(VENV)/.installed
NP      ?= 2
FASTPARSE := postprocess/io/_native/libgafastparse.so

SWEEP   ?= workflows/sweeps/bidisperse_coarse.toml

.PHONY: setup plugins liggghts test demo validate bench bench-scenes sweep study000 study002 study002-fraying study002-clump crosscheck scorecard clean

MPI_PTH := $(VENV)/.mpi_pth

setup: $(STAMP) $(MPI_PTH) plugins

# The venv and the pinned packages; redone only when the pins change.
$(STAMP): pyproject.toml requirements.lock
	test -x $(VPY) || $(PY) -m venv $(VENV)
	$(VPY) -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(VPY) -m pip install --quiet --disable-pip-version-check --no-deps -e .
	$(VPY) -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' > $(VENV)/.purelib
	touch $@

# every Python start in the venv makes MPI's library visible to `from lammps import lammps`
$(MPI_PTH): $(STAMP) workflows/engines/lammps_env.py
	echo 'import workflows.engines.lammps_env as _ga; _ga.make_mpi_visible()' > $$(cat $(VENV)/.purelib)/granular_avalanches_mpi.pth
	touch $@

plugins: $(STAMP) $(FASTPARSE)
	@$(MAKE) --no-print-directory -s -C lammps_plugins VENV=../$(VENV) all

# native number parser of the dump reader (postprocess/io/fastparse.py)
$(FASTPARSE): postprocess/io/_native/fastparse.cpp
	g++ -std=c++17 -O3 -fPIC -shared -pthread -o $@.tmp $< && mv $@.tmp $@

# LIGGGHTS-PUBLIC 3.8, the second engine (Debian package; we run as root)
liggghts:
	@command -v liggghts >/dev/null 2>&1 || { \
	  echo "make liggghts: installing the Debian package liggghts ..."; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get install -y -q liggghts >/dev/null 2>&1 || \
	  { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q liggghts >/dev/null 2>&1; } || \
	  { echo "make liggghts: could not install liggghts (apt-get install -y liggghts failed; it needs root and a Debian package mirror)" >&2; exit 1; }; \
	  command -v liggghts >/dev/null 2>&1 || { echo "make liggghts: liggghts is still not on PATH after the install" >&2; exit 1; }; }

test: setup liggghts
	$(VENV)/bin/pytest -q

# the main job: the study-001 chute with its dam (small preset), into out/demo/
demo: setup
	$(VPY) -m workflows.demo --np $(NP)

# the contact-law validation table, serial and on two ranks
validate: setup
	$(VPY) -m workflows.checks.validation

sweep: setup
	$(VPY) -m workflows.sweeps.runner $(SWEEP) --jobs $(NP)

bench: setup
	$(VPY) bench/bench_rotation_retard.py
	$(VPY) bench/bench_dump_reader.py
	$(VPY) bench/bench_rotne_prager.py
	$(VPY) bench/bench_scene_speed.py --np $(NP)

# speed against error of the study scenes (an hour or more on 2 cores)
bench-scenes: setup
	$(VPY) bench/bench_scene_error.py --np $(NP)
	$(VPY) bench/bench_bidisperse_error.py --np $(NP)
	$(VPY) bench/bench_fronts_error.py
	$(VPY) bench/bench_drum_error.py --np $(NP)

# study 000 at the study's N: the three fronts sweeps (resumable), then the
# report (results/000_fronts/, docs/study_000.md)
study000: setup
	$(VPY) -m workflows.sweeps.runner workflows/sweeps/fronts_circular_paper.toml --jobs $(NP)
	$(VPY) -m workflows.sweeps.runner workflows/sweeps/fronts_triangle_paper.toml --jobs $(NP)
	$(VPY) -m workflows.sweeps.runner workflows/sweeps/fronts_linear_paper.toml --jobs $(NP)
	$(VPY) -m workflows.reports.fronts_report

# Study 002 in its own model (-var model polygon): the repose protocol for the
# three particle sets, seeds STUDY002_SEEDS at DRUM_PRESET (small: 35-90 min a
# run on one core), then seed 1 of each set at paper (STUDY002_PAPER=0 leaves
# them out; hours each). Every run checkpoints and is started with -var
# resume 1: a finished run is skipped, a stopped one goes on. Then the reports
# (results/002_drum/polygon/, docs/study_002_polygon.md; paper:
# results/002_drum/polygon_paper/, docs/study_002_polygon_paper.md).
DRUM_PRESET ?= small
STUDY002_SEEDS ?= 1 2 3
STUDY002_PAPER ?= 1
DRUM_RUN = $(VENV)/bin/lmp -in decks/drum.in -log none -screen none -var model polygon -var resume 1
study002: setup
	@for k in $(STUDY002_SEEDS); do for s in round convex nonconvex; do \
	  echo "$(DRUM_PRESET) $$s $$k"; done; done | xargs -r -P $(NP) -L 1 sh -c \
	  '$(DRUM_RUN) -var preset $$0 -var shapes $$1 -var seed $$2 -var out out/drum_polygon/seed$$2/$$0_$$1'
	$(VPY) -m workflows.reports.drum_report --preset $(DRUM_PRESET) --results results/002_drum/polygon \
	  --readme docs/study_002_polygon.md --out $(foreach k,$(STUDY002_SEEDS),out/drum_polygon/seed$(k))
	@if [ "$(STUDY002_PAPER)" = 1 ]; then \
	  for s in round convex nonconvex; do echo "paper $$s 1"; done | xargs -r -P $(NP) -L 1 sh -c \
	    '$(DRUM_RUN) -var preset $$0 -var shapes $$1 -var seed $$2 -var out out/drum_polygon/seed$$2/$$0_$$1' && \
	  $(VPY) -m workflows.reports.drum_report --preset paper --results results/002_drum/polygon_paper \
	    --readme docs/study_002_polygon_paper.md --out out/drum_polygon/seed1; fi

# Study 002's cycles against the drum's speed (section 3.2, Fig. 4): the rotate
# protocol, 5 turns at each omega = pi/N of Table 1 (N = 20 30 50 70), seed 1
# of each set at DRUM_PRESET (small: 2-7 M steps a run, the round set's about
# 3.5 x the others' cost), resumed like study002; then the report
# (results/002_drum/polygon_fraying/, docs/study_002_fraying.md)
FRAYING_OMEGAS ?= 20 30 50 70
FRAYING_SHAPES ?= round convex nonconvex
study002-fraying: setup
	@for s in $(FRAYING_SHAPES); do for n in $(FRAYING_OMEGAS); do \
	  echo "$$s $$n $$(awk "BEGIN { printf \"%.17g\", atan2(0, -1) / $$n }")"; done; done | \
	  xargs -r -P $(NP) -L 1 sh -c '$(DRUM_RUN) -var preset $(DRUM_PRESET) -var protocol rotate -var shapes $$0 \
	    -var omega $$2 -var seed 1 -var out out/drum_polygon/fraying/$(DRUM_PRESET)_$$0_omega$$1'
	$(VPY) -m workflows.reports.drum_fraying --preset $(DRUM_PRESET) --out out/drum_polygon/fraying

# Study 002 with the clump model (-var model clump, the second model): seed 1
# of each set at DRUM_PRESET (results/002_drum/, docs/study_002.md)
study002-clump: setup
	@for s in round convex nonconvex; do \
	  test -f out/drum/$(DRUM_PRESET)_$$s/run.json || echo $$s; done | \
	  xargs -r -P $(NP) -I{} $(VENV)/bin/lmp -in decks/drum.in -var model clump -var preset $(DRUM_PRESET) \
	    -var shapes {} -var out out/drum/$(DRUM_PRESET)_{} -log none -screen none
	$(VPY) -m workflows.reports.drum_report --preset $(DRUM_PRESET)

# LAMMPS against LIGGGHTS on the study-001 chute with its dam, from the same
# settled fills (out/crosscheck/table.md, .json); finished runs are kept
PRESET ?= small
SEEDS  ?= 1,2,3
CROSSCHECK_OUT ?= out/crosscheck
crosscheck: setup liggghts
	$(VPY) -m workflows.checks.crosscheck --preset $(PRESET) --seeds $(SEEDS) --jobs $(NP) --out $(CROSSCHECK_OUT)

# every published claim beside the committed products under results/ (out/scorecard.md, .json)
scorecard: setup
	$(VPY) -m workflows.publish.scorecard
	$(VPY) -m workflows.publish.readme_tables

clean:
	$(MAKE) -C lammps_plugins clean
	rm -rf out .pytest_cache $(FASTPARSE)
