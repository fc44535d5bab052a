"""Pictures of the particles themselves at the studies' key moments, for the study pages.

    python -m workflows.reports.study_pictures [--study 000 001 003] [--out docs/img] [--work out/pictures]

Each study's scene runs once at its ``small`` preset (minutes each on two
cores) and its frames are drawn:

* 001: the chute with its dam (CS6, 40 deg, 8000 balls) in plan, in the
  five speed bands, at the frame nearest the dam's force peak, and the
  deposit coloured by height (decks/chute.in, 2 ranks);
* 003: the bidisperse deposit (size ratio 3, v_s 0.3), the discs at their
  size coloured by species (decks/bidisperse.in);
* 000: the circular starter's particles on the slope coloured by speed,
  with the binned velocity field in the avalanche's frame
  (decks/fronts.in, model 1).

Study 002's drum is drawn by the polygon model's own report. The PNGs are
small and committed under docs/img/; each picture's caption on its study
page names the preset and the command.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

from postprocess.flow_snapshot import ChuteOutline, flow_bounds, flow_snapshot  # noqa: E402
from postprocess.fronts import velocity_field  # noqa: E402
from postprocess.impact import Impact  # noqa: E402
from postprocess.io.dump import iter_frames, read_last  # noqa: E402
from postprocess.io.forcefile import read_force_file  # noqa: E402
from postprocess.io.output import save_figure  # noqa: E402
from postprocess.plots import deposit_plan  # noqa: E402
from workflows.checks.chute_metrics import dam_normal  # noqa: E402
from workflows.demo import dam_footprint  # noqa: E402
from workflows.engines.deck_runner import PROJECT_ROOT, run_deck  # noqa: E402
from workflows.engines.runinfo import recorded_number  # noqa: E402

SPECIES_COLOURS = {1: "#d62728", 2: "#1f77b4"}    # bidisperse.in: type 1 large, type 2 small
RERUN = False


def ran(run: Path) -> bool:
    """A finished run in ``run`` (its run.json) is drawn again without rerunning, unless --rerun."""
    return not RERUN and (run / "run.json").exists()


def chute_pictures(work: Path, out: Path, nprocs: int) -> list[Path]:
    import json

    run = work / "001_chute"
    ran(run) or run_deck("decks/chute.in", run, {"preset": "small", "dam": 1}, nprocs=nprocs, timeout=3600)
    record = json.loads((run / "run.json").read_text())
    peak = Impact(normal=dam_normal(recorded_number(record, "angle"))).run(
        [read_force_file(run / "forces.txt")]).results
    frames = list(iter_frames(run / "dump.flow"))
    at_peak = min(frames, key=lambda f: abs(f.time - peak["time_of_peak"]))
    outline = ChuteOutline(0.0, recorded_number(record, "chute_x1"), recorded_number(record, "chute_x2"),
                           recorded_number(record, "chute_xend"), recorded_number(record, "chute_halfw"))
    dam = [dam_footprint(record)]
    flow_path, deposit_path = out / "001_chute_at_force_peak.png", out / "001_chute_deposit.png"
    flow_snapshot(at_peak, flow_path, at_peak.time, recorded_number(record, "v_rest"), flow_bounds([at_peak]),
                  outline, dam)
    deposit_plan(read_last(run / "dump.deposit"), deposit_path, length_unit="m", obstacles=dam)
    return [flow_path, deposit_path]


def discs(ax, frame, colours) -> None:
    d = 2 * np.asarray(frame["radius"], float)
    ax.add_collection(EllipseCollection(d, d, np.zeros(len(d)), units="xy",
                                        offsets=np.column_stack([frame["x"], frame["y"]]),
                                        offset_transform=ax.transData, facecolors=colours, edgecolors="none"))


def bidisperse_picture(work: Path, out: Path) -> list[Path]:
    run = work / "003_bidisperse"
    ran(run) or run_deck("decks/bidisperse.in", run, {"preset": "small", "ratio": 3, "vs": 0.3}, timeout=3600)
    final = read_last(run / "dump.final")
    types = np.asarray(final["type"], int)
    # framed on the body: the discs that rolled far away would shrink it to a line
    x = np.asarray(final["x"], float)
    pad = 2 * float(np.max(final["radius"]))
    x0, x1 = x.min() - pad, np.percentile(x, 90) + 10 * pad
    inside = x <= x1
    y = np.asarray(final["y"], float)[inside]
    fig, ax = plt.subplots(figsize=(10, 3.5))
    discs(ax, final, [SPECIES_COLOURS.get(t, "0.5") for t in types])
    ax.set_xlim(x0, x1)
    ax.set_ylim(min(0.0, y.min()) - pad, y.max() + 4 * pad)
    ax.set_aspect("equal")
    outside = int(np.sum(~inside))
    if outside:
        ax.annotate(f"{outside} discs rolled beyond the frame (to x = {x.max():.0f} m)", (1.0, 0.02),
                    xycoords="axes fraction", ha="right", fontsize=8)
    for t, name in ((1, "large discs"), (2, "small discs")):
        ax.scatter([], [], color=SPECIES_COLOURS[t], label=f"{name} ({int(np.sum(types == t))})")
    ax.legend(fontsize=8, loc="upper right", frameon=False)
    ax.set_title(f"deposit at t = {final.time:.3g} s, size ratio 3, v_s 0.3 (small preset)", fontsize=9)
    ax.set_xlabel("x along the run-out [m]")
    ax.set_ylabel("height [m]")
    path = out / "003_bidisperse_deposit.png"
    save_figure(fig, path)
    plt.close(fig)
    return [path]


def fronts_picture(work: Path, out: Path) -> list[Path]:
    run = work / "000_fronts"
    ran(run) or run_deck("decks/fronts.in", run, {"preset": "small", "model": 1, "starter": "circular",
                                                  "size": "medium"}, timeout=3600)
    last = read_last(run / "dump.fronts")
    x, y, vx, vy = (np.asarray(last[c], float) for c in ("x", "y", "vx", "vy"))
    speed = np.hypot(vx, vy)
    field = velocity_field(x, y, vx, vy, (24, 24))    # (in the frame of the mean velocity)
    fig, ax = plt.subplots(figsize=(6, 6))
    d = 2 * np.asarray(last["radius"], float)
    balls = EllipseCollection(d, d, np.zeros(len(d)), units="xy", offsets=np.column_stack([x, y]),
                              offset_transform=ax.transData, array=speed, cmap="viridis", edgecolors="none")
    ax.add_collection(balls)
    fig.colorbar(balls, ax=ax, label="speed [m/s]")
    ex, ey = np.asarray(field["x_edges"]), np.asarray(field["y_edges"])
    cx, cy = 0.5 * (ex[1:] + ex[:-1]), 0.5 * (ey[1:] + ey[:-1])
    u, v = (np.nan_to_num(np.asarray(field[k], float)) for k in ("u", "v"))
    ax.streamplot(cx, cy, u, v, color="k", linewidth=0.6, density=1.0, arrowsize=0.7)
    pad = 2 * float(d.max())
    ax.set_xlim(x.min() - pad, x.max() + pad)
    ax.set_ylim(y.min() - pad, y.max() + pad)
    ax.set_aspect("equal")
    ax.set_title(f"circular starter at t = {last.time:.3g} s: speed, and the flow in the avalanche's frame",
                 fontsize=9)
    ax.set_xlabel("x across the slope [m]")
    ax.set_ylabel("y down the slope [m]")
    path = out / "000_fronts_circular.png"
    save_figure(fig, path)
    plt.close(fig)
    return [path]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.reports.study_pictures",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--study", nargs="+", default=["000", "001", "003"], choices=["000", "001", "003"])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "docs" / "img")
    parser.add_argument("--work", type=Path, default=PROJECT_ROOT / "out" / "pictures")
    parser.add_argument("--np", type=int, default=2, help="MPI ranks of the chute run (default 2)")
    parser.add_argument("--rerun", action="store_true", help="run the decks again even where --work has them")
    args = parser.parse_args(argv)
    global RERUN
    RERUN = args.rerun
    args.out.mkdir(parents=True, exist_ok=True)
    makers = {"000": lambda: fronts_picture(args.work, args.out),
              "001": lambda: chute_pictures(args.work, args.out, args.np),
              "003": lambda: bidisperse_picture(args.work, args.out)}
    for study in args.study:
        for path in makers[study]():
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
