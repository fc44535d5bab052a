"""Study 000's report: analyse the fronts sweeps' runs into results/000_fronts/, draw the
figures, and write docs/study_000.md from those products.

    python -m workflows.reports.fronts_report [--out out/sweeps] [--results results/000_fronts]

Inputs: the runs of workflows/sweeps/fronts_{circular,linear,triangle}_paper.toml
(``make sweep SWEEP=...``). Each run is analysed with its spec's analysis and
parameters; its product (scalars, heads, series; no fields) is written to
``results/000_fronts/<spec>/<label>.json`` with the run's variables and
revision, and the sweep's index.csv beside them, so the committed products
stand behind every number of the report. ``summary.json`` gathers the figures the section quotes; the
section itself is rewritten between its markers in docs/study_000.md.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from postprocess.fits import linear_fit
from postprocess.io.dump import Trajectory
from postprocess.io.output import write_json
from postprocess.registry import ANALYSES
from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish.readme_section import replace_section
from workflows.engines.runinfo import recorded_number
from workflows.sweeps.spec import load_spec

SPECS = {"circular": "fronts_circular_paper", "linear": "fronts_linear_paper",
         "triangle": "fronts_triangle_paper"}
# beyond the study: the linear starter at ten times the study's N, on the tree; made by
#   lmp -in decks/fronts.in -var model 1 -var starter linear -var size medium -var n 20000
#       -var t_end 30 -var method tree -var theta_tree 0.5 -var out out/fronts20k
BEYOND = "fronts20k"
BEGIN, END = "<!-- study 000: begin (workflows/reports/fronts_report.py) -->", "<!-- study 000: end -->"
TRIM = ("velocity_field", "positions", "front", "thickness", "speed")


def finished_runs(spec_name: str, out_root: Path):
    spec = load_spec(PROJECT_ROOT / "workflows" / "sweeps" / f"{spec_name}.toml")
    for point in spec.points:
        run_dir = out_root / spec.name / "runs" / spec.key(point)
        if (run_dir / "run.json").exists():
            yield spec, point, run_dir


def label(point: dict) -> str:
    """starter_size_hi[_seedN]: hi is the deck's default (full) where a spec does not set it."""
    name = f"{point['starter']}_{point['size']}_{point.get('hi', 'full')}"
    return name + (f"_seed{point['seed']}" if "seed" in point else "")


def analyse(spec, run_dir: Path):
    (a,) = spec.analyses
    return ANALYSES[a.name](**a.params).run(Trajectory([run_dir / a.files]))


def frames_at(run_dir: Path, fractions) -> list:
    """The frames at these fractions of a run's dump (1.0: the last), read again for a figure."""
    frames = list(Trajectory([run_dir / "dump.fronts"]))
    return [frames[min(int(f * len(frames)), len(frames) - 1)] for f in fractions]


def product(analysis, record: dict, point: dict) -> dict:
    r = analysis.results
    out = {k: v for k, v in r.items() if k not in TRIM}
    out.update(variables=point, natoms=int(recorded_number(record, "created")),
               git_revision=record.get("git_revision"), deck=record.get("deck"),
               tau=recorded_number(record, "tau"), u0=recorded_number(record, "u0"))
    return out


def _mean(values):
    values = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(values)) if values else None


def summarise_circular(products: dict) -> dict:
    out = {}
    for name, p in products.items():
        heads = sorted(p["heads"], key=lambda h: -h["particles"])
        main = heads[0] if heads else None
        out[p["variables"]["size"]] = {
            "head_count": p["head_count"],
            "head_width_over_a": main["width_over_a"] if main else None,
            "head_thickness_over_a": main["thickness_over_a"] if main else None,
            "circulation_left": p["circulation_left"], "circulation_right": p["circulation_right"],
            "vortex_left": p["vortex_left"], "vortex_right": p["vortex_right"],
            # the rear's speed relative to the centroid, over the centroid's own speed
            "rear_lag": p["rear_speed"] / p["centroid_speed"] if p["rear_speed"] is not None else None,
            "centroid_speed_over_u0": p["centroid_speed"] / p["u0"] if p["centroid_speed"] else None,
            "mean_radius": p["mean_radius"], "run": name}
    return out


def summarise_linear(products: dict) -> dict:
    out, heads = {}, {"full": [], "self": []}
    for name, p in products.items():
        v = p["variables"]
        key = f"{v['size']}_{v.get('hi', 'full')}"
        row = out.setdefault(key, {"growth_rate_per_tau": [], "wavelength_over_a": [], "head_count": [],
                                   "runs": []})
        rate = p["growth_rate"]
        row["growth_rate_per_tau"].append(rate * p["tau"] if rate is not None else None)
        row["wavelength_over_a"].append(p["wavelength"] / p["mean_radius"] if p["wavelength"] else None)
        row["head_count"].append(p["head_count"])
        row["runs"].append(name)
        heads[v.get("hi", "full")] += [(h["particles"], h["width"]) for h in p["heads"]]
    for row in out.values():
        row.update(mean_growth_rate_per_tau=_mean(row["growth_rate_per_tau"]),
                   mean_wavelength_over_a=_mean(row["wavelength_over_a"]),
                   mean_head_count=_mean(row["head_count"]))
    fits = {hi: dict(linear_fit([n for n, _ in pairs], [w for _, w in pairs]), heads=len(pairs))
            for hi, pairs in heads.items()}
    return {"by_size": out, "head_width_fit": fits, "head_pairs": heads}


