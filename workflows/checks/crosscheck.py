"""LAMMPS against LIGGGHTS on the study-001 chute with its dam, from the same settled fills.

    python -m workflows.checks.crosscheck [--preset tiny|small] [--seeds 1,2,3] [--jobs 2]
                                   [--out out/crosscheck] [--fresh] [--set NAME=VALUE ...]

(``make crosscheck [PRESET=tiny|small] [SEEDS=1,2,3]``.) For each seed:

1. ``settle``: decks/chute.in fills and settles the cap and writes it
   (``-var settle_only 1 -var start_out seed_S/start.data``);
2. ``lammps``: decks/chute.in from that file with the cross-check's contact
   law: no rotation control (``-var retard 0``: LIGGGHTS cannot load fix
   rotation/retard) and mass-proportional damping (``-var damping_model
   mass_velocity``, the damping LIGGGHTS's hooke/stiffness has);
3. ``liggghts``: decks/liggghts/chute.liggghts from the same file, same law,
   time step, neighbour settings and outputs (``workflows.engines.liggghts_run``);
4. ``lammps_deck``: decks/chute.in from the same file with its own model
   (rotation control on, coefficient-of-restitution damping): a LAMMPS-only
   row, the distance between the cross-checked law and the study's.

Every flow runs on one rank, two or more at a time (``--jobs``), so atom-steps
per second compare like with like. Per engine the table gives the mean and
sample standard deviation over seeds of the peak normal force on the dam, its
time, the normal impulse, runout front, mu_global, deposit width, wall time,
atom-steps per second and the atoms at start and end; then each difference
against the seed-to-seed scatter: d = mean(B) - mean(A), s = sqrt((sd_A^2 +
sd_B^2) / 2) (the pooled scatter of one run), z = d / (s sqrt(2 / n)) (the
difference in standard errors of the difference of two means of n seeds).
|z| > 2 is printed "beyond scatter". Writes OUT/table.md, OUT/table.json and
OUT/provenance.json (command, commit, machine, date, inputs);
finished runs are kept (their run.json), ``--fresh`` redoes them. The runs
read a copy of decks/ taken at the start (OUT/deck_snapshot), as sweeps do.

Exit 0 when the table is written, 1 when a run fails, 2 on bad arguments,
3 when liggghts is missing (``make liggghts``).
"""

from __future__ import annotations

import argparse
import json
import math
import shutil
import statistics
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from postprocess.io.output import write_atomic, write_json
from workflows.engines import liggghts_run
from workflows.checks.chute_metrics import chute_metrics, loop_rate
from workflows.engines.deck_runner import DeckError, run_deck, snapshot_decks
from workflows.engines.runinfo import recorded_number

DECK = "decks/chute.in"
ENGINES = ("lammps", "liggghts", "lammps_deck")
# (engine B, engine A): the rows of differences
COMPARISONS = (("liggghts", "lammps"), ("lammps_deck", "lammps"))
LAMMPS_LAW = {"retard": 0, "damping_model": "mass_velocity"}
DECK_LAW = {"retard": 1, "damping_model": "coeff_restitution"}
METRICS = (
    ("peak_normal_force_N", "peak F_n [N]", 3),
    ("time_of_peak_s", "t_peak [s]", 3),
    ("impulse_normal_Ns", "impulse [N s]", 4),
    ("runout_front_x_m", "runout front x [m]", 3),
    ("mu_global", "mu_global", 4),
    ("deposit_width_m", "deposit width [m]", 3),
    ("wall_s", "wall [s]", 1),
    ("atom_steps_per_s", "atom-steps/s", 0),
    ("atoms_start", "atoms at start", 0),
    ("atoms_end", "atoms at end", 0),
)
SPEED_ONLY = ("wall_s", "atom_steps_per_s", "atoms_start", "atoms_end")


class CrosscheckError(RuntimeError):
    pass


def parse_seeds(text: str) -> list[int]:
    try:
        seeds = [int(s) for s in text.split(",") if s.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"seeds must be comma-separated integers, got {text!r}") from None
    if not seeds or any(s <= 0 for s in seeds) or len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError(f"seeds must be distinct positive integers, got {text!r}")
    return seeds


# variables the cross-check itself sets, or whose LIGGGHTS copy it passes from the LAMMPS run
RESERVED = {"preset", "dam", "seed", "settle_only", "start_out", "start_in", "out", "retard", "damping_model"}
SHARED = ("angle", "cs", "dam_thick", "mu_side", "kn_factor", "wall_kn_factor", "dt_factor", "force_dt",
          "frame_dt", "skin", "binsize", "t_flow")


