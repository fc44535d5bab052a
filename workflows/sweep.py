"""Resumable parameter sweeps over a deck: state points, run directories, products, index.

    python -m workflows.sweep SPEC.toml [--jobs N] [--out DIR]
    mpiexec -n K python -m mpi4py.futures -m workflows.sweep SPEC.toml

A spec (TOML) names the deck, its fixed variables, the swept ones (``[grid]``,
a cartesian product, or ``[[points]]``), ``repeats`` (seeds), the preset, the
analyses to run on each finished run and the plots to assemble.

Each state point runs in ``OUT/runs/<hash>/``, the hash being that of the
state point (recorded in ``run.json`` and ``products.json``). A run counts as
done when its ``products.json`` exists; it is written under a temporary name
and renamed, so a killed sweep, started again with the same spec, skips the
finished runs and redoes the half-finished ones. A failed run leaves
``failed.json`` with its log tail and does not stop the others (it is tried
again next time). ``OUT/index.csv`` is rebuilt from the products after every
sweep: one row per state point with its variables, the analyses' scalars,
``wall_s`` and ``status``. The runs read their decks from a copy of ``decks/``
taken when the sweep starts (``OUT/deck_snapshot``): LAMMPS reads a deck while
it runs, so an edit in the working tree would otherwise change or break the
runs in flight (measured: two runs failed on a shifted line). ``--reanalyse`` runs the spec's analyses again on
the finished runs' files (after an analysis gained a key) without running
the deck again.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import io
import itertools
import json
import os
import re
import shutil
import sys
import time
import tomllib
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from workflows.deck_runner import PROJECT_ROOT, DeckError, run_deck
from workflows.runinfo import write_json_atomic


class SpecError(ValueError):
    """A sweep spec that cannot run; the message names the spec and the fault."""


ANALYSES = {"runout": "postprocess.runout:Runout", "segregation": "postprocess.segregation:Segregation",
            "packing": "postprocess.packing:Packing", "fronts": "postprocess.fronts:Fronts",
            "avalanches": "postprocess.avalanches:Avalanches"}
_VARIABLE = re.compile(r"^\s*variable\s+(\S+)\s+(index|string|equal|loop|getenv)\b", re.M)
_INCLUDE = re.compile(r"^\s*include\s+(\S+)", re.M)


def deck_variables(deck: Path) -> set[str]:
    """Names a deck (and the files it includes) defines, i.e. what -var may set."""
    names, seen, todo = set(), set(), [deck]
    while todo:
        path = todo.pop()
        if path in seen or not path.is_file():
            continue
        seen.add(path)
        text = path.read_text(errors="replace")
        names.update(m.group(1) for m in _VARIABLE.finditer(text))
        todo += [PROJECT_ROOT / m.group(1) for m in _INCLUDE.finditer(text) if "$" not in m.group(1)]
    return names


class Spec:
    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            data = tomllib.loads(self.path.read_text())
        except OSError as exc:
            raise SpecError(f"{self.path}: {exc.strerror}") from None
        except tomllib.TOMLDecodeError as exc:
            raise SpecError(f"{self.path}: malformed TOML ({exc})") from None
        self.name = data.get("name") or self.path.stem
        if "deck" not in data:
            raise SpecError(f"{self.path}: missing 'deck'")
        self.deck = PROJECT_ROOT / data["deck"]
        if not self.deck.is_file():
            raise SpecError(f"{self.path}: deck '{data['deck']}' does not exist")
        self.preset = data.get("preset", "tiny")
        if self.preset not in ("tiny", "small", "paper"):
            raise SpecError(f"{self.path}: preset must be tiny, small or paper, got '{self.preset}'")
        self.fixed = dict(data.get("fixed", {}))
        self.repeats = int(data.get("repeats", 1))
        self.seed_variable = data.get("seed_variable", "seed")
        if self.repeats < 1:
            raise SpecError(f"{self.path}: repeats must be >= 1, got {self.repeats}")
        grid, points = data.get("grid"), data.get("points")
        if (grid is None) == (points is None):
            raise SpecError(f"{self.path}: give exactly one of [grid] or [[points]]")
        if grid is not None:
            for key, values in grid.items():
                if not isinstance(values, list) or not values:
                    raise SpecError(f"{self.path}: grid variable '{key}' needs a non-empty list of values")
            if not grid:
                raise SpecError(f"{self.path}: [grid] is empty")
            keys = list(grid)
            points = [dict(zip(keys, combo)) for combo in itertools.product(*(grid[k] for k in keys))]
        elif not points:
            raise SpecError(f"{self.path}: [[points]] is empty")
        self.swept = sorted({k for p in points for k in p})
        known = deck_variables(self.deck)
        for name in list(self.fixed) + self.swept + ([self.seed_variable] if self.repeats > 1 else []):
            if name not in known:
                raise SpecError(f"{self.path}: '{name}' is not a variable of {data['deck']} "
                                f"(it defines: {', '.join(sorted(known))})")
        self.points = []
        for p in points:
            for r in range(self.repeats):
                point = {**self.fixed, **p}
                if self.repeats > 1:
                    point[self.seed_variable] = r + 1
                self.points.append(point)
        self.analyses = list(data.get("analyses", []))
        for a in self.analyses:
            if a.get("name") not in ANALYSES and a.get("name") not in ("result", "impact"):
                raise SpecError(f"{self.path}: unknown analysis '{a.get('name')}' (use result, "
                                f"impact or {', '.join(ANALYSES)})")
            if not a.get("keys"):
                raise SpecError(f"{self.path}: analysis '{a['name']}' needs 'keys' (scalars to index)")
        self.plots = list(data.get("plots", []))

    def key(self, point: dict) -> str:
        blob = json.dumps({"deck": str(self.deck.relative_to(PROJECT_ROOT)), "preset": self.preset,
                           "variables": point}, sort_keys=True)
        return hashlib.sha1(blob.encode()).hexdigest()[:12]


def _analyse(run_dir: Path, analyses: list[dict]) -> dict:
    scalars = {}
    for a in analyses:
        if a["name"] == "result":
            result = json.loads((run_dir / "result.json").read_text())
        elif a["name"] == "impact":    # force files: scalars of the first (or only) obstacle
            from postprocess.forcefile import read_force_file
            from postprocess.impact import Impact

            files = sorted(run_dir.glob(a.get("files", "forces.txt")))
            if not files:
                raise FileNotFoundError(f"{run_dir}: no files match '{a.get('files', 'forces.txt')}'")
            analysis = Impact(**a.get("params", {"normal": [1, 0, 0]}))
            obstacles = analysis.run(read_force_file(p) for p in files).results["obstacles"]
            result = next(iter(obstacles.values()))
        else:
            import importlib

            from postprocess.dump import Trajectory, iter_frames

            module, cls = ANALYSES[a["name"]].split(":")
            analysis = getattr(importlib.import_module(module), cls)(**a.get("params", {}))
            pattern = a.get("files", "dump*")
            files = _files(run_dir, pattern)
            # a list of names is read in the order given; a glob's matches in time order
            frames = (f for path in files for f in iter_frames(path)) if isinstance(pattern, list) \
                else Trajectory(files)
            result = analysis.run(frames).results
        for key in a["keys"]:
            scalars[key] = result[key]
    return scalars


def _files(run_dir: Path, pattern) -> list[Path]:
    """A glob (sorted matches) or a list of names (in the order given: e.g. first and last frames)."""
    if isinstance(pattern, list):
        files = [run_dir / name for name in pattern]
        missing = [str(p) for p in files if not p.exists()]
        if missing:
            raise FileNotFoundError(f"{run_dir}: missing {', '.join(missing)}")
        return files
    files = sorted(run_dir.glob(pattern))
    if not files:
        raise FileNotFoundError(f"{run_dir}: no files match '{pattern}'")
    return files


def snapshot_decks(out: Path) -> Path:
    """A fresh copy of decks/ under OUT/deck_snapshot; the runs of this sweep run from it."""
    root, tmp = out / "deck_snapshot", out / ".deck_snapshot.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(PROJECT_ROOT / "decks", tmp / "decks")
    shutil.rmtree(root, ignore_errors=True)
    os.replace(tmp, root)
    return root


def run_point(deck: str, preset: str, point: dict, run_dir: str, analyses: list[dict], key: str,
              root: str | None = None) -> dict:
    """One task: run the deck in its directory, analyse, write products.json (or failed.json)."""
    run_dir = Path(run_dir)
    products = run_dir / "products.json"
    if products.exists():
        return json.loads(products.read_text())
    if run_dir.exists():    # half-finished before: start clean
        shutil.rmtree(run_dir)
    run_dir.mkdir(parents=True)
    with open(run_dir / "attempts.log", "a") as log:
        log.write(f"{time.strftime('%Y-%m-%dT%H:%M:%S')} start\n")
    start = time.perf_counter()
    record = {"key": key, "variables": point, "preset": preset}
    # a task launched by mpi4py.futures must not hand its PMI environment to lmp
    env_backup = {k: os.environ.pop(k) for k in list(os.environ) if k.startswith(("PMI_", "MPI_LOCALNRANKS", "HYDRA_"))}
    try:
        run_deck(deck, run_dir, {**point, "preset": preset}, timeout=3600, root=root or PROJECT_ROOT)
        record.update(_analyse(run_dir, analyses))
        record.update(status="ok", wall_s=round(time.perf_counter() - start, 3))
        write_json_atomic(products, record)
    except Exception as exc:    # any failure, the analyses' own bugs too, is a failed run, not a lost one
        tail = exc.output[-3000:] if isinstance(exc, DeckError) else f"{type(exc).__name__}: {exc}"
        record.update(status="failed", wall_s=round(time.perf_counter() - start, 3), log_tail=tail)
        write_json_atomic(run_dir / "failed.json", record)
    finally:
        os.environ.update(env_backup)
    return record


def reanalyse(spec: Spec, out: Path) -> int:
    """Analyse the finished runs again with the spec's analyses; returns how many were redone."""
    done = 0
    for point in spec.points:
        products = out / "runs" / spec.key(point) / "products.json"
        if not products.exists():
            continue
        record = json.loads(products.read_text())
        record.update(_analyse(products.parent, spec.analyses))
        write_json_atomic(products, record)
        done += 1
    return done


