"""Scene reference values with tolerances from seed scatter (tests/reference/<scene>.yaml).

    python -m workflows.checks.reference make SCENE [SCENE ...] [--seeds 11 ... 18]  # regenerate, with provenance
    python -m workflows.checks.reference check SCENE                                  # run the test seed, compare
    python -m workflows.checks.reference sensitivity SCENE [SCENE ...]                # what the reference catches

In the spirit of LAMMPS's unittest YAML files: each file holds the deck,
its variables, the seeds measured and the one the test runs, the LAMMPS and
plugin versions and the git revision that made it, and per quantity its
reference value (the mean over the seeds), the values of every seed, their
standard deviation and the tolerance. The test seed (1) is not one of the
seeds measured (at least 8), so its run is one new draw from their
distribution, and the tolerance is the two-sided 99 % prediction bound on
one such draw: t_{0.995}(n - 1) s sqrt(1 + 1/n), with s the seeds' sample
standard deviation. A change at round-off (an equivalent region, another
summation order) sends a chaotic flow along a new path, another draw,
which passes; a change of physics moves the distribution itself.

The release references (<scene>_release.yaml, workflows/checks/release_references.py)
start every draw from one committed settled fill and tell the draws apart by
a 1e-9 m nudge: their quantities, the mass's first travel, see a change of
the contacts that the fills' scatter hides.

``sensitivity`` (workflows/checks/reference_sensitivity.py) runs every seed
measured once per change of the scene's physics (each friction coefficient
alone x 1.1, the stiffness x 0.5) and writes what each reference catches to
results/reference_sensitivity.md. tests/scenes/test_reference_values.py
runs each deck at its test seed and compares. A commit that regenerates a
file must say why physics moved.
"""

from __future__ import annotations

import argparse
import datetime
import math
import sys
import tempfile
from pathlib import Path

import numpy as np
import yaml

from workflows.checks.release_references import (START_SEED, check_start, has_start_file, make_start,
                                                 release_scenes, start_digest, start_file)
from workflows.engines.deck_runner import PROJECT_ROOT, run_deck

REFERENCE_DIR = PROJECT_ROOT / "tests" / "reference"
SENSITIVITY_DIR = PROJECT_ROOT / "results" / "reference_sensitivity"
PREDICTION = 0.99        # the two-sided probability of the prediction bound on one draw
MIN_SEEDS = 8
TEST_SEED = 1
DEFAULT_SEEDS = list(range(11, 19))


def prediction_bound(values) -> float:
    """Half-width of the two-sided PREDICTION interval for one new draw from the values' distribution."""
    from scipy import stats

    n = len(values)
    s = float(np.std(values, ddof=1))
    return float(stats.t.ppf(0.5 + PREDICTION / 2, n - 1)) * s * math.sqrt(1 + 1 / n)


def dam_normal(angle_deg: float):
    theta = math.radians(angle_deg)
    return (math.cos(theta), 0.0, -math.sin(theta))


def chute_quantities(out: Path) -> dict:
    from postprocess.impact import Impact
    from postprocess.io.dump import Trajectory
    from postprocess.io.forcefile import read_force_file
    from postprocess.runout import Runout

    dam = Impact(normal=dam_normal(40.0)).run([read_force_file(out / "forces.txt")]).results
    runout = Runout(flow_axis="x", vertical_axis="z", density=3030.0).run(Trajectory([out / "dump.flow"])).results
    return {"peak_dam_force": dam["peak_normal"], "time_of_peak": dam["time_of_peak"],
            "impulse": dam["impulse_normal"], "runout_front": runout["front"], "mu_global": runout["mu_global"],
            "ek_at_half_flow": kinetic_fraction_at(runout["series"], 0.5)}


def kinetic_fraction_at(series: list[dict], fraction: float) -> float:
    """E_k / E_p,initial at FRACTION of the flow's duration, interpolated between frames.

    A mass average in the middle of the flow: it self-averages over the balls
    as no peak force does, so a change of the contact law that moves the
    flow's energy budget (the stiffness's restitution and contact time) shows
    above the seeds' scatter; by time, not frame, so a changed time step
    compares at the same instant.
    """
    times = np.array([row["time"] for row in series])
    at = times[0] + fraction * (times[-1] - times[0])
    return float(np.interp(at, times, [row["ek_over_ep_initial"] for row in series]))