def parse_setting(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name or not value:
        raise argparse.ArgumentTypeError(f"--set takes NAME=VALUE, got {text!r}")
    if name in RESERVED:
        raise argparse.ArgumentTypeError(f"--set {name}: the cross-check sets {name} itself")
    if name not in SHARED:
        raise argparse.ArgumentTypeError(f"--set {name}: not a variable both chute decks take "
                                         f"({', '.join(SHARED)})")
    return name, value


def _done(folder: Path) -> bool:
    return (folder / "run.json").is_file()


def settle(out: Path, root: Path, preset: str, seed: int, fresh: bool, timeout: float,
           extra: dict | None = None) -> Path:
    folder = out / f"seed_{seed}"
    start = folder / "start.data"
    if fresh or not (start.is_file() and _done(folder / "settle")):
        folder.mkdir(parents=True, exist_ok=True)
        run_deck(DECK, folder / "settle", {**(extra or {}), "preset": preset, "dam": 1, "seed": seed,
                                           "settle_only": 1, "start_out": start}, timeout=timeout, root=root)
    return start


def flow(out: Path, root: Path, preset: str, seed: int, engine: str, fresh: bool, timeout: float,
         extra: dict | None = None) -> Path:
    folder = out / f"seed_{seed}" / engine
    if _done(folder) and not fresh:
        return folder
    start = out / f"seed_{seed}" / "start.data"
    common = {**(extra or {}), "preset": preset, "dam": 1, "start_in": start}
    if engine == "lammps":
        run_deck(DECK, folder, {**common, **LAMMPS_LAW}, timeout=timeout, root=root)
    elif engine == "lammps_deck":
        run_deck(DECK, folder, {**common, **DECK_LAW}, timeout=timeout, root=root)
    else:
        # the LAMMPS run's time step and neighbour settings, so that both integrate alike
        lammps = json.loads((out / f"seed_{seed}" / "lammps" / "run.json").read_text())
        shared = {n: lammps["variables"][n].split()[-1] for n in SHARED}
        liggghts_run.run({**{k: str(v) for k, v in common.items()}, **shared, "out": str(folder)},
                         timeout=timeout, root=root)
        dt_lammps = recorded_number(lammps, "dt")
        dt_liggghts = recorded_number(json.loads((folder / "run.json").read_text()), "dt")
        if not math.isclose(dt_lammps, dt_liggghts, rel_tol=1e-9):
            raise CrosscheckError(f"seed {seed}: time steps differ: LAMMPS {dt_lammps}, LIGGGHTS {dt_liggghts}")
    return folder


def measure(folder: Path, start: Path) -> dict:
    record = json.loads((folder / "run.json").read_text())
    angle, dt = recorded_number(record, "angle"), recorded_number(record, "dt")
    density = recorded_number(record, "cs_density")
    metrics = chute_metrics(folder, angle, density, dt)
    metrics.pop("_dam_series")
    log = folder / ("log.liggghts" if record.get("engine") == "liggghts" else "log.lammps")
    rate = loop_rate(log)
    metrics.update(wall_s=record["wall_s"], atom_steps_per_s=rate["atom_steps_per_s"],
                   atoms_start=liggghts_run.data_file_atoms(start), atoms_end=metrics.pop("atoms_deposit"))
    return metrics


def _stats(values: list[float]) -> tuple[float, float | None]:
    mean = statistics.fmean(values)
    return mean, (statistics.stdev(values) if len(values) > 1 else None)


def compare(per_engine: dict[str, list[dict]]) -> dict:
    """Mean and sd per engine and metric; each comparison's d, pooled s and z."""
    summary = {"engines": {}, "comparisons": {}}
    for engine, runs in per_engine.items():
        summary["engines"][engine] = {
            key: dict(zip(("mean", "sd"), _stats([r[key] for r in runs]))) for key, _, _ in METRICS}
    for b, a in COMPARISONS:
        rows = {}
        n = len(per_engine[a])
        for key, _, _ in METRICS:
            if key in ("atoms_start",):
                continue
            sa, sb = summary["engines"][a][key], summary["engines"][b][key]
            d = sb["mean"] - sa["mean"]
            row = {"d": d, "relative": d / sa["mean"] if sa["mean"] else None, "s": None, "z": None,
                   "beyond_scatter": None}
            if sa["sd"] is not None and sb["sd"] is not None and key not in SPEED_ONLY:
                s = math.sqrt((sa["sd"] ** 2 + sb["sd"] ** 2) / 2)
                row["s"] = s
                if s > 0:
                    row["z"] = d / (s * math.sqrt(2 / n))
                    row["beyond_scatter"] = abs(row["z"]) > 2
            rows[key] = row
        rows["speed_ratio"] = (summary["engines"][b]["atom_steps_per_s"]["mean"]
                               / summary["engines"][a]["atom_steps_per_s"]["mean"])
        summary["comparisons"][f"{b}-{a}"] = rows
    return summary


def _fmt(value, digits) -> str:
    if value is None:
        return "-"
    return f"{value:.{digits}f}" if digits else f"{value:,.0f}"


def table_markdown(summary: dict, preset: str, seeds: list[int]) -> str:
    engines = list(summary["engines"])
    lines = [f"Cross-check, study-001 chute with dam, preset `{preset}`, seeds {', '.join(map(str, seeds))} "
             f"(mean +- sd over seeds; every run on one rank)", ""]
    lines.append("| quantity | " + " | ".join(engines) + " | " + " | ".join(
        f"{c}: d (z)" for c in summary["comparisons"]) + " |")
    lines.append("|---" * (1 + len(engines) + len(summary["comparisons"])) + "|")
    for key, label, digits in METRICS:
        cells = []
        for engine in engines:
            st = summary["engines"][engine][key]
            cells.append(_fmt(st["mean"], digits) + ("" if st["sd"] is None else f" +- {_fmt(st['sd'], digits)}"))
        for rows in summary["comparisons"].values():
            row = rows.get(key)
            if row is None:
                cells.append("")
                continue
            text = f"{row['d']:+.{max(digits, 3) if digits else 0}f}"
            if row["relative"] is not None:
                text += f" ({100 * row['relative']:+.1f} %)"
            if row["z"] is not None:
                text += f", z {row['z']:+.1f}" + (" **beyond scatter**" if row["beyond_scatter"] else "")
            cells.append(text)
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    lines.append("")
    for name, rows in summary["comparisons"].items():
        lines.append(f"- speed {name.replace('-', ' / ')}: {rows['speed_ratio']:.2f}x the atom-steps per second")
    lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.checks.crosscheck", description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="small", choices=["tiny", "small"])
    parser.add_argument("--seeds", type=parse_seeds, default=[1, 2, 3], help="comma-separated (default 1,2,3)")
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time, each on one rank (default 2)")
    parser.add_argument("--out", type=Path, default=Path("out/crosscheck"))
    parser.add_argument("--fresh", action="store_true", help="redo finished runs")
    parser.add_argument("--timeout", type=float, default=7200, help="limit per run [s]")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", type=parse_setting,
                        help="a decks/chute.in variable for every run (kn_factor, angle, cs, ...); "
                             "LIGGGHTS takes it from the LAMMPS run")
    args = parser.parse_args(argv)
    extra = dict(args.set)
    if args.jobs < 1:
        parser.error(f"--jobs must be >= 1, got {args.jobs}")
    try:
        liggghts_run.liggghts_executable()
    except liggghts_run.RunError as error:
        print(f"crosscheck: {error}", file=sys.stderr)
        return error.code
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    if args.fresh:
        for seed in args.seeds:
            shutil.rmtree(out / f"seed_{seed}", ignore_errors=True)
    # the runs read a copy of decks/ taken now: editing a deck meanwhile does not reach them
    root = snapshot_decks(out)
    try:
        with ThreadPoolExecutor(args.jobs) as pool:
            starts = dict(zip(args.seeds, pool.map(
                lambda s: settle(out, root, args.preset, s, args.fresh, args.timeout, extra), args.seeds)))
            # LIGGGHTS takes the LAMMPS run's dt and neighbour settings: LAMMPS first, per seed
            first = [(s, e) for s in args.seeds for e in ("lammps", "lammps_deck")]
            list(pool.map(lambda se: flow(out, root, args.preset, se[0], se[1], args.fresh, args.timeout, extra),
                          first))
            list(pool.map(lambda s: flow(out, root, args.preset, s, "liggghts", args.fresh, args.timeout, extra),
                          args.seeds))
        per_engine = {e: [measure(out / f"seed_{s}" / e, starts[s]) for s in args.seeds] for e in ENGINES}
    except (DeckError, liggghts_run.RunError, CrosscheckError) as error:
        print(f"crosscheck: {error}", file=sys.stderr)
        return 1
    summary = compare(per_engine)
    summary.update(preset=args.preset, seeds=args.seeds,
                   runs={e: {str(s): r for s, r in zip(args.seeds, runs)} for e, runs in per_engine.items()})
    text = table_markdown(summary, args.preset, args.seeds)
    write_json(out / "table.json", summary)
    write_atomic(out / "table.md", text.encode())
    # how the table was made: the command, commit (dirty or not), machine, date, the inputs' blobs
    from workflows.sweeps.provenance import record

    write_json(out / "provenance.json", {**record(), "preset": args.preset, "seeds": args.seeds,
                                         "settings": dict(args.set)})
    print(text)
    print(f"crosscheck: {out / 'table.md'}, {out / 'table.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
