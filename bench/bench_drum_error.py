"""Speed against error for study 002's drum (non-convex mixture, the costliest set).

    python bench/bench_drum_error.py [--np 2] [--count 120] [--stiff] [--only NAME ...] [--reuse] [--table FILE]

A reduced drum measured in this run on this machine: --count particles
(default 120, the study's 178 : 314 ratio) in a drum of radius
0.5 sqrt(count/492) m, the repose
protocol shortened to settle 2 s, rotate 10 s at pi/30, relax 2 s and 3
stop-and-go cycles (ramp 1 s, hold 3.5 s, rest 3 s). Variants of the small
preset's setting (k_scale 0.01, disc radius = spacing = 0.25 R_mean,
restitution 0.3): the stiffness x0.1 (and x1 with --stiff: the study's
Y, ten times the steps of x0.01), the outline spacing 1.5 disc radii (fewer,
bumpier discs: bump height 0.34 r instead of 0.13 r), the restitution 0.6,
the polygon model (-var model polygon: the study's own contact, at the same
k_scale and e), and seeds 2 and 3 of the base setting for the run-to-run
scatter. Runs go
two at a time (--np processes), each on one core.
Prints wall time (the deck's own, run.json), its ratio to the base run's,
phi_R and phi_MS (mean +- sd over the counted avalanches) and their change
from the mean of seeds 1-3 in units of the seeds' scatter of the run means. Results
also go to out/bench/drum_error.json; the table to --table (default
results/002_drum/bench_drum_error.txt, quoted by the study-002 report).
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from postprocess.avalanches import Avalanches  # noqa: E402
from postprocess.io.dump import Trajectory  # noqa: E402
from workflows.engines.deck_runner import DeckError, run_deck  # noqa: E402

DECK = "decks/drum.in"
PROTOCOL = {"shapes": "nonconvex", "preset": "small", "settle": 2, "equilibrate": 10, "relax": 2, "cycles": 3,
            "ramp": 1, "hold": 3.5, "rest": 3}


def scene(count: int) -> dict:
    return {**PROTOCOL, "count": count, "drum_radius": 0.5 * math.sqrt(count / 492)}
BASE = {"k_scale": 0.01, "disc_radius": 0.25, "spacing": 0.25, "e": 0.3, "seed": 1}


def name_of(change: dict) -> str:
    return "base" if not change else "_".join(f"{k}{v}" for k, v in sorted(change.items()))


def measure(change: dict, count: int, out_root: Path, reuse: bool) -> dict:
    out = out_root / f"n{count}" / name_of(change)
    variables = {**scene(count), **BASE, **change}
    if not (reuse and (out / "run.json").is_file()):
        try:
            run_deck(DECK, out, variables, timeout=6 * 3600)
        except DeckError as error:
            reason = next((l for l in reversed(error.output.splitlines()) if "ERROR" in l), "failed")
            return {**change, "failed": reason}
    wall = float(json.loads((out / "run.json").read_text())["wall_s"])
    result = Avalanches(drum_radius=variables["drum_radius"], drum_log=str(out / "energy.txt"),
                        stages=str(out / "stages.txt")).run(Trajectory([out / "dump.drum.zst"])).results
    return {**change, "wall_s": wall, "phi_R": result["angle_of_repose"], "phi_R_sd": result["angle_of_repose_std"],
            "phi_MS": result["angle_of_marginal_stability"],
            "phi_MS_sd": result["angle_of_marginal_stability_std"], "avalanches": result["n_avalanches"]}


def _f(value, digits=3):
    return "-" if value is None else f"{value:.{digits}g}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--np", type=int, default=2, help="runs at a time")
    parser.add_argument("--count", type=int, default=120, help="particles in the reduced drum")
    parser.add_argument("--stiff", action="store_true", help="also the study's stiffness (k_scale 1)")
    parser.add_argument("--only", nargs="+", help="run only these settings (base, seed2, k_scale0.1, ...)")
    parser.add_argument("--reuse", action="store_true", help="report runs already in --out")
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "bench" / "drum_error")
    parser.add_argument("--table", type=Path, default=ROOT / "results" / "002_drum" / "bench_drum_error.txt")
    args = parser.parse_args(argv)
    plan = [{}, {"seed": 2}, {"seed": 3}, {"k_scale": 0.1}, {"spacing": 0.375}, {"e": 0.6}, {"model": "polygon"}]
    if args.stiff:
        plan.insert(1, {"k_scale": 1})
    if args.only:
        plan = [c for c in plan if name_of(c) in args.only or not c]
    with ThreadPoolExecutor(max_workers=max(1, args.np)) as pool:
        rows = list(pool.map(lambda c: measure(c, args.count, args.out, args.reuse), plan))
    base = rows[0]
    if "failed" in base or base["phi_R"] is None:
        print(f"the base run gave no angles: {base}", file=sys.stderr)
        return 1
    seeds = [r for r, c in zip(rows, plan) if set(c) <= {"seed"} and r.get("phi_R") is not None]
    mean_r = statistics.fmean(r["phi_R"] for r in seeds)
    mean_ms = statistics.fmean(r["phi_MS"] for r in seeds)
    sd_r = statistics.stdev([r["phi_R"] for r in seeds]) if len(seeds) > 1 else None
    sd_ms = statistics.stdev([r["phi_MS"] for r in seeds]) if len(seeds) > 1 else None
    lines = [f"drum, {args.count} non-convex-mixture particles, shortened repose protocol (3 cycles); "
             f"seeds 1-3 of the base setting: phi_R {_f(mean_r)} +- {_f(sd_r)} deg, phi_MS {_f(mean_ms)} +- "
             f"{_f(sd_ms)} deg (mean +- sd of the run means); dR, dMS: a run's mean minus the seeds' mean, in sd",
             f"{'setting':<22}{'wall s':>9}{'x base':>8}{'phi_R':>8}{'+-':>6}{'phi_MS':>8}{'+-':>6}"
             f"{'dR/sd':>7}{'dMS/sd':>8}{'aval':>6}"]
    for change, row in zip(plan, rows):
        label = name_of(change)
        if "failed" in row:
            lines.append(f"{label:<22} failed: {row['failed']}")
            continue
        d_r = (row["phi_R"] - mean_r) / sd_r if sd_r and row["phi_R"] is not None else None
        d_ms = (row["phi_MS"] - mean_ms) / sd_ms if sd_ms and row["phi_MS"] is not None else None
        lines.append(f"{label:<22}{row['wall_s']:>9.0f}{row['wall_s'] / base['wall_s']:>8.2f}{_f(row['phi_R']):>8}"
                     f"{_f(row['phi_R_sd'], 2):>6}{_f(row['phi_MS']):>8}{_f(row['phi_MS_sd'], 2):>6}"
                     f"{_f(d_r, 2):>7}{_f(d_ms, 2):>8}{row['avalanches']:>6}")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out.parent / "drum_error.json").write_text(json.dumps(rows, indent=1) + "\n")
    args.table.parent.mkdir(parents=True, exist_ok=True)
    args.table.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