def summarise_triangle(products: dict) -> dict:
    return {p["variables"]["size"]: {k: p.get(k) for k in ("head_thickness", "tail_thickness", "head_to_tail",
                                                            "speed_peak_behind_front", "peak_over_front",
                                                            "length")}
            | {"run": name} for name, p in products.items()}


def draw(kind: str, runs: dict, figures: Path, summary: dict) -> list[Path]:
    from postprocess import plots

    figures.mkdir(parents=True, exist_ok=True)
    drawn = []
    if kind == "circular" and "circular_medium_full" in runs:
        analysis, _ = runs["circular_medium_full"]
        r = analysis.results
        path = figures / "circular_medium_velocity_field.png"
        plots.velocity_field_plot(r["velocity_field"], r, path, "m",
                                  "circular starter, medium, last frame, frame of the centroid")
        drawn.append(path)
    if kind == "linear" and "linear_medium_full_seed1" in runs:
        analysis, run_dir = runs["linear_medium_full_seed1"]
        snapshots = []
        for frame in frames_at(run_dir, (1 / 3, 2 / 3, 1.0)):
            one = type(analysis)(**analysis._params).run([frame]).results
            snapshots.append((f"t = {frame.time / summary['tau']:.0f} tau", one["positions"], one["front"],
                              one["heads"]))
        path = figures / "linear_medium_front_lines.png"
        plots.front_lines(snapshots, path, "m")
        drawn.append(path)
        pairs = summary["linear"]["head_pairs"]["full"]
        path = figures / "linear_head_width_against_particles.png"
        plots.head_width_fit([n for n, _ in pairs], [w for _, w in pairs],
                             summary["linear"]["head_width_fit"]["full"], path, "m")
        drawn.append(path)
    if kind == "triangle" and "triangle_medium_full" in runs:
        analysis, run_dir = runs["triangle_medium_full"]
        path = figures / "triangle_medium_head_tail.png"
        plots.head_tail_plot(frames_at(run_dir, (1.0,))[0], analysis.results, path, "m", "m/s")
        drawn.append(path)
    return drawn


def _fmt(value, digits=3):
    return "n/a" if value is None else f"{value:.{digits}g}"


def markdown(summary: dict) -> str:
    c, lin, t = summary.get("circular", {}), summary.get("linear", {}), summary.get("triangle", {})
    lines = [BEGIN, "", "## Study 000: measured against the study", "",
             "Generated by `python -m workflows.reports.fronts_report` from `results/000_fronts/` (the runs of "
             "`workflows/sweeps/fronts_*_paper.toml`, ~2000 particles, theta = 45 deg; lengths over the "
             "mean radius a, times over tau = a/U0 of the medium size).", ""]
    if c:
        lines += ["**Circular starter (model I)**: the study finds a single head and a vortex pair "
                  "inside the avalanche for every radius, a linear relation between head thickness and "
                  "width over a, and a stronger push of the rear with larger particles.", "",
                  "| size | heads | head width / a | head thickness / a | circulation left | right | "
                  "centroid speed / U0 | (rear - centroid) / centroid speed |", "|---|---|---|---|---|---|---|---|"]
        for size in ("small", "medium", "large", "mixed"):
            if size in c:
                s = c[size]
                lines.append(f"| {size} | {s['head_count']} | {_fmt(s['head_width_over_a'])} | "
                             f"{_fmt(s['head_thickness_over_a'])} | {_fmt(s['circulation_left'])} | "
                             f"{_fmt(s['circulation_right'])} | {_fmt(s['centroid_speed_over_u0'])} | "
                             f"{_fmt(s['rear_lag'])} |")
        lines.append("")
    if lin:
        lines += ["**Linear starter (model I)**: the study finds the straight front turning wavy with many "
                  "heads, caused by the air drag, and head width linear in the particles per head. "
                  "Control: the same starter with free-draining drag (`hi self`).", "",
                  "| size, interaction | growth rate x tau (seeds) | wavelength / a | heads |", "|---|---|---|---|"]
        for key, row in sorted(lin["by_size"].items()):
            rates = ", ".join(_fmt(r) for r in row["growth_rate_per_tau"])
            lines.append(f"| {key.replace('_', ', ')} | {rates} | {_fmt(row['mean_wavelength_over_a'])} | "
                         f"{_fmt(row['mean_head_count'])} |")
        for hi, fit in lin["head_width_fit"].items():
            lines.append("")
            lines.append(f"Head width against particles per head, `hi {hi}`, {fit['heads']} heads over all "
                         f"sizes and seeds: slope {_fmt(fit['slope'])} m per particle, R^2 = {_fmt(fit['r2'])}.")
        lines.append("")
    if t:
        lines += ["**Triangle (model II)**: the study finds a head-tail structure and along-slope speed "
                  "peaks inside the avalanche.", "",
                  "| size | head thickness / tail thickness | speed peak behind the front (diameters) | "
                  "peak speed / front speed |", "|---|---|---|---|"]
        for size in ("small", "medium", "large", "mixed"):
            if size in t:
                lines.append(f"| {size} | {_fmt(t[size]['head_to_tail'])} | "
                             f"{_fmt(t[size]['speed_peak_behind_front'])} | {_fmt(t[size].get('peak_over_front'))} |")
        lines.append("")
    beyond = summary.get("beyond")
    if beyond:
        fit = beyond["head_fit"]
        lines += [f"**Beyond the study**: the linear starter with {beyond['natoms']} particles (medium, tree "
                  f"0.5, 30 tau, {_fmt(beyond['wall_s'])} s here): {beyond['heads']} heads, wavelength / a "
                  f"{_fmt(beyond['wavelength_over_a'])}, growth rate x tau {_fmt(beyond['growth_rate_per_tau'])}; "
                  f"head width against particles per head: slope {_fmt(fit['slope'])} m per particle, "
                  f"R^2 = {_fmt(fit['r2'])} over {fit['points']} heads "
                  "(`results/000_fronts/beyond/linear_medium_n20000.json`).", ""]
    if summary.get("bench"):
        lines += ["**Speed against error** (`results/000_fronts/bench_fronts_error.txt`, from "
                  "`python bench/bench_fronts_error.py`): the defaults stay at direct with dt x 0.1. "
                  "The longer steps change the linear front little and cost less (the table), but a "
                  "packing at rest blows up at 0.25 (\"Measurements behind deck choices\"); at this N "
                  "on one core the tree gains little over direct.", "", "```",
                  *summary["bench"].strip().splitlines(), "```", ""]
    lines += ["Figures: `results/000_fronts/figures/`.", "", END]
    return "\n".join(lines)


