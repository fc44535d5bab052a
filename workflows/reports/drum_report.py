"""Study 002's report: analyse the drum runs into results/002_drum/, draw the figures, and
write docs/study_002.md's generated section from those products.

    python -m workflows.reports.drum_report [--out out/drum [OUT2 ...]] [--results results/002_drum] [--preset small]
                                            [--keep-products]

Inputs: the repose-protocol runs ``<out>/<preset>_<shapes>/`` of decks/drum.in
(``make study002``: the polygon model into results/002_drum/polygon/;
``make study002-clump``: the clump model into results/002_drum/); several
--out folders hold runs of other seeds (each
run's seed is its run.json's). Each is analysed by postprocess avalanches
with the run's drum radius, its energy log (the drum's omega per frame) and
its stages (avalanches counted from the first stop-and-go cycle). Products:
``<results>/<preset>/<shapes>.json`` for seed 1 and ``<shapes>_seed<k>.json``
for seed k (scalars, the avalanche table, the run's variables, wall time and
revision; no per-frame series), ``index.csv`` (one row per run),
``provenance.json``, ``figures/<shapes>_<preset>[_seed<k>].png`` and
``summary.json`` (the lowest seed's angles per set under ``runs``, every
seed's under ``seeds``, the study's qualitative findings as measured, and
every ``bench_*.txt`` table a benchmark wrote into the results folder).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from postprocess.avalanches import Avalanches
from postprocess.drum_log import read_energy
from postprocess.io.dump import Trajectory
from postprocess.io.output import write_atomic, write_json
from postprocess.plots import drum_avalanches_plot
from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish.readme_section import replace_section

SHAPES = ("round", "convex", "nonconvex")
# section 3.1 of the study (seeds/002_18fc46d6015d74b0.txt)
PUBLISHED = {"round": {"phi_R": 18.7, "phi_MS": 38.42, "phi_MS_sd": 1.49},
             "convex": {"phi_R": 29.3, "phi_MS": 41.38, "phi_MS_sd": 1.9},
             "nonconvex": {"phi_R": 28.8, "phi_MS": 45.14, "phi_MS_sd": 2.26}}
# the make targets whose reports write these results
MAKE_TARGETS = {"results/002_drum": "`make study002-clump`", "results/002_drum/polygon": "`make study002`",
                "results/002_drum/polygon_paper": "`make study002`"}
# each run's quantities kept per seed in summary.json (the scorecard's tests over seeds read them)
SEED_KEYS = ("angle_of_repose", "angle_of_marginal_stability", "n_avalanches", "bulk_slide_share")
BEGIN, END = "<!-- study 002: begin (workflows/reports/drum_report.py) -->", "<!-- study 002: end -->"
INDEX_COLUMNS = ("shapes", "preset", "seed", "status", "angle_of_repose", "angle_of_repose_std",
                 "angle_of_marginal_stability", "angle_of_marginal_stability_std", "n_avalanches",
                 "bulk_slide_share", "wall_s", "grain_discs")


def analyse(run: Path) -> tuple[Avalanches, dict]:
    facts = json.loads((run / "particles.json").read_text())
    analysis = Avalanches(drum_radius=facts["drum_radius"], drum_log=str(run / "energy.txt"),
                          stages=str(run / "stages.txt"))
    analysis.run(Trajectory(sorted(run.glob("dump.drum*"))))
    return analysis, facts


def product(analysis: Avalanches, facts: dict, record: dict) -> dict:
    r = analysis.results
    keep = {k: r[k] for k in analysis.scalars}
    return {**keep, "avalanches": r["avalanches"], "counted_from": r["counted_from"],
            "note": r.get("note"), "particles": facts,
            "run": {k: record.get(k) for k in ("variables", "wall_s", "nprocs", "git_revision",
                                               "lammps_version", "plugin_version")}}


def _gap(a: dict, b: dict, key: str) -> dict:
    """b - a for one angle, in units of the two runs' combined avalanche-to-avalanche scatter."""
    sd = math.hypot(a[f"{key}_std"], b[f"{key}_std"])
    delta = b[key] - a[key]
    return {"difference": delta, "combined_sd": sd, "in_sd": delta / sd if sd > 0 else None}


def findings(p: dict) -> dict:
    """The study's qualitative statements (sections 3.1, 3.5), each as a measured number."""
    out = {}
    have = [s for s in SHAPES if s in p and p[s].get("angle_of_repose") is not None]
    if {"round", "convex", "nonconvex"} <= set(have):
        r, c, n = p["round"], p["convex"], p["nonconvex"]
        out["round_below_nonround_repose"] = {"convex": _gap(r, c, "angle_of_repose"),
                                              "nonconvex": _gap(r, n, "angle_of_repose")}
        out["convex_nonconvex_repose"] = _gap(c, n, "angle_of_repose")
        out["nonconvex_above_convex_stability"] = _gap(c, n, "angle_of_marginal_stability")
    if "round" in p and ("convex" in p or "nonconvex" in p):
        out["bulk_slide_share"] = {s: p[s]["bulk_slide_share"] for s in SHAPES if s in p}
    return out