def _executor(jobs: int):
    try:
        from mpi4py import MPI
        from mpi4py.futures import MPIPoolExecutor

        if MPI.COMM_WORLD.Get_size() > 1 or os.environ.get("MPI4PY_FUTURES_MAX_WORKERS"):
            return MPIPoolExecutor()
    except ImportError:
        pass
    return ProcessPoolExecutor(max_workers=jobs)


def write_index(spec: Spec, out: Path) -> list[dict]:
    rows = []
    for point in spec.points:
        run_dir = out / "runs" / spec.key(point)
        for name in ("products.json", "failed.json"):
            if (run_dir / name).exists():
                record = json.loads((run_dir / name).read_text())
                rows.append(record)
                break
        else:
            rows.append({"key": spec.key(point), "variables": point, "status": "missing"})
    variables = sorted({k for r in rows for k in r["variables"]})
    scalars = [k for a in spec.analyses for k in a["keys"]]
    header = ["key"] + variables + scalars + ["wall_s", "status"]
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(header)
    for r in rows:
        writer.writerow([r["key"]] + [r["variables"].get(v, "") for v in variables]
                        + [r.get(s, "") for s in scalars] + [r.get("wall_s", ""), r["status"]])
    tmp = out / ".index.csv.tmp"
    tmp.write_text(buffer.getvalue())
    os.replace(tmp, out / "index.csv")
    return rows