def write_section(readme: Path, text: str) -> None:
    replace_section(readme, text, BEGIN, END)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.reports.fronts_report", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "out" / "sweeps")
    parser.add_argument("--results", type=Path, default=PROJECT_ROOT / "results" / "000_fronts")
    parser.add_argument("--readme", type=Path, default=PROJECT_ROOT / "docs" / "study_000.md")
    args = parser.parse_args(argv)
    summary: dict = {}
    summarisers = {"circular": summarise_circular, "linear": summarise_linear, "triangle": summarise_triangle}
    drawn = []
    for kind, spec_name in SPECS.items():
        products, runs = {}, {}
        for spec, point, run_dir in finished_runs(spec_name, args.out):
            record = json.loads((run_dir / "run.json").read_text())
            analysis = analyse(spec, run_dir)
            name = label(point)
            products[name] = product(analysis, record, point)
            runs[name] = (analysis, run_dir)
            summary.setdefault("tau", products[name]["tau"])
            folder = args.results / spec_name
            folder.mkdir(parents=True, exist_ok=True)
            write_json(folder / f"{name}.json", products[name], sort_keys=True)
        index = args.out / spec_name / "index.csv"
        if index.exists():    # the sweep's own index (variables, scalars, wall time) beside the products
            (args.results / spec_name).mkdir(parents=True, exist_ok=True)
            (args.results / spec_name / "index.csv").write_bytes(index.read_bytes())
        if products:
            summary[kind] = summarisers[kind](products)
            drawn += draw(kind, runs, args.results / "figures", summary)
        print(f"{spec_name}: {len(products)} runs analysed")
    beyond = args.out.parent / BEYOND
    if (beyond / "run.json").exists():
        spec = load_spec(PROJECT_ROOT / "workflows" / "sweeps" / f"{SPECS['linear']}.toml")
        record = json.loads((beyond / "run.json").read_text())
        analysis = analyse(spec, beyond)
        point = {"starter": "linear", "size": "medium", "hi": "full", "n": 20000, "method": "tree 0.5"}
        p = product(analysis, record, point)
        (args.results / "beyond").mkdir(parents=True, exist_ok=True)
        write_json(args.results / "beyond" / "linear_medium_n20000.json", p, sort_keys=True)
        summary["beyond"] = {"heads": p["head_count"], "head_fit": p["head_fit"], "natoms": p["natoms"],
                             "growth_rate_per_tau": p["growth_rate"] * p["tau"] if p["growth_rate"] else None,
                             "wavelength_over_a": p["wavelength"] / p["mean_radius"] if p["wavelength"] else None,
                             "wall_s": record.get("wall_s")}
    if not summary:
        print("fronts_report: no finished runs under", args.out, file=sys.stderr)
        return 1
    bench = args.results / "bench_fronts_error.txt"
    if bench.exists():
        summary["bench"] = bench.read_text()
    write_json(args.results / "summary.json", summary, sort_keys=True)
    write_section(args.readme, markdown(summary))
    print(f"summary {args.results / 'summary.json'}; figures {', '.join(p.name for p in drawn)}; "
          f"section written to {args.readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