def channel_quantities(out: Path) -> dict:
    from postprocess.impact import Impact
    from postprocess.io.forcefile import read_force_file

    from postprocess.io.dump import Trajectory
    from postprocess.runout import Runout

    plate = Impact(normal=(1.0, 0.0, 0.0)).run([read_force_file(out / "forces.txt")]).results
    # (density: CS4's, the deck's set here; the centre of mass's travel is not chaotic as the peak is)
    runout = Runout(flow_axis="x", vertical_axis="z", density=2650.0).run(Trajectory([out / "dump.flow"])).results
    return {"peak_plate_force": plate["peak_normal"], "time_of_peak": plate["time_of_peak"],
            "impulse": plate["impulse_normal"], "travel_cm": runout["L_cm"]}


def psm_quantities(out: Path) -> dict:
    from workflows.reports.psm_report import summarise

    from postprocess.io.dump import Trajectory
    from postprocess.runout import Runout

    summary = summarise(out)
    peaks = {f"peak_{name}": b["peak_normal"] for name, b in summary["buildings"].items()}
    # (density: CS5's, psm.in's default set)
    runout = Runout(flow_axis="x", vertical_axis="z", density=2970.0).run(Trajectory([out / "dump.flow"])).results
    # (E_k at a quarter of the flow: before the buildings stop the flow, the stiffness's mark on it is largest)
    return {**peaks, "lateral_spread": summary["lateral_spread"], "mu_global": runout["mu_global"],
            "runout_front": runout["front"], "ek_at_quarter_flow": kinetic_fraction_at(runout["series"], 0.25)}


def bidisperse_quantities(out: Path) -> dict:
    from postprocess.io.dump import read_last
    from postprocess.runout import Runout
    from postprocess.segregation import Segregation

    initial, final = read_last(out / "dump.initial"), read_last(out / "dump.final")
    runout = Runout(flow_axis="x", vertical_axis="y").run([initial, final]).results
    gini = Segregation().run([final]).results
    return {"mu_global": runout["mu_global"], "mu_body": runout["mu_body"],
            "runaway_count": runout["runaway_count"], "gini_small": gini["gini_small"]}


def heap_quantities(out: Path, seed: int, extra: dict) -> dict:
    from workflows.checks.validation import heap_angles

    angles = heap_angles(out, seed=seed, **extra)
    return {"angle_free": angles["free"], "angle_retarded": angles["retarded"]}


def drum_quantities(out: Path) -> dict:
    import json

    from postprocess.avalanches import Avalanches
    from postprocess.io.dump import Trajectory

    facts = json.loads((out / "particles.json").read_text())
    result = Avalanches(drum_radius=facts["drum_radius"], drum_log=out / "energy.txt").run(
        Trajectory([out / "dump.drum.zst"])).results
    series = result["series"]
    end = series[-1]["time"]
    rest = [f["surface_angle"] for f in series if f["time"] >= end - 0.2]
    energy = np.loadtxt(out / "energy.txt")
    return {"final_surface_angle": float(np.mean(rest)), "final_com_x": float(energy[-1, 3]),
            "final_com_y": float(energy[-1, 4])}


# scene -> (deck, variables, seed variable, quantities from the run folder); heap runs its own decks
SCENES = {
    "chute": ("decks/chute.in", {"dam": 1, "t_flow": 1.3}, "seed", chute_quantities),
    "channel": ("decks/channel.in", {"angle": 50, "cs": "cs4"}, "seed", channel_quantities),
    "psm": ("decks/psm.in", {"t_flow": 1.6}, "seed", psm_quantities),
    "bidisperse": ("decks/bidisperse.in", {"ratio": 3, "vs": 0.6}, "seed", bidisperse_quantities),
    # the sweeps' preset (area 100 large discs), ~30 s a run: the scale the Table 2 and Fig. 11 rows use
    "bidisperse_small": ("decks/bidisperse.in", {"ratio": 3, "vs": 0.6, "preset": "small"}, "seed",
                         bidisperse_quantities),
    "heap": ("decks/validation/heap.in", {}, "seed", heap_quantities),
    # the clump model, the one tests/reference/drum.yaml was made with
    "drum": ("decks/drum.in", {"shapes": "nonconvex", "model": "clump"}, "seed", drum_quantities),
}
# the release references: one committed fill, draws told apart by a 1e-9 m nudge
SCENES.update(release_scenes())


def measure(scene: str, seed: int, out: Path, extra: dict | None = None, nprocs: int = 1) -> dict:
    deck, variables, seed_variable, quantities = SCENES[scene]
    if scene == "heap":    # two runs (free and retarded rotation), made by workflows.checks.validation
        return {k: float(v) for k, v in quantities(out, seed, extra or {}).items()}
    run_deck(deck, out, {**variables, seed_variable: seed, **(extra or {})}, nprocs=nprocs, timeout=1800)
    return {k: float(v) for k, v in quantities(out).items()}


