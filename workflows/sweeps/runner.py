"""Resumable parameter sweeps over a deck, in two stages: run, then analyse.

    python -m workflows.sweeps.runner SPEC.toml [--jobs N] [--out DIR] [--reanalyse]
    mpiexec -n K python -m mpi4py.futures -m workflows.sweeps.runner SPEC.toml

The spec (workflows/sweeps/spec.py) is checked whole before any run. Each
state point runs in ``OUT/runs/<hash>/``, the hash being that of the state
point. Each stage has its own product, written under a temporary name and
renamed, as in the ``row`` workflow tool:

* **ran**: the deck's own ``run.json`` (it is the last thing a deck writes).
  A folder without it is a run that was killed, stopped or failed: one that
  holds a checkpoint (``checkpoint/index.json``, decks/include/checkpoint.in)
  goes on from it with ``-var resume 1``; any other is cleared and run
  again. A folder with ``run.json`` is never deleted. ``segments`` in the
  index counts the deck runs that made each result (1: not resumed).
* **analysed**: ``products.json`` (the spec's scalars, ``wall_s`` of the
  deck run, ``status``). A failed analysis leaves ``failed.json`` (stage
  ``analyse``, the error) beside the run's files, and the next sweep
  analyses that run again without running its deck.

A failed deck run leaves ``failed.json`` (stage ``run``, the log tail) and
does not stop the others. ``OUT/index.csv`` is rebuilt after every sweep:
one row per state point with its variables, the analyses' scalars,
``wall_s`` and ``status``; a spec's ``results`` folder (under results/)
receives a copy, the committed product the scorecard reads. The runs read their decks from a copy of
``decks/`` taken when the sweep starts (``OUT/deck_snapshot``): LAMMPS reads
a deck while it runs, so an edit in the working tree would otherwise reach
the runs in flight. ``--reanalyse`` runs the analyses again on every run
that ran (after an analysis gained a key), recording failures the same way.
SIGTERM or Ctrl-C ends the sweep with its workers and their deck runs
(mpirun, the LAMMPS ranks): nothing is left running, and the next sweep
resumes the interrupted runs from their checkpoints. ``--max-wall-s S``
gives each deck run what is left of S seconds from the sweep's start as
``-var max_wall_s``: a run that reaches it checkpoints and stops (status
``missing`` in the index), no new run starts in the last minute, and the
next sweep carries on, as a batch job's next task does (README, "Long runs").
``--task I/N`` runs only the points whose place in the spec is I modulo N,
one task of a job array; the index always lists every point.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from contextlib import contextmanager
from pathlib import Path

from postprocess.io.output import write_atomic, write_csv, write_json
from postprocess.registry import ANALYSES
from workflows.engines.deck_runner import PROJECT_ROOT, DeckError, end_running_decks, run_deck, snapshot_decks
from workflows.sweeps.spec import AnalysisSpec, Spec, SpecError, load_spec

__all__ = ["Spec", "SpecError", "analyse_run", "load_spec", "main", "run_point", "run_sweep"]


def analyse_run(run_dir: Path, analyses: list[AnalysisSpec]) -> dict:
    """The spec's scalars from one finished run's files."""
    scalars = {}
    for a in analyses:
        cls = ANALYSES[a.name]
        files = _files(run_dir, a.files)
        options = {"given_order": isinstance(a.files, list)}
        analysis = cls(**a.params)
        result = analysis.run(cls.open_inputs(files, options, a.params)).results
        for key in a.keys:
            if key not in result:
                raise KeyError(f"{a.name} gave no '{key}' for {run_dir.name}")
            scalars[a.prefix + key] = result[key]
    return scalars


def _files(run_dir: Path, pattern) -> list[Path]:
    """A glob's matches, or a list of names (in the order given: e.g. first and last frames)."""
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


# the deck's exit status when -var max_wall_s stopped it after a checkpoint (decks/include/checkpoint_run.in;
# 75 is EX_TEMPFAIL of sysexits.h: a temporary stop, to be run again)
STOPPED_FOR_TIME = 75
# no deck run starts with less than this left of --max-wall-s
MIN_WALL_S = 60.0


def _resumable(run_dir: Path) -> bool:
    from workflows.engines.checkpoint import load_index

    try:
        index = load_index(run_dir)
    except (OSError, ValueError):
        return False
    return bool(index and index.get("checkpoints"))