def seed_differences(over: dict) -> list[str]:
    """The study's comparisons between sets, over each set's seeds: one line each."""
    from workflows.publish.verdicts import Group, welch_p

    lines = []
    for a, b, key, study in (("convex", "nonconvex", "angle_of_marginal_stability", "+3.76"),
                             ("convex", "nonconvex", "angle_of_repose", "-0.5"),
                             ("convex", "round", "angle_of_repose", "-10.6"),
                             ("nonconvex", "round", "angle_of_repose", "-10.1")):
        if a not in over or b not in over:
            continue
        ga, gb = (Group([x for x in over[s].get(key, []) if x is not None]) for s in (a, b))
        if min(ga.n, gb.n) < 2:
            continue
        lines.append(f"- {key.replace('_', ' ')}, {b} minus {a}: {_fmt(gb.mean - ga.mean)} deg "
                     f"(p = {_fmt(welch_p(ga, gb), 2)}; {ga.n} and {gb.n} seeds); the study: {study} deg.")
    return lines or ["- none yet: each set needs two seeds or more."]


def _fmt(value, digits=3):
    return "-" if value is None else f"{value:.{digits}g}"


def markdown(summary: dict) -> str:
    preset = summary["preset"]
    lines = [BEGIN, "", "### Study 002: rotating drum, reproduction", "",
             f"Measured by {summary.get('made_by', '`make study002`')} (`decks/drum.in`, {summary.get('model', 'clump')} "
             f"model, preset `{preset}`, the lowest seed run of each set, repose protocol of section 3.1), analysed by `postprocess "
             f"avalanches`; products in `{summary.get('products', 'results/002_drum/')}`. "
             "phi_R is the mean surface angle at rest after each avalanche of the stop-and-go cycles, "
             "phi_MS the largest 10-frame-mean angle before it; +- is the standard deviation over those "
             "avalanches.", "",
             "| particles | phi_R ours | phi_R study | phi_MS ours | phi_MS study | avalanches | "
             "bulk-slide share | wall time |", "|---|---|---|---|---|---|---|---|"]
    for shape in SHAPES:
        p = summary["runs"].get(shape)
        pub = PUBLISHED[shape]
        if p is None:
            lines.append(f"| {shape} | not run | {pub['phi_R']} | not run | {pub['phi_MS']} +- "
                         f"{pub['phi_MS_sd']} | | | |")
            continue
        lines.append(f"| {shape} | {_fmt(p['angle_of_repose'])} +- {_fmt(p['angle_of_repose_std'], 2)} | "
                     f"{pub['phi_R']} | {_fmt(p['angle_of_marginal_stability'])} +- "
                     f"{_fmt(p['angle_of_marginal_stability_std'], 2)} | {pub['phi_MS']} +- {pub['phi_MS_sd']} | "
                     f"{p['n_avalanches']} | {_fmt(p['bulk_slide_share'], 2)} | "
                     f"{_fmt((p.get('run') or {}).get('wall_s'), 3)} s |")
    f = summary.get("findings", {})
    over = {shape: summary["seeds"][shape] for shape in SHAPES if len(summary.get("seeds", {}).get(shape, {})
                                                                       .get("seeds", [])) > 1}
    if over:
        lines += ["", "Over seeds (mean +- standard error of the seeds' run angles; n seeds):", "",
                  "| particles | seeds | phi_R ours | phi_R study | phi_MS ours | phi_MS study |", "|---|---|---|---|---|---|"]
        for shape, entry in over.items():
            pub = PUBLISHED[shape]
            cells = []
            for key in ("angle_of_repose", "angle_of_marginal_stability"):
                x = [a for a in entry[key] if a is not None]
                if not x:
                    cells.append("-")
                    continue
                mean = sum(x) / len(x)
                se = math.sqrt(sum((a - mean) ** 2 for a in x) / (len(x) - 1) / len(x)) if len(x) > 1 else None
                cells.append(f"{_fmt(mean)} +- {_fmt(se, 2)} ({len(x)})")
            lines.append(f"| {shape} | {', '.join(map(str, entry['seeds']))} | {cells[0]} | {pub['phi_R']} | "
                         f"{cells[1]} | {pub['phi_MS']} +- {pub['phi_MS_sd']} |")
        lines += ["", "Differences over seeds (mean of b's seeds minus a's, two-sided Welch p; "
                  "the scorecard's tests):", ""] + seed_differences(over)
    lines += ["", "The study's findings, as measured (differences in units of the two runs' combined "
              "avalanche-to-avalanche standard deviation):", ""]
    if "round_below_nonround_repose" in f:
        g = f["round_below_nonround_repose"]
        lines.append(f"- round against non-round phi_R: convex {_fmt(g['convex']['difference'])} deg "
                     f"({_fmt(g['convex']['in_sd'], 2)} sd), non-convex {_fmt(g['nonconvex']['difference'])} deg "
                     f"({_fmt(g['nonconvex']['in_sd'], 2)} sd); the study: 10.6 and 10.1 deg.")
        g = f["convex_nonconvex_repose"]
        lines.append(f"- convex against non-convex phi_R: {_fmt(g['difference'])} deg "
                     f"({_fmt(g['in_sd'], 2)} sd); the study: -0.5 deg, \"almost identical\".")
        g = f["nonconvex_above_convex_stability"]
        lines.append(f"- non-convex against convex phi_MS: {_fmt(g['difference'])} deg "
                     f"({_fmt(g['in_sd'], 2)} sd); the study: +3.76 deg.")
    if "bulk_slide_share" in f:
        shares = ", ".join(f"{s} {_fmt(v, 2)}" for s, v in f["bulk_slide_share"].items())
        lines.append(f"- ball-bearing sliding (share of avalanche frames with over half of the filling "
                     f"moving): {shares}; the study sees it for round particles only.")
    lines.append("- fraying of the energy-height cycles with omega (Figs. 4-6): not from these repose runs; "
                 "`make study002-fraying` runs the rotate protocol at the four omegas "
                 "([study_002_fraying.md](study_002_fraying.md)).")
    for name, table in (summary.get("bench") or {}).items():
        lines += ["", f"`{name}.txt` (made by the command on its last line; the scene and settings are in "
                  "that bench's header):", "", "```",
                  *table.strip().splitlines(), "```"]
    if summary.get("kept"):
        lines += ["", "Read from committed products, their runs' folders gone (`--keep-products`): "
                  + "; ".join(summary["kept"]) + "."]
    lines += ["", f"Figures: `{summary.get('products', 'results/002_drum/')}figures/` (Fig. 3, 8, 9, 10 and 4-6 panels per run).", "", END]
    return "\n".join(lines)


