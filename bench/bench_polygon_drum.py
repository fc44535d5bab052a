"""Speed of study 002's polygon drum against its clump drum, at the same preset and time step.

    python bench/bench_polygon_drum.py [--preset small] [--shapes round convex nonconvex]
                                       [--settle 1.5] [--turns 0.02] [--table FILE]

For each set, the clump model (-var model clump) runs first: the rotate
protocol shortened to `settle` s of drop and `turns` turns at pi/30. The
polygon model (-var model polygon) then runs the same protocol at the clump
run's time step (-var dt_study, which the polygon model takes as given),
once for each clipping order of its overlap (-var clip ordered, the
default, and facing; lammps_plugins/doc/pair_polygon_area.rst). All on one
core, one after the other, in this run on this machine. The
round set is not the same particle in the two models: the polygon model's
are 32-gons (the study's), the clump model's one disc each (its default
round_model disc).

Prints per run: the time step, steps, the loop's wall time (the sum of
LAMMPS's "Loop time" over the deck's runs), particle-steps per second
(the set's particles, not the wall's atoms, times steps over that time),
its ratio polygon / clump, and the loop's breakdown by LAMMPS's sections
(Pair, Neigh, Comm, Output, Modify, Other), in % of the loop. The table also
goes to --table.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from workflows.engines.deck_runner import run_deck  # noqa: E402

DECK = "decks/drum.in"
CLIP_ORDERS = ("ordered", "facing")
SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
LOOP = re.compile(r"^Loop time of (\S+) on \d+ procs for (\d+) steps with \d+ atoms", re.M)


def loop_breakdown(output: str) -> dict:
    """Loop seconds, steps and seconds per section, summed over every run of one deck's screen output."""
    total = {"loop_s": 0.0, "steps": 0, **{s: 0.0 for s in SECTIONS}}
    for match in LOOP.finditer(output):
        total["loop_s"] += float(match.group(1))
        total["steps"] += int(match.group(2))
        block = output[match.end():match.end() + 2000]
        for section in SECTIONS:
            row = re.search(rf"^{section}\s*\|\s*(\S+)\s*\|\s*(\S+)", block, re.M)
            if row:    # avg time: the second column ("Other" has only the average)
                total[section] += float(row.group(2) if section != "Other" else row.group(1))
    if not total["steps"]:
        raise RuntimeError("no 'Loop time' line in the deck's output")
    return total


def run_model(model: str, shapes: str, args, out_root: Path, dt: float | None, clip: str | None = None) -> dict:
    variables = {"model": model, "shapes": shapes, "preset": args.preset, "protocol": "rotate",
                 "settle": args.settle, "turns": args.turns, "seed": 1, "checkpoint_every": 0}
    if dt is not None:
        variables["dt_study"] = repr(dt)
    if clip is not None:
        variables["clip"] = clip
    label = model if clip is None else f"{model} {clip}"
    run = run_deck(DECK, out_root / f"{shapes}_{label.replace(' ', '_')}", variables, timeout=6 * 3600)
    # run.json gives an equal-style variable as its formula and its value
    step = float(json.loads((run.out / "run.json").read_text())["variables"]["dt"].split()[-1])
    particles = json.loads((run.out / "particles.json").read_text())["count"]
    return {"model": label, "shapes": shapes, "dt": step, "particles": particles, **loop_breakdown(run.output)}


def row(r: dict, base: dict) -> str:
    rate = r["particles"] * r["steps"] / r["loop_s"]
    ratio = rate / (base["particles"] * base["steps"] / base["loop_s"])
    parts = " ".join(f"{100 * r[s] / r['loop_s']:6.1f}" for s in SECTIONS)
    return (f"{r['shapes']:10s} {r['model']:16s} {r['dt']:9.3g} {r['steps']:7d} {r['loop_s']:8.1f} "
            f"{rate:10.4g} {ratio:6.2f}  {parts}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="small", choices=["tiny", "small", "paper"])
    parser.add_argument("--shapes", nargs="+", default=["round", "convex", "nonconvex"],
                        choices=["round", "convex", "nonconvex"])
    parser.add_argument("--settle", type=float, default=1.5, help="drop time, s")
    parser.add_argument("--turns", type=float, default=0.02, help="turns of the drum at pi/30 after the drop")
    parser.add_argument("--table", type=Path, help="also write the table here")
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "bench" / "polygon_drum")
    args = parser.parse_args(argv)
    if args.settle <= 0 or args.turns <= 0:
        parser.error("--settle and --turns must be > 0")

    lines = [f"drum at preset {args.preset}: settle {args.settle} s, then {args.turns} turns at pi/30; "
             "one core each, clump first, then polygon (each clip order) at the clump run's dt",
             f"{'set':10s} {'model':16s} {'dt s':>9s} {'steps':>7s} {'loop s':>8s} {'p-steps/s':>10s} "
             f"{'x clump':>6s}  " + " ".join(f"{s:>6s}" for s in SECTIONS) + "  (% of loop)"]
    print("\n".join(lines), flush=True)
    for shapes in args.shapes:
        clump = run_model("clump", shapes, args, args.out, None)
        polygons = [run_model("polygon", shapes, args, args.out, clump["dt"], clip) for clip in CLIP_ORDERS]
        for r in (clump, *polygons):
            lines.append(row(r, clump))
            print(lines[-1], flush=True)
    lines.append("(python bench/bench_polygon_drum.py " + " ".join(argv if argv is not None else sys.argv[1:]) + ")")
    if args.table:
        args.table.parent.mkdir(parents=True, exist_ok=True)
        args.table.write_text("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