def run_point(deck: str, preset: str, point: dict, run_dir: str, analyses: list[AnalysisSpec], key: str,
              root: str | None = None, nprocs: int = 1, deadline: float | None = None) -> dict:
    """One task: run the deck unless it ran, then analyse; products.json or failed.json.

    ``deadline`` (seconds since the epoch) ends the deck run by -var max_wall_s; a run
    stopped so returns status ``stopped`` and leaves its folder for the next sweep."""
    run_dir = Path(run_dir)
    products = run_dir / "products.json"
    if products.exists():
        return json.loads(products.read_text())
    record = {"key": key, "variables": point, "preset": preset}
    if not (run_dir / "run.json").exists():
        variables = {**point, "preset": preset}
        resume = run_dir.exists() and _resumable(run_dir)
        if resume:
            variables["resume"] = 1
            (run_dir / "failed.json").unlink(missing_ok=True)
        else:
            if run_dir.exists():    # killed or failed before its first checkpoint: start clean
                shutil.rmtree(run_dir)
            run_dir.mkdir(parents=True)
        if deadline is not None:
            left = deadline - time.time()
            if left < MIN_WALL_S:
                return {**record, "status": "stopped"}
            variables["max_wall_s"] = round(left, 1)
        with open(run_dir / "attempts.log", "a") as log:
            log.write(f"{time.strftime('%Y-%m-%dT%H:%M:%S')} {'resume' if resume else 'start'}\n")
        start = time.perf_counter()
        # a task launched by mpi4py.futures must not hand its PMI environment to lmp
        env_backup = {k: os.environ.pop(k) for k in list(os.environ)
                      if k.startswith(("PMI_", "MPI_LOCALNRANKS", "HYDRA_"))}
        try:
            run_deck(deck, run_dir, variables, nprocs=nprocs, timeout=3600, root=root or PROJECT_ROOT)
        except DeckError as exc:
            if exc.returncode == STOPPED_FOR_TIME:
                return {**record, "status": "stopped"}
            record.update(status="failed", stage="run", wall_s=round(time.perf_counter() - start, 3),
                          log_tail=exc.output[-3000:])
            write_json(run_dir / "failed.json", record, sort_keys=True)
            return record
        except Exception as exc:    # a timeout: a failed run, recorded, the sweep goes on
            record.update(status="failed", stage="run", wall_s=round(time.perf_counter() - start, 3),
                          log_tail=f"{type(exc).__name__}: {exc}")
            write_json(run_dir / "failed.json", record, sort_keys=True)
            return record
        finally:
            os.environ.update(env_backup)
    return _analyse_into(run_dir, analyses, record)


def _analyse_into(run_dir: Path, analyses: list[AnalysisSpec], record: dict) -> dict:
    """Stage two on a run that ran: products.json, or failed.json (stage 'analyse')."""
    ran = json.loads((run_dir / "run.json").read_text())
    wall = ran.get("wall_s")
    record["segments"] = len(ran.get("segments") or [None])
    try:
        record.update(analyse_run(run_dir, analyses))
    except Exception as exc:    # any failure, the analyses' own bugs too, is recorded, not lost
        record.update(status="failed", stage="analyse", wall_s=wall, log_tail=f"{type(exc).__name__}: {exc}")
        write_json(run_dir / "failed.json", record, sort_keys=True)
        return record
    record.update(status="ok", wall_s=wall)
    write_json(run_dir / "products.json", record, sort_keys=True)
    (run_dir / "failed.json").unlink(missing_ok=True)
    return record


def reanalyse(spec: Spec, out: Path) -> int:
    """Analyse every run that ran again with the spec's analyses; returns how many were redone."""
    done = 0
    for point in spec.points:
        run_dir = out / "runs" / spec.key(point)
        if not (run_dir / "run.json").exists():
            continue
        (run_dir / "products.json").unlink(missing_ok=True)
        _analyse_into(run_dir, spec.analyses, {"key": spec.key(point), "variables": point,
                                               "preset": spec.preset})
        done += 1
    return done


def _end_worker(signum, frame) -> None:
    end_running_decks()
    os._exit(128 + signum)


def _worker_init() -> None:
    """A pool worker ends its deck run, and itself, on SIGTERM or SIGINT: a worker that only raised
    would be handed the next run by the pool, and an orphaned deck run would go on."""
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, _end_worker)