def _relative(path: Path) -> str:
    try:
        return str(Path(path).resolve().relative_to(PROJECT_ROOT))
    except ValueError:
        return str(path)


def write_section(readme: Path, text: str) -> None:
    replace_section(readme, text, BEGIN, END)


def _record(run: Path, revision: str | None) -> dict:
    record = json.loads((run / "run.json").read_text())
    return {**record, "git_revision": revision} if revision else record


def kept_products(results: Path, preset: str, have: set) -> list[tuple[str, int, Path, dict]]:
    """The committed products of the sets and seeds that have no finished run: (shape, seed, path, product)."""
    kept = []
    for path in sorted((results / preset).glob("*.json")):
        shape, _, seed = path.stem.partition("_seed")
        if shape not in SHAPES or (seed and not seed.isdigit()):
            continue
        seed = int(seed or 1)
        if (shape, seed) in have:
            continue
        p = json.loads(path.read_text())
        if not isinstance(p.get("run"), dict) or not isinstance(p.get("particles"), dict):
            raise SystemExit(f"drum_report: {path}: not a drum product (no 'run' or 'particles'), cannot keep it")
        print(f"drum_report: {shape}, seed {seed}: kept from {path}", file=sys.stderr)
        kept.append((shape, seed, path, p))
    return kept


