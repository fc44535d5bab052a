"""The README's main job: the chute of study 001 with its dam, post-processed.

``python -m workflows.demo`` (what ``make demo`` runs) runs ``decks/chute.in``
with ``-var dam 1`` at the ``small`` preset on two ranks, then writes into
``out/demo/``:

* ``dam_force.png``  normal and shear force on the dam's front face against
  time (study 001, eq. 4 and Fig. 8);
* ``deposit_map.png`` plan view of the last frame, coloured by height;
* ``snapshots/``     plan views of the flow every ``snap_dt`` (0.25 s) in the
  studies' five speed bands (Fig. 5), framed on the flow, with the chute's
  walls, its bed breaks and the dam drawn, a legend of the bands and the
  time (postprocess/flow_snapshot.py), named by time;
* ``summary.json``   peak forces, impulse, runout and run time.

It prints where these are. Exit 1 when the deck fails (its log tail is
printed), 2 on bad arguments.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import sys
import time
from pathlib import Path

from postprocess.flow_snapshot import ChuteOutline, flow_bounds, flow_snapshot
from postprocess.io.dump import iter_frames, read_last
from postprocess.io.output import write_json
from postprocess.plots import deposit_plan, force_time
from workflows.checks.chute_metrics import chute_metrics
from workflows.engines.deck_runner import DeckError, run_deck
from workflows.engines.runinfo import recorded_number

DECK = "decks/chute.in"


def dam_footprint(record: dict) -> tuple:
    """The dam's footprint in plan (decks/include/bed_block.in): its upstream face
    at block_x, block_len along the bed (inclined by its rotation), block_wid across."""
    x0, length, phi = (recorded_number(record, n) for n in ("block_x", "block_len", "phi_dam_region"))
    y, width = recorded_number(record, "block_y"), recorded_number(record, "block_wid")
    return ("dam", x0, x0 + length * math.cos(phi), y - width / 2, y + width / 2)


def render_snapshots(run_dir: Path, dest: Path, record: dict, obstacles) -> list[Path]:
    """The flow's frames nearest each multiple of snap_dt, drawn in plan and framed on the flow."""
    snap_dt, v_rest = recorded_number(record, "snap_dt"), recorded_number(record, "v_rest")
    frames = list(iter_frames(run_dir / "dump.flow"))
    times = [f.time for f in frames]
    nearest = {min(range(len(frames)), key=lambda k: abs(times[k] - k_snap * snap_dt))
               for k_snap in range(int(times[-1] / snap_dt + 0.5) + 1)}
    picked = [frames[k] for k in sorted(nearest)]
    outline = ChuteOutline(x_top=0.0, x_arc=recorded_number(record, "chute_x1"),
                           x_runout=recorded_number(record, "chute_x2"),
                           x_end=recorded_number(record, "chute_xend"),
                           half_width=recorded_number(record, "chute_halfw"))
    bounds = flow_bounds(frames)
    dest.mkdir(parents=True, exist_ok=True)
    for old in dest.glob("snap_t*"):
        old.unlink()
    written = []
    for frame in picked:
        target = dest / f"snap_t{frame.time:06.3f}s.png"
        flow_snapshot(frame, target, frame.time, v_rest, bounds, outline, obstacles)
        written.append(target)
    return written


def variable_value(record: dict, name: str) -> str:
    """Value of a deck variable in run.json (equal-style ones read "formula value")."""
    return str(record["variables"][name]).split()[-1]


def summarise(run_dir: Path, out: Path) -> dict:
    record = json.loads((run_dir / "run.json").read_text())
    angle, density, dt = (recorded_number(record, n) for n in ("angle", "cs_density", "dt"))
    metrics = chute_metrics(run_dir, angle, density, dt)
    force_time({"dam": metrics.pop("_dam_series")}, out / "dam_force.png", force_unit="N", time_unit="s")
    metrics.pop("atoms_deposit")
    deposit_plan(read_last(run_dir / "dump.deposit"), out / "deposit_map.png", length_unit="m",
                 obstacles=[dam_footprint(record)])
    snapshots = render_snapshots(run_dir, out / "snapshots", record, [dam_footprint(record)])
    return {
        "deck": DECK,
        "variables": {k: variable_value(record, k) for k in ("preset", "angle", "cs", "dam", "nballs", "dt")},
        "ranks": record.get("nprocs"),
        "run_wall_s": record.get("wall_s"),
        **metrics,
        "snapshots": [str(p) for p in snapshots],
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.demo", description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="small", choices=["tiny", "small", "paper"])
    parser.add_argument("--np", type=int, default=2, help="MPI ranks (default 2)")
    parser.add_argument("--out", type=Path, default=Path("out/demo"))
    parser.add_argument("--timeout", type=float, default=1800, help="deck time limit [s]")
    args = parser.parse_args(argv)
    if args.np < 1:
        parser.error(f"--np must be >= 1, got {args.np}")

    out = args.out.resolve()
    run_dir = out / "run"
    if run_dir.exists():
        shutil.rmtree(run_dir)
    out.mkdir(parents=True, exist_ok=True)
    print(f"running {DECK} -var preset {args.preset} -var dam 1 on {args.np} rank(s) ...", flush=True)
    start = time.perf_counter()
    try:
        run_deck(DECK, run_dir, {"preset": args.preset, "dam": 1}, nprocs=args.np, timeout=args.timeout)
    except DeckError as error:
        print(f"demo: {error}", file=sys.stderr)
        return 1
    elapsed = time.perf_counter() - start
    summary = summarise(run_dir, out)
    summary["demo_wall_s"] = time.perf_counter() - start
    write_json(out / "summary.json", summary)
    print(f"deck finished in {elapsed:.0f} s; peak normal force on the dam "
          f"{summary['peak_normal_force_N']:.3g} N at t = {summary['time_of_peak_s']:.3f} s; "
          f"runout front at x = {summary['runout_front_x_m']:.2f} m")
    print(f"  force plot    {out / 'dam_force.png'}")
    print(f"  deposit map   {out / 'deposit_map.png'}")
    print(f"  snapshots     {out / 'snapshots'} ({len(summary['snapshots'])} PNG)")
    print(f"  summary       {out / 'summary.json'}")
    print(f"  run folder    {run_dir} (forces.txt, dump.flow, dump.deposit, log.lammps, run.json)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