@contextmanager
def _workers_end_with_the_sweep(pool, futures):
    """While the sweep waits: SIGTERM or SIGINT to it cancels the runs not started, ends the workers
    (each ends its deck run, _worker_init) and exits with 128 + the signal."""
    def stop(signum, frame):
        for future in futures:
            future.cancel()
        workers = list((getattr(pool, "_processes", None) or {}).values())    # (a ProcessPoolExecutor's)
        for process in workers:
            process.terminate()
        if not workers:
            raise SystemExit(128 + signum)
        # each worker ends its deck run first (_end_worker); then the sweep leaves at once: the pool's
        # own shutdown can wait for ever on a worker terminated while it held the pool's call queue
        for process in workers:
            process.join(timeout=30)
        sys.stdout.flush()
        os._exit(128 + signum)

    previous = {sig: signal.signal(sig, stop) for sig in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _executor(jobs: int):
    try:
        from mpi4py import MPI
        from mpi4py.futures import MPIPoolExecutor

        if MPI.COMM_WORLD.Get_size() > 1 or os.environ.get("MPI4PY_FUTURES_MAX_WORKERS"):
            return MPIPoolExecutor()
    except ImportError:
        pass
    return ProcessPoolExecutor(max_workers=jobs, initializer=_worker_init)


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
    scalars = [c for a in spec.analyses for c in a.columns]
    header = ["key"] + variables + scalars + ["wall_s", "segments", "status"]
    write_csv(out / "index.csv", header,
              [[r["key"]] + [r["variables"].get(v, "") for v in variables]
               + [r.get(s, "") for s in scalars] + [r.get("wall_s", ""), r.get("segments", ""), r["status"]]
               for r in rows])
    return rows


def provenance(spec: Spec, out: Path) -> dict:
    """What made a committed index: the spec, its preset and ranks, and per run the commit and versions
    its run.json records (runs of one index can come from several commits when a sweep was resumed)."""
    runs = {}
    for point in spec.points:
        record = out / "runs" / spec.key(point) / "run.json"
        if record.exists():
            info = json.loads(record.read_text())
            runs[spec.key(point)] = {k: info.get(k) for k in ("git_revision", "lammps_version", "plugin_version",
                                                              "nprocs", "finished", "wall_s")}
    from workflows.sweeps.provenance import record

    path = spec.path.resolve()
    return {"spec": str(path.relative_to(PROJECT_ROOT) if path.is_relative_to(PROJECT_ROOT) else path),
            "name": spec.name, "deck": str(spec.deck.relative_to(PROJECT_ROOT)), "preset": spec.preset,
            "nprocs": spec.nprocs, "commits": sorted({r["git_revision"] for r in runs.values() if r["git_revision"]}),
            **record(), "runs": runs}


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
              again: bool = False, max_wall_s: float | None = None, task: tuple[int, int] = (0, 1)) -> list[dict]:
    from tqdm import tqdm

    out.mkdir(parents=True, exist_ok=True)
    if again:
        reanalyse(spec, out)
    deck = str(spec.deck.relative_to(PROJECT_ROOT))
    deadline = time.time() + max_wall_s if max_wall_s else None
    todo = [p for k, p in enumerate(spec.points) if k % task[1] == task[0]
            and not (out / "runs" / spec.key(p) / "products.json").exists()]
    if todo:
        root = str(snapshot_decks(out))
        with _executor(jobs) as pool:
            futures = [pool.submit(run_point, deck, spec.preset, p, str(out / "runs" / spec.key(p)),
                                   spec.analyses, spec.key(p), root, spec.nprocs, deadline) for p in todo]
            with _workers_end_with_the_sweep(pool, futures):
                for _ in tqdm(as_completed(futures), total=len(futures), desc=spec.name,
                              disable=not (progress and sys.stderr.isatty())):
                    pass
    rows = write_index(spec, out)
    if spec.results is not None:    # the small committed product behind the scorecard
        spec.results.mkdir(parents=True, exist_ok=True)
        write_atomic(spec.results / "index.csv", (out / "index.csv").read_bytes())
        write_json(spec.results / "provenance.json", provenance(spec, out), sort_keys=True)
    make_plots(spec, rows, out)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="workflows.sweeps.runner", description=__doc__.splitlines()[0])
    parser.add_argument("spec", type=Path)
    parser.add_argument("--jobs", type=int, default=1, help="local worker processes (without MPI)")
    parser.add_argument("--out", type=Path, default=None, help="default out/sweeps/<spec name>")
    parser.add_argument("--reanalyse", action="store_true",
                        help="run the analyses again on the finished runs (the deck is not run again)")
    parser.add_argument("--max-wall-s", type=float, default=None,
                        help="stop each deck run at a checkpoint before this many seconds from the sweep's start; "
                             "the next sweep resumes them")
    parser.add_argument("--task", default="0/1", metavar="I/N",
                        help="run only the points at places I, I+N, I+2N... of the spec (a job array's task I of N)")
    args = parser.parse_args(argv)
    try:
        task = tuple(int(v) for v in args.task.split("/"))
        if len(task) != 2 or not 0 <= task[0] < task[1]:
            raise ValueError
    except ValueError:
        parser.error(f"--task must be I/N with 0 <= I < N, got {args.task!r}")
    if args.max_wall_s is not None and args.max_wall_s <= 0:
        parser.error(f"--max-wall-s must be > 0, got {args.max_wall_s:g}")
    try:
        spec = load_spec(args.spec)
    except SpecError as exc:
        print(f"workflows.sweeps.runner: {exc}", file=sys.stderr)
        return 2
    out = args.out or PROJECT_ROOT / "out" / "sweeps" / spec.name
    rows = run_sweep(spec, out, args.jobs, again=args.reanalyse, max_wall_s=args.max_wall_s, task=task)
    mine = [r for k, r in enumerate(rows) if k % task[1] == task[0]]    # (rows follow the spec's points)
    counts = {s: sum(r["status"] == s for r in mine) for s in ("ok", "failed", "missing")}
    print(f"{spec.name}: {counts['ok']} ok, {counts['failed']} failed, {counts['missing']} missing; "
          f"index {out / 'index.csv'}")
    return 0 if counts["failed"] == counts["missing"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
