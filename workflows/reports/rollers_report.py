"""Study 003: where the rolled-away discs come from, in a few small runs (issue 37, step 1).

    python -m workflows.reports.rollers_report [--out results/003_bidisperse/rollers] [--work out/rollers]

Runs decks/bidisperse.in at ``small`` (seed 1, init mixed) for the cases of
CASES with a frame every t* = 1, finds each roller's departure
(postprocess/rollers.py) and writes summary.json and three figures: the
count of discs outside the body against time, where they left (front,
foot, surface), and their spin ratio |omega| r / |v| at departure and at the
end. A finished run in --work is analysed again without rerunning.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from postprocess.io.dump import iter_frames  # noqa: E402
from postprocess.io.output import save_figure, write_json  # noqa: E402
from postprocess.rollers import departures  # noqa: E402
from workflows.engines.deck_runner import PROJECT_ROOT, run_deck  # noqa: E402

CASES = {"ratio 5, v_s 0.05": {"ratio": 5, "vs": 0.05}, "ratio 5, v_s 0.2": {"ratio": 5, "vs": 0.2},
         "ratio 1.5, v_s 0": {"ratio": 1.5, "vs": 0.0}}
RUN = {"preset": "small", "seed": 1, "init": "mixed", "frame_dt": 1}


def analyse(work: Path) -> dict:
    results = {}
    for label, variables in CASES.items():
        run = work / label.replace(" ", "").replace(",", "_")
        if not (run / "run.json").exists():
            run_deck("decks/bidisperse.in", run, {**RUN, **variables}, timeout=3600)
        found = departures(list(iter_frames(run / "dump.flow")))
        n = len(np.asarray(next(iter_frames(run / "dump.flow"))["id"]))
        results[label] = {**found, "discs": n, "variables": {**RUN, **variables}}
    return results


def figures(results: dict, out: Path) -> list[Path]:
    paths = []
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, r in results.items():
        ax.plot(r["series"]["time"], r["series"]["outside_body"], label=f"{label} ({r['discs']} discs)")
    ax.set_xlabel("t* = t sqrt(g / d_s)")
    ax.set_ylabel("discs outside the main body")
    ax.legend(fontsize=8)
    paths.append(out / "rollers_count.png")
    save_figure(fig, paths[-1])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    places = ("front", "foot", "surface")
    width = 0.8 / len(results)
    for k, (label, r) in enumerate(results.items()):
        ax.bar(np.arange(3) + k * width, [r["by_place"][p] for p in places], width, label=label)
    ax.set_xticks(np.arange(3) + width * (len(results) - 1) / 2, places)
    ax.set_ylabel("rollers that left there")
    ax.legend(fontsize=8)
    paths.append(out / "rollers_where.png")
    save_figure(fig, paths[-1])
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5), sharey=True)
    bins = np.linspace(0, 1.5, 31)
    for label, r in results.items():
        for ax, key in zip(axes, ("spin_ratio", "spin_ratio_end")):
            values = [e[key] for e in r["events"] if np.isfinite(e[key])]
            ax.hist(np.clip(values, 0, 1.5), bins, histtype="step", label=label)
    axes[0].set_title("at departure", fontsize=9)
    axes[1].set_title("at the end", fontsize=9)
    for ax in axes:
        ax.set_xlabel("|omega| r / |v| (1: rolling without slip)")
    axes[0].set_ylabel("rollers")
    axes[1].legend(fontsize=7)
    paths.append(out / "rollers_spin.png")
    save_figure(fig, paths[-1])
    plt.close(fig)
    return paths


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.reports.rollers_report",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "results" / "003_bidisperse" / "rollers")
    parser.add_argument("--work", type=Path, default=PROJECT_ROOT / "out" / "rollers")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    results = analyse(args.work)
    write_json(args.out / "summary.json", results)
    for path in figures(results, args.out):
        print(path)
    for label, r in results.items():
        spins = [e["spin_ratio_end"] for e in r["events"] if np.isfinite(e["spin_ratio_end"])]
        print(f"{label}: {r['rollers']} of {r['discs']} discs roll away; left at {r['by_place']}; "
              f"spin ratio at the end median {np.median(spins) if spins else float('nan'):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
