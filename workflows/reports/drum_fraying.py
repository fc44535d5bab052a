"""Study 002's cycles against the drum's speed: the rotate protocol at Table 1's four omega.

    python -m workflows.reports.drum_fraying --out out/drum_polygon/fraying [--preset small]
        [--results results/002_drum/polygon_fraying] [--readme docs/study_002_fraying.md]

Inputs: runs ``<out>/<preset>_<shapes>_omega<N>/`` of ``decks/drum.in -var
protocol rotate -var omega pi/N``, for N in 20, 30, 50 and 70 (Table 1). Each
holds 5 turns after the settle, as in the study. ``make study002-fraying``
makes them. Each run is measured by postprocess.drum_cycles on one (h, E)
grid per set, shared by its four speeds: the cycles' occupied cells (the
grid's perplexity over the avalanching rows), E's 99th percentile and h's
spread. Products: ``<results>/fraying.json``, ``provenance.json`` and
``figures/cycles_<preset>.png`` (E against h, one panel per set and speed,
as the study's Fig. 4). The generated section of the readme goes between
its markers.

One seed per speed: the rows are single runs. The study's words are set
beside the measured trend (Spearman's rank correlation of each measure with
omega over the four speeds), and no agreement is claimed.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from postprocess.drum_cycles import cycle_measures, rotation_rows, shared_grid
from postprocess.drum_log import read_energy, read_stages
from postprocess.io.output import write_json
from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish.readme_section import replace_section

SHAPES = ("round", "convex", "nonconvex")
DIVISORS = (70, 50, 30, 20)    # omega = pi / N, slowest first (Table 1)
MEASURES = ("occupied_cells", "e_trans_p99", "com_y_spread")
# section 3.2 of the study (seeds/002_18fc46d6015d74b0.txt): what each measure should do as omega rises
STUDY_SAYS = {"occupied_cells": "rises: the cycles fray out, from few discrete paths to a continuous variation",
              "e_trans_p99": "\"expand along the energy axis\", though \"the total range of energy and height "
                             "variation is not affected\"",
              "com_y_spread": "not affected"}
BEGIN, END = "<!-- study 002 fraying: begin (workflows/reports/drum_fraying.py) -->", "<!-- study 002 fraying: end -->"


def find_runs(out: Path, preset: str) -> dict:
    """{(shapes, N): folder} for every finished run under OUT."""
    found = {}
    for shape in SHAPES:
        for n in DIVISORS:
            folder = out / f"{preset}_{shape}_omega{n}"
            if (folder / "run.json").is_file():
                variables = json.loads((folder / "run.json").read_text()).get("variables") or {}
                omega = float(str(variables.get("omega", "nan")).split()[0])
                if not math.isclose(omega, math.pi / n, rel_tol=1e-9):
                    raise ValueError(f"{folder}: omega is {omega}, not pi/{n}")
                if variables.get("protocol") != "rotate":
                    raise ValueError(f"{folder}: protocol {variables.get('protocol')}, not rotate")
                found[shape, n] = folder
            else:
                print(f"drum_fraying: {folder}: not finished, left out", file=sys.stderr)
    return found


def spearman(xs, ys) -> float | None:
    """Spearman's rank correlation; None for fewer than 3 points or a measure that does not vary."""
    if len(xs) < 3 or len(set(ys)) == 1:
        return None
    from scipy import stats

    return float(stats.spearmanr(xs, ys).statistic)


def _turns(folder: Path) -> float:
    variables = json.loads((folder / "run.json").read_text()).get("variables") or {}
    return float(str(variables.get("turns", "nan")).split()[0])


def read_runs(found: dict) -> tuple[dict, dict]:
    """Each run's energy log and the mask of its rotation's rows, read once for the measures and the figure."""
    logs = {key: read_energy(folder / "energy.txt") for key, folder in found.items()}
    rows = {key: rotation_rows(logs[key], read_stages(found[key] / "stages.txt")) for key in found}
    return logs, rows


def measure(found: dict, logs: dict, rows: dict) -> dict:
    sets = {}
    for shape in SHAPES:
        keys = [(shape, n) for n in DIVISORS if (shape, n) in found]
        if not keys:
            continue
        grid = shared_grid([(logs[k], rows[k]) for k in keys])
        runs = {f"pi/{n}": {"omega": math.pi / n, "turns": _turns(found[shape, n]),
                            **cycle_measures(logs[shape, n], rows[shape, n], grid), "run": str(found[shape, n])}
                for _, n in keys}
        omegas = [r["omega"] for r in runs.values()]
        sets[shape] = {"runs": runs, "trend_with_omega": {m: spearman(omegas, [r[m] for r in runs.values()])
                                                          for m in MEASURES}}
    return sets