def make_plots(spec: Spec, rows: list[dict], out: Path) -> list[Path]:
    from postprocess.plots import mu_against

    written = []
    ok = [r for r in rows if r["status"] == "ok"]
    for plot in spec.plots:
        x, y, group = plot["x"], plot["y"], plot.get("group")
        pick = [r for r in ok if x in r["variables"] and y in r]
        if not pick:
            continue
        path = out / plot.get("file", f"{y}_vs_{x}.png")
        mu_against([r["variables"][x] for r in pick], [r[y] for r in pick], x, path,
                   groups=[str(r["variables"].get(group)) for r in pick] if group else None,
                   quantity="mu = H_cm / L_cm" if y == "mu_global" else y, group_name=group)
        written.append(path)
    return written


def run_sweep(spec: Spec, out: Path, jobs: int = 1, progress: bool = True,
              again: bool = False) -> list[dict]:
    from tqdm import tqdm

    out.mkdir(parents=True, exist_ok=True)
    if again:
        reanalyse(spec, out)
    deck = str(spec.deck.relative_to(PROJECT_ROOT))
    todo = [p for p in spec.points if not (out / "runs" / spec.key(p) / "products.json").exists()]
    if todo:
        root = str(snapshot_decks(out))
        with _executor(jobs) as pool:
            futures = [pool.submit(run_point, deck, spec.preset, p, str(out / "runs" / spec.key(p)),
                                   spec.analyses, spec.key(p), root) for p in todo]
            for _ in tqdm(as_completed(futures), total=len(futures), desc=spec.name,
                          disable=not (progress and sys.stderr.isatty())):
                pass
    rows = write_index(spec, out)
    make_plots(spec, rows, out)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="workflows.sweep", description=__doc__.splitlines()[0])
    parser.add_argument("spec", type=Path)
    parser.add_argument("--jobs", type=int, default=1, help="local worker processes (without MPI)")
    parser.add_argument("--out", type=Path, default=None, help="default out/sweeps/<spec name>")
    parser.add_argument("--reanalyse", action="store_true",
                        help="run the analyses again on the finished runs (the deck is not run again)")
    args = parser.parse_args(argv)
    try:
        spec = Spec(args.spec)
    except SpecError as exc:
        print(f"workflows.sweep: {exc}", file=sys.stderr)
        return 2
    out = args.out or PROJECT_ROOT / "out" / "sweeps" / spec.name
    try:
        rows = run_sweep(spec, out, args.jobs, again=args.reanalyse)
    except (OSError, ValueError, KeyError) as exc:     # --reanalyse on a run whose files are gone
        print(f"workflows.sweep: {exc}", file=sys.stderr)
        return 2
    counts = {s: sum(r["status"] == s for r in rows) for s in ("ok", "failed", "missing")}
    print(f"{spec.name}: {counts['ok']} ok, {counts['failed']} failed, {counts['missing']} missing; "
          f"index {out / 'index.csv'}")
    return 0 if counts["failed"] == counts["missing"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