def make(scene: str, seeds: list[int]) -> Path:
    from importlib import metadata

    deck, variables, seed_variable, _ = SCENES[scene]
    if has_start_file(scene) and not start_file(scene).is_file():
        print(f"{scene}: start written: {make_start(scene)}")
    values = {}
    with tempfile.TemporaryDirectory() as tmp:
        for seed in seeds:
            for name, value in measure(scene, seed, Path(tmp) / f"seed{seed}").items():
                values.setdefault(name, []).append(value)
    quantities = {}
    for name, vals in values.items():
        quantities[name] = {"reference": float(np.mean(vals)), "tolerance": prediction_bound(vals),
                            "scatter": float(np.std(vals, ddof=1)), "values": vals}
    import lammps_plugins

    record = {"deck": deck, "preset": variables.get("preset", "tiny"), "variables": variables,
              "seed_variable": seed_variable,
              "seed": TEST_SEED, "seeds_measured": seeds, "lammps_version": metadata.version("lammps"),
              "plugin_version": metadata.version("granular-avalanches"),
              "git_revision": lammps_plugins._git_revision(), "tree_dirty": _tree_dirty(),
              "made": datetime.date.today().isoformat(),
              "reference_rule": "the mean over the seeds measured",
              "tolerance_rule": f"the two-sided {100 * PREDICTION:g} % prediction bound on one draw: "
                                f"t(n - 1) s sqrt(1 + 1/n) over the n seeds measured (the test seed not among them)",
              **({"start_sha256": start_digest(scene), "start_seed": START_SEED}
                 if has_start_file(scene) else {}),
              "quantities": quantities}
    REFERENCE_DIR.mkdir(parents=True, exist_ok=True)
    path = REFERENCE_DIR / f"{scene}.yaml"
    from postprocess.io.output import write_atomic

    write_atomic(path, yaml.safe_dump(record, sort_keys=False).encode())
    return path


def _tree_dirty() -> bool | None:
    """Whether the run's inputs differ from their commit (None when git cannot say)."""
    import subprocess

    from workflows.sweeps.provenance import tree_dirty

    try:
        return tree_dirty()
    except (OSError, subprocess.SubprocessError):
        return None


def load(scene: str) -> dict:
    """The reference of SCENE; a release reference whose start file has changed is refused."""
    reference = yaml.safe_load((REFERENCE_DIR / f"{scene}.yaml").read_text())
    check_start(scene, reference)
    return reference


def compare(reference: dict, measured: dict) -> list[str]:
    """Lines naming each quantity outside its tolerance (empty when all agree)."""
    faults = []
    for name, q in reference["quantities"].items():
        if name not in measured:
            faults.append(f"{name}: not measured")
            continue
        delta = measured[name] - q["reference"]
        if not abs(delta) <= q["tolerance"]:
            faults.append(f"{name} = {measured[name]:.6g}, reference {q['reference']:.6g} +- "
                          f"{q['tolerance']:.3g} (prediction bound; seeds' sd {q['scatter']:.3g}): off by {delta:+.3g}")
    return faults


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.checks.reference", description=__doc__.splitlines()[0])
    parser.add_argument("action", choices=["make", "check", "sensitivity"])
    parser.add_argument("scenes", nargs="+", choices=sorted(SCENES))
    parser.add_argument("--seeds", nargs="+", type=int, default=DEFAULT_SEEDS)
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time for sensitivity (default 2)")
    args = parser.parse_args(argv)
    if args.action == "make":
        if len(args.seeds) < MIN_SEEDS:
            parser.error(f"a reference needs the scatter of at least {MIN_SEEDS} seeds, got {len(args.seeds)}")
        if TEST_SEED in args.seeds:
            parser.error(f"the test seed {TEST_SEED} must not be one of the seeds measured")
    status = 0
    for scene in args.scenes:
        if args.action == "make":
            print(f"{scene}: {make(scene, args.seeds)}")
            continue
        if args.action == "sensitivity":
            from workflows.checks.reference_sensitivity import sensitivity, write_sensitivity

            text, verdicts = sensitivity(scene, args.jobs)
            print(text)
            print(f"written: {write_sensitivity(scene, text, verdicts)}")
            continue
        reference = load(scene)
        with tempfile.TemporaryDirectory() as tmp:
            faults = compare(reference, measure(scene, reference["seed"], Path(tmp)))
        print(f"{scene}: " + ("agrees" if not faults else "; ".join(faults)))
        status |= bool(faults)
    return status


if __name__ == "__main__":
    sys.exit(main())
