"""Speed against error for study 003's bidisperse avalanche (ratio 3, v_s = 0.6).

    python bench/bench_bidisperse_error.py [--preset small] [--np 2] [--seeds 3] [--jobs 1]

Runs, in this run and on this machine: the loading stiffness k_L at the
study's value (1.7e5 rho d_s^2 g) and /10 and /100, dt = t_c/10 and t_c/25,
Walton-Braun against hooke with damping coeff_restitution 0.2, and the
seeds 1..N at the cheapest Walton-Braun setting for the run-to-run scatter.
Prints wall time (the deck's own, from run.json), mu_global = H_cm/L_cm and
mu_body (the same for the deposit's main body, without the discs that rolled
away: postprocess/deposit.py), their changes against the stiffest, finest
run in units of their scatter over seeds, and the deepest bed overlap of the
deposit (the study keeps overlaps under 0.1 d_s). Results also go to
out/bench/bidisperse_error.json, and the table to
results/003_bidisperse/bench_bidisperse_error.md (--table), which `make
scorecard` copies into docs/study_003.md. --jobs N runs N decks
at a time (each on --np ranks): wall times then share the machine.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from postprocess.io.dump import read_last  # noqa: E402
from postprocess.runout import Runout  # noqa: E402
from workflows.publish.committed_table import write_table  # noqa: E402
from workflows.engines.deck_runner import DeckError, run_deck  # noqa: E402

DECK = "decks/bidisperse.in"
POINT = {"ratio": 3, "vs": 0.6}


def deepest_bed_overlap(frame) -> float:
    th = math.radians(30)
    gap = np.minimum(frame["y"], frame["x"] * math.sin(th) + frame["y"] * math.cos(th)) - frame["radius"]
    return float(max(0.0, -gap.min()))


def measure(preset: str, nprocs: int, out_root: Path, reuse: bool = False, **variables) -> dict:
    """One run; its wall time is the deck's own (run.json). A run that fails is a row too."""
    name = "_".join(f"{k}{v}" for k, v in sorted(variables.items()))
    out = out_root / name
    if not (reuse and (out / "run.json").is_file()):
        try:
            run_deck(DECK, out, {**POINT, "preset": preset, **variables}, nprocs=nprocs, timeout=7200)
        except DeckError as error:
            reason = next((l for l in reversed(error.output.splitlines()) if l.startswith("ERROR")), "failed")
            return {**variables, "failed": reason}
    record = json.loads((out / "run.json").read_text())
    wall = float(record["wall_s"])
    initial, final = read_last(out / "dump.initial"), read_last(out / "dump.final")
    runout = Runout(flow_axis="x", vertical_axis="y").run([initial, final]).results
    return {**variables, "wall_s": wall, "git_revision": record.get("git_revision"),
            "mu_global": runout.mu_global, "mu_body": runout.mu_body,
            "runaway_count": runout.runaway_count, "bed_overlap_final": deepest_bed_overlap(final),
            "t_end": final.time}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="small", choices=["tiny", "small", "paper"])
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "bench" / "bidisperse_error")
    parser.add_argument("--reuse", action="store_true", help="report runs already in --out instead of rerunning them")
    parser.add_argument("--jobs", type=int, default=1, help="decks run at a time (default 1)")
    parser.add_argument("--table", type=Path, default=ROOT / "results" / "003_bidisperse" / "bench_bidisperse_error.md")
    args = parser.parse_args(argv)
    if args.jobs < 1 or args.np < 1:
        parser.error("--jobs and --np must be >= 1")
    plan = [dict(kL=1, dt_factor=25), dict(kL=1, dt_factor=10), dict(kL=0.1, dt_factor=25),
            dict(kL=0.1, dt_factor=10), dict(kL=0.01, dt_factor=10),
            dict(kL=0.1, dt_factor=10, contact="hooke")]
    plan += [dict(kL=0.1, dt_factor=10, seed=s) for s in range(2, args.seeds + 1)]

    def one(variables: dict) -> dict:
        row = measure(args.preset, args.np, args.out, args.reuse, **variables)
        print(f"  {variables}: {row.get('wall_s', row.get('failed'))}", flush=True)
        return row

    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(one, plan))
    ok = [r for r in rows if "failed" not in r]
    if not ok or "failed" in rows[0]:
        print(f"the reference run failed: {rows[0]}", file=sys.stderr)
        return 1
    ref = ok[0]
    seeds = [r for r in ok if r.get("kL") == 0.1 and r.get("dt_factor") == 10
             and r.get("contact", "walton_braun") == "walton_braun"]
    scatter = {m: float(np.std([r[m] for r in seeds], ddof=1)) if len(seeds) > 1 else math.nan
               for m in ("mu_global", "mu_body")}
    caption = (f"bidisperse ratio 3, v_s 0.6, {args.preset} preset, {args.np} ranks, {args.jobs} decks at a time; "
               f"reference = first row; seed scatter (std over {len(seeds)} seeds at k_L/10, t_c/10): "
               f"mu_global {scatter['mu_global']:.4f}, mu_body {scatter['mu_body']:.4f}")
    table = ["| contact | k_L factor | dt = t_c / | seed | wall [s] | speed-up | mu_global | d / scatter "
             "| mu_body | d / scatter | rolled away | bed overlap / d_s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "failed" in r:
            table.append(f"| {r.get('contact', 'walton_braun')} | {r['kL']:g} | {r['dt_factor']} | {r.get('seed', 1)} "
                         f"| failed: {r['failed']} |")
            continue
        cells = [f"{r[m]:.4f} | {(r[m] - ref[m]) / scatter[m]:+.2f}" for m in ("mu_global", "mu_body")]
        table.append(f"| {r.get('contact', 'walton_braun')} | {r['kL']:g} | {r['dt_factor']} | {r.get('seed', 1)} "
                     f"| {r['wall_s']:.1f} | {ref['wall_s'] / r['wall_s']:.2f} | {cells[0]} | {cells[1]} "
                     f"| {r['runaway_count']} | {r['bed_overlap_final']:.3f} |")
    print(f"\n{caption}\n" + "\n".join(table), flush=True)
    command = (f"python bench/bench_bidisperse_error.py --preset {args.preset} --np {args.np} "
               f"--seeds {args.seeds} --jobs {args.jobs}")
    write_table(args.table, caption, table, command, [r["git_revision"] for r in ok if r.get("git_revision")])
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out.parent / "bidisperse_error.json").write_text(json.dumps({"rows": rows, "scatter": scatter}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