def markdown(sets: dict, preset: str, products: str) -> str:
    turns = sorted({r["turns"] for entry in sets.values() for r in entry["runs"].values()})
    lines = [BEGIN, "", f"Preset {preset}, seed 1, {' or '.join(f'{t:g}' for t in turns)} turns per speed "
             "(the study: 5; `make study002-fraying`). Single runs: "
             "one seed per speed, so no row claims agreement. Occupied cells: the perplexity of the (h, E) "
             "grid over the avalanching rows (postprocess/drum_cycles.py).", "",
             "| set | omega | occupied cells | E_trans p99 [J] | h spread [m] | avalanching share |",
             "|---|---|---|---|---|---|"]
    for shape, entry in sets.items():
        for label, r in entry["runs"].items():
            lines.append(f"| {shape} | {label} | {r['occupied_cells']:.1f} | {r['e_trans_p99']:.4g} | "
                         f"{r['com_y_spread']:.4g} | {r['avalanching_share']:.3f} |")
    lines += ["", "Spearman's rank correlation with omega over the speeds run (1: rises with every step), "
              "and what the study says:", "", "| measure | " + " | ".join(sets) + " | the study |",
              "|---" * (len(sets) + 2) + "|"]
    for m in MEASURES:
        cells = [("-" if sets[s]["trend_with_omega"][m] is None else f"{sets[s]['trend_with_omega'][m]:+.2f}")
                 for s in sets]
        lines.append(f"| {m} | " + " | ".join(cells) + f" | {STUDY_SAYS[m]} |")
    lines += ["", f"Products: `{products}` (fraying.json, figures/cycles_{preset}.png).", "", END]
    return "\n".join(lines)


def plot(logs: dict, rows: dict, sets: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(sets), len(DIVISORS), figsize=(3.2 * len(DIVISORS), 2.6 * len(sets)),
                             squeeze=False, sharey="row")
    for row, shape in enumerate(sets):
        for col, n in enumerate(DIVISORS):
            ax = axes[row][col]
            if (shape, n) not in logs:
                ax.set_axis_off()
                continue
            log, mask = logs[shape, n], rows[shape, n]
            ax.plot(log.com_y[mask], log.e_trans[mask], lw=0.3)
            ax.set_title(f"{shape}, omega = pi/{n}", fontsize=8)
            ax.set_xlabel("h [m]", fontsize=7)
            if col == 0:
                ax.set_ylabel("E_trans [J]", fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.reports.drum_fraying",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "out" / "drum_polygon" / "fraying")
    parser.add_argument("--preset", default="small", choices=["tiny", "small", "paper"])
    parser.add_argument("--results", type=Path, default=PROJECT_ROOT / "results" / "002_drum" / "polygon_fraying")
    parser.add_argument("--readme", type=Path, default=PROJECT_ROOT / "docs" / "study_002_fraying.md")
    args = parser.parse_args(argv)
    try:
        found = find_runs(args.out, args.preset)
        if not found:
            print(f"drum_fraying: no finished runs under {args.out}", file=sys.stderr)
            return 1
        logs, rows = read_runs(found)
        sets = measure(found, logs, rows)
    except ValueError as error:
        print(f"drum_fraying: {error}", file=sys.stderr)
        return 2
    from workflows.sweeps.provenance import record

    args.results.mkdir(parents=True, exist_ok=True)
    write_json(args.results / "fraying.json", {"preset": args.preset, "sets": sets}, sort_keys=True)
    write_json(args.results / "provenance.json", {**record(), "runs": {f"{s}, pi/{n}": str(f.resolve())
                                                                      for (s, n), f in found.items()}})
    plot(logs, rows, sets, args.results / "figures" / f"cycles_{args.preset}.png")
    try:
        products = str(args.results.resolve().relative_to(PROJECT_ROOT)) + "/"
    except ValueError:
        products = str(args.results) + "/"
    replace_section(args.readme, markdown(sets, args.preset, products), BEGIN, END)
    print(markdown(sets, args.preset, products))
    return 0


if __name__ == "__main__":
    sys.exit(main())
