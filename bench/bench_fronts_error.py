"""Speed against error of study 000's linear starter (decks/fronts.in, ~2000 particles).

All rows in one run, on one rank each: ``method direct`` at dt_factor 0.1
(the deck's default, the baseline), ``tree`` at THETA 0.3, 0.5, 0.7 at the
same step, and direct at dt_factor 0.5 and 0.25 (past the deck's dtcheck,
so run with dtcheck 0.5) and 0.05 (half the default). For each: wall time
and its ratio to the baseline, and the change against the baseline in the
final front position (over a), the dominant wavelength (over a) and the
head count (postprocess fronts, detrend 0.05 m, edge 0.1), the front
compared at the baseline's last time. A row whose run
blew up (a non-finite or runaway velocity) says so.

    python bench/bench_fronts_error.py [--t-end 10] [--preset paper]
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from postprocess.fronts import Fronts  # noqa: E402
from postprocess.io.dump import Trajectory  # noqa: E402
from workflows.engines.deck_runner import DeckError, run_deck  # noqa: E402

ROWS = [("direct, dt x 0.1 (baseline)", {"dt_factor": 0.1}),
        ("direct, dt x 0.05", {"dt_factor": 0.05}),
        ("direct, dt x 0.25", {"dt_factor": 0.25, "dtcheck": 0.5}),
        ("direct, dt x 0.5", {"dt_factor": 0.5, "dtcheck": 0.5}),
        ("tree 0.3", {"method": "tree", "theta_tree": 0.3}),
        ("tree 0.5", {"method": "tree", "theta_tree": 0.5}),
        ("tree 0.7", {"method": "tree", "theta_tree": 0.7})]


def measure(out: Path, variables: dict) -> dict:
    start = time.perf_counter()
    try:
        run_deck("decks/fronts.in", out, variables, timeout=3600)
    except DeckError as exc:
        return {"wall_s": time.perf_counter() - start, "failed": exc.output.strip().splitlines()[-1]}
    wall = time.perf_counter() - start
    frames = list(Trajectory([out / "dump.fronts"]))
    last = frames[-1]
    speeds = np.hypot(last["vx"], last["vy"])
    blown = not np.all(np.isfinite(speeds)) or speeds.max() > 100 * np.median(np.hypot(frames[1]["vx"],
                                                                                      frames[1]["vy"]))
    r = Fronts(detrend=0.05, edge=0.1).run([last]).results
    # the front's position against time, to compare rows at one time (their last frames differ
    # by up to a frame interval)
    track = [(f.time, Fronts(detrend=0.05, edge=0.1).run([f]).results["front_mean"]) for f in frames[-3:]]
    return {"wall_s": wall, "blown": bool(blown), "front": r["front_mean"], "wavelength": r["wavelength"],
            "heads": r["head_count"], "a": r["mean_radius"], "time": last.time, "track": track}


def front_at(m: dict, time: float) -> float:
    times, fronts = zip(*m["track"])
    return float(np.interp(time, times, fronts))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-end", type=float, default=10.0, help="run length in tau (default 10)")
    parser.add_argument("--preset", default="paper", choices=["tiny", "small", "paper"])
    parser.add_argument("--size", default="mixed")
    args = parser.parse_args(argv)
    base = {"model": 1, "starter": "linear", "size": args.size, "preset": args.preset, "t_end": args.t_end}
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (name, extra) in enumerate(ROWS):
            results.append((name, measure(Path(tmp) / f"row{k}", {**base, **extra})))
            print(f"  ran {name}: {results[-1][1]['wall_s']:.1f} s", flush=True)
    ref = results[0][1]
    print(f"\nlinear starter, {args.size}, preset {args.preset}, t_end {args.t_end} tau; "
          f"changes against '{results[0][0]}'")
    print(f"{'row':<30} {'wall s':>8} {'x base':>7} {'d front/a':>10} {'d lambda/a':>11} {'d heads':>8}")
    for name, m in results:
        ratio = m["wall_s"] / ref["wall_s"]
        if "failed" in m or m.get("blown"):
            why = m.get("failed", "velocities ran away (unstable step)")
            print(f"{name:<30} {m['wall_s']:>8.1f} {ratio:>7.2f}  {why}")
            continue
        dl = (m["wavelength"] - ref["wavelength"]) / ref["a"] if m["wavelength"] and ref["wavelength"] else math.nan
        d_front = (front_at(m, ref["time"]) - ref["front"]) / ref["a"]
        print(f"{name:<30} {m['wall_s']:>8.1f} {ratio:>7.2f} {d_front:>10.3g} "
              f"{dl:>11.3g} {m['heads'] - ref['heads']:>8d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