def write_index(path: Path, rows: list[dict]) -> None:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=INDEX_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: row.get(k) for k in INDEX_COLUMNS})
    write_atomic(path, buffer.getvalue().encode())


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.reports.drum_report", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, nargs="+", default=[PROJECT_ROOT / "out" / "drum"],
                        help="folders of <preset>_<shapes>/ runs, one per seed")
    parser.add_argument("--results", type=Path, default=PROJECT_ROOT / "results" / "002_drum")
    parser.add_argument("--readme", type=Path, default=PROJECT_ROOT / "docs" / "study_002.md")
    parser.add_argument("--preset", default="small", choices=["tiny", "small", "paper"])
    parser.add_argument("--revision", help="the commit whose decks made the runs, where run.json's "
                                           "git_revision (the launcher's checkout) is not it")
    parser.add_argument("--keep-products", action="store_true",
                        help="a set and seed with no finished run under --out keeps its committed "
                             "product and figure in --results (its run's folder is gone)")
    args = parser.parse_args(argv)
    found = []    # (shape, seed, folder)
    for out in args.out:
        for s in SHAPES:
            folder = out / f"{args.preset}_{s}"
            if not (folder / "run.json").is_file():
                print(f"drum_report: {folder}: not finished, left out", file=sys.stderr)
                continue
            variables = json.loads((folder / "run.json").read_text()).get("variables") or {}
            found.append((s, int(float(variables.get("seed", 1))), folder))
    seen = {}
    for s, seed, folder in found:
        if (s, seed) in seen:
            print(f"drum_report: {folder} and {seen[s, seed]} are both {s}, seed {seed}", file=sys.stderr)
            return 2
        seen[s, seed] = folder
    kept = kept_products(args.results, args.preset, set(seen)) if args.keep_products else []
    found.sort(key=lambda item: (SHAPES.index(item[0]), item[1]))
    # one process per run: each analysis reads ~10,000 frames
    with ProcessPoolExecutor(max_workers=max(1, min(len(found), os.cpu_count() or 1))) as pool:
        analysed = list(pool.map(analyse, [folder for _, _, folder in found]))
    runs, seeds, rows, models = {}, {}, [], set()
    # (shape, seed, run folder or kept product, product, analysis or None)
    made = [(shape, seed, run, product(analysis, facts, _record(run, args.revision)), analysis)
            for (shape, seed, run), (analysis, facts) in zip(found, analysed)]
    made += [(shape, seed, path, p, None) for shape, seed, path, p in kept]
    made.sort(key=lambda item: (SHAPES.index(item[0]), item[1]))
    for shape, seed, run, p, analysis in made:
        facts, record = p["particles"], p["run"]
        runs.setdefault(shape, p)    # the lowest seed's
        entry = seeds.setdefault(shape, {"seeds": [], "runs": [], **{key: [] for key in SEED_KEYS}})
        entry["seeds"].append(seed)
        for key in SEED_KEYS:
            entry[key].append(p.get(key))
        # (a folder of links names the runs themselves)
        entry["runs"].append(str(run.resolve()) if analysis is not None else f"kept: {_relative(run)}")
        models.add(facts.get("model", "clump"))
        suffix = "" if seed == 1 else f"_seed{seed}"
        (args.results / args.preset).mkdir(parents=True, exist_ok=True)
        (args.results / "figures").mkdir(parents=True, exist_ok=True)
        if analysis is not None:    # (a kept product stands as committed, its figure too)
            write_json(args.results / args.preset / f"{shape}{suffix}.json", p, sort_keys=True)
            drum_avalanches_plot(analysis.results, args.results / "figures" / f"{shape}_{args.preset}{suffix}.png",
                                 read_energy(run / "energy.txt"))
        rows.append({**{k: p.get(k) for k in INDEX_COLUMNS}, "shapes": shape, "preset": args.preset,
                     "seed": seed, "status": "ok",
                     # (the polygon model has no discs: its count of convex parts stands there)
                     "wall_s": record.get("wall_s"), "grain_discs": facts.get("grain_discs", facts.get("parts"))})
        print(f"{shape}, seed {seed}: phi_R {_fmt(p['angle_of_repose'])}, "
              f"phi_MS {_fmt(p['angle_of_marginal_stability'])}, {p['n_avalanches']} avalanches")
    if not runs:
        print(f"drum_report: no finished runs under {args.out}", file=sys.stderr)
        return 1
    write_index(args.results / "index.csv", rows)
    summary = {"preset": args.preset, "published": PUBLISHED, "findings": findings(runs),
               "model": "/".join(sorted(models)),
               "products": _relative(args.results) + "/",
               "made_by": MAKE_TARGETS[_relative(args.results)] if _relative(args.results) in MAKE_TARGETS else
                          f"`python -m workflows.reports.drum_report --out {' '.join(_relative(o) for o in args.out)} "
                          f"--results {_relative(args.results)} --preset {args.preset}`",
               "runs": {s: {k: v for k, v in p.items() if k != "avalanches"} for s, p in runs.items()},
               "seeds": seeds}
    if kept:
        summary["kept"] = [f"{s}, seed {seed}: {_relative(path)}, its run at commit {p['run'].get('git_revision')}"
                           for s, seed, path, p in kept]
    # the benchmarks' tables committed beside the products (bench/bench_drum_error.py, bench_polygon_drum.py)
    benches = {path.stem: path.read_text() for path in sorted(args.results.glob("bench_*.txt"))}
    if benches:
        summary["bench"] = benches
    write_json(args.results / "summary.json", summary, sort_keys=True)
    # how the products were made: the command, commit, machine, date and the inputs' blobs
    from workflows.sweeps.provenance import record

    runs_from = {f"{s}, seed {seed}": str(folder.resolve()) for s, seed, folder in found}
    runs_from.update({f"{s}, seed {seed}": f"kept: {_relative(path)} (its run at commit "
                      f"{p['run'].get('git_revision')})" for s, seed, path, p in kept})
    write_json(args.results / "provenance.json", {**record(), "runs": runs_from})
    write_section(args.readme, markdown(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
