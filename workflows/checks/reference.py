"""Scene reference values with tolerances from seed scatter (tests/reference/<scene>.yaml).

    python -m workflows.checks.reference make SCENE [SCENE ...] [--seeds 1 2 3]   # regenerate, with provenance
    python -m workflows.checks.reference check SCENE                                # run the reference seed, compare

In the spirit of LAMMPS's unittest YAML files: each file holds the deck,
its variables, the seeds measured and the one the test runs, the LAMMPS and
plugin versions and the git revision that made it, and per quantity its
reference value (the mean over the seeds), the values of every seed, their
standard deviation and the tolerance, two standard deviations (a change that
moves a quantity by more than twice the seeds' scatter is a physics change).
The reference is the seeds' mean, not the test seed's own value: a change at
round-off (an equivalent region, another summation order) sends a chaotic
flow along a new path, a new draw from the seeds' distribution, and against
an outlying seed's own value such a draw fails with no physics changed (the
PSM's peak_middle: seed 1 at +1 sd).
tests/scenes/test_reference_values.py runs each deck at its test seed and
compares. A commit that regenerates a file must say why physics moved.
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

from workflows.engines.deck_runner import PROJECT_ROOT, run_deck

REFERENCE_DIR = PROJECT_ROOT / "tests" / "reference"
TOLERANCE_SCATTERS = 2.0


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
            "impulse": dam["impulse_normal"], "runout_front": runout["front"], "mu_global": runout["mu_global"]}


def channel_quantities(out: Path) -> dict:
    from postprocess.impact import Impact
    from postprocess.io.forcefile import read_force_file

    plate = Impact(normal=(1.0, 0.0, 0.0)).run([read_force_file(out / "forces.txt")]).results
    return {"peak_plate_force": plate["peak_normal"], "time_of_peak": plate["time_of_peak"]}


def psm_quantities(out: Path) -> dict:
    from workflows.reports.psm_report import summarise

    summary = summarise(out)
    peaks = {f"peak_{name}": b["peak_normal"] for name, b in summary["buildings"].items()}
    return {**peaks, "lateral_spread": summary["lateral_spread"]}


def bidisperse_quantities(out: Path) -> dict:
    from postprocess.io.dump import read_last
    from postprocess.runout import Runout
    from postprocess.segregation import Segregation

    initial, final = read_last(out / "dump.initial"), read_last(out / "dump.final")
    runout = Runout(flow_axis="x", vertical_axis="y").run([initial, final]).results
    gini = Segregation().run([final]).results
    return {"mu_global": runout["mu_global"], "mu_body": runout["mu_body"],
            "runaway_count": runout["runaway_count"], "gini_small": gini["gini_small"]}


def heap_quantities(out: Path, seed: int) -> dict:
    from workflows.checks.validation import heap_angles

    angles = heap_angles(out, seed=seed)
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
    "drum": ("decks/drum.in", {"shapes": "nonconvex"}, "seed", drum_quantities),
}


def measure(scene: str, seed: int, out: Path) -> dict:
    deck, variables, seed_variable, quantities = SCENES[scene]
    if scene == "heap":    # two runs (free and retarded rotation), made by workflows.checks.validation
        return {k: float(v) for k, v in quantities(out, seed).items()}
    run_deck(deck, out, {**variables, seed_variable: seed}, timeout=1800)
    return {k: float(v) for k, v in quantities(out).items()}


def make(scene: str, seeds: list[int]) -> Path:
    from importlib import metadata

    deck, variables, seed_variable, _ = SCENES[scene]
    values = {}
    with tempfile.TemporaryDirectory() as tmp:
        for seed in seeds:
            for name, value in measure(scene, seed, Path(tmp) / f"seed{seed}").items():
                values.setdefault(name, []).append(value)
    quantities = {}
    for name, vals in values.items():
        scatter = float(np.std(vals, ddof=1)) if len(vals) > 1 else 0.0
        quantities[name] = {"reference": float(np.mean(vals)), "tolerance": TOLERANCE_SCATTERS * scatter,
                            "scatter": scatter, "values": vals}
    import lammps_plugins

    record = {"deck": deck, "preset": variables.get("preset", "tiny"), "variables": variables,
              "seed_variable": seed_variable,
              "seed": seeds[0], "seeds_measured": seeds, "lammps_version": metadata.version("lammps"),
              "plugin_version": metadata.version("granular-avalanches"),
              "git_revision": lammps_plugins._git_revision(),
              "made": datetime.date.today().isoformat(),
              "reference_rule": "the mean over the seeds measured",
              "tolerance_rule": f"{TOLERANCE_SCATTERS:g} x the standard deviation over the seeds measured",
              "quantities": quantities}
    REFERENCE_DIR.mkdir(parents=True, exist_ok=True)
    path = REFERENCE_DIR / f"{scene}.yaml"
    from postprocess.io.output import write_atomic

    write_atomic(path, yaml.safe_dump(record, sort_keys=False).encode())
    return path


def load(scene: str) -> dict:
    return yaml.safe_load((REFERENCE_DIR / f"{scene}.yaml").read_text())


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
                          f"{q['tolerance']:.3g} (2 x seed scatter {q['scatter']:.3g}): off by {delta:+.3g}")
    return faults


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.checks.reference", description=__doc__.splitlines()[0])
    parser.add_argument("action", choices=["make", "check"])
    parser.add_argument("scenes", nargs="+", choices=sorted(SCENES))
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3])
    args = parser.parse_args(argv)
    status = 0
    for scene in args.scenes:
        if args.action == "make":
            if len(args.seeds) < 3:
                parser.error("a reference needs the scatter of at least 3 seeds")
            print(f"{scene}: {make(scene, args.seeds)}")
            continue
        reference = load(scene)
        with tempfile.TemporaryDirectory() as tmp:
            faults = compare(reference, measure(scene, reference["seed"], Path(tmp)))
        print(f"{scene}: " + ("agrees" if not faults else "; ".join(faults)))
        status |= bool(faults)
    return status


if __name__ == "__main__":
    sys.exit(main())
