"""Sweep specs (TOML): load, check everything before any run, expand into state points.

A spec names the deck, its fixed variables, the swept ones (``[grid]``, a
cartesian product, or ``[[points]]``), ``repeats`` (seeds), the preset, the
analyses to run on each finished run and the plots to assemble. Every
mistake a spec can hold is a :class:`SpecError` at load time: an unknown
key at any level, a variable the deck does not define, an analysis not in
postprocess.registry, a parameter the analysis does not declare or refuses,
a ``keys`` entry that is not one of the analysis's scalars.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from postprocess.registry import ANALYSES
from workflows.engines.deck_runner import PROJECT_ROOT

SPEC_KEYS = {"name", "deck", "preset", "fixed", "grid", "points", "repeats", "seed_variable",
             "analyses", "plots", "results", "nprocs"}
ANALYSIS_KEYS = {"name", "files", "params", "keys", "prefix"}
PLOT_KEYS = {"x", "y", "group", "file"}
_VARIABLE = re.compile(r"^\s*variable\s+(\S+)\s+(index|string|equal|loop|getenv)\b", re.M)
_INCLUDE = re.compile(r"^\s*include\s+(\S+)", re.M)


class SpecError(ValueError):
    """A sweep spec that cannot run; the message names the spec and the fault."""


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


@dataclass(frozen=True)
class AnalysisSpec:
    name: str
    files: str | list[str]      # a glob (matches in time order) or names (read in the order given)
    params: dict
    keys: list[str]
    prefix: str = ""    # put before each key in the index: one analysis run twice (two obstacles) stays apart

    @property
    def columns(self) -> list[str]:
        return [self.prefix + k for k in self.keys]


@dataclass(frozen=True)
class Spec:
    path: Path
    name: str
    deck: Path
    preset: str
    points: list[dict]
    swept: list[str]
    analyses: list[AnalysisSpec] = field(default_factory=list)
    plots: list[dict] = field(default_factory=list)
    results: Path | None = None    # where the index is committed (results/<study>/<spec>), for the scorecard
    nprocs: int = 1                # MPI ranks of each run (mpirun -np); --jobs runs that many at once

    def key(self, point: dict) -> str:
        blob = json.dumps({"deck": str(self.deck.relative_to(PROJECT_ROOT)), "preset": self.preset,
                           "variables": point}, sort_keys=True)
        return hashlib.sha1(blob.encode()).hexdigest()[:12]


def _unknown(where: str, table: dict, allowed: set[str]) -> None:
    extra = sorted(set(table) - allowed)
    if extra:
        raise SpecError(f"{where}: unknown key '{extra[0]}' (allowed: {', '.join(sorted(allowed))})")


def _analysis(path: Path, k: int, a: dict) -> AnalysisSpec:
    if not isinstance(a, dict):
        raise SpecError(f"{path}: [[analyses]] entry {k + 1} is not a table")
    name = a.get("name")
    if name not in ANALYSES:
        raise SpecError(f"{path}: unknown analysis '{name}' (use {', '.join(ANALYSES)})")
    where = f"{path}: analysis '{name}'"
    _unknown(where, a, ANALYSIS_KEYS)
    cls = ANALYSES[name]
    params = dict(a.get("params", {}))
    try:
        cls(**params)
    except (TypeError, ValueError) as exc:
        raise SpecError(f"{where}: {exc}") from None
    keys = a.get("keys")
    if not keys or not isinstance(keys, list):
        raise SpecError(f"{where} needs 'keys' (a list of the scalars to index)")
    if cls.scalars is not None:
        for key in keys:
            if key not in cls.scalars:
                raise SpecError(f"{where}: '{key}' is not one of its scalars ({', '.join(cls.scalars)})")
    prefix = a.get("prefix", "")
    if not isinstance(prefix, str) or not re.fullmatch(r"[A-Za-z0-9_]*", prefix):
        raise SpecError(f"{where}: prefix must be letters, digits and '_', got {prefix!r}")
    return AnalysisSpec(name=name, files=a.get("files", cls.default_files), params=params, keys=list(keys),
                        prefix=prefix)


def load_spec(path: str | Path) -> Spec:
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except OSError as exc:
        raise SpecError(f"{path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{path}: malformed TOML ({exc})") from None
    _unknown(str(path), data, SPEC_KEYS)
    if "deck" not in data:
        raise SpecError(f"{path}: missing 'deck'")
    deck = PROJECT_ROOT / data["deck"]
    if not deck.is_file():
        raise SpecError(f"{path}: deck '{data['deck']}' does not exist")
    preset = data.get("preset", "tiny")
    if preset not in ("tiny", "small", "paper"):
        raise SpecError(f"{path}: preset must be tiny, small or paper, got '{preset}'")
    fixed = dict(data.get("fixed", {}))
    repeats = data.get("repeats", 1)
    seed_variable = data.get("seed_variable", "seed")
    if not isinstance(repeats, int) or repeats < 1:
        raise SpecError(f"{path}: repeats must be an integer >= 1, got {repeats!r}")
    grid, points = data.get("grid"), data.get("points")
    if (grid is None) == (points is None):
        raise SpecError(f"{path}: give exactly one of [grid] or [[points]]")
    if grid is not None:
        if not grid:
            raise SpecError(f"{path}: [grid] is empty")
        for key, values in grid.items():
            if not isinstance(values, list) or not values:
                raise SpecError(f"{path}: grid variable '{key}' needs a non-empty list of values")
        keys = list(grid)
        points = [dict(zip(keys, combo)) for combo in itertools.product(*(grid[k] for k in keys))]
    elif not points:
        raise SpecError(f"{path}: [[points]] is empty")
    swept = sorted({k for p in points for k in p})
    known = deck_variables(deck)
    for name in list(fixed) + swept + ([seed_variable] if repeats > 1 else []):
        if name not in known:
            raise SpecError(f"{path}: '{name}' is not a variable of {data['deck']} "
                            f"(it defines: {', '.join(sorted(known))})")
    expanded = []
    for p in points:
        for r in range(repeats):
            point = {**fixed, **p}
            if repeats > 1:
                point[seed_variable] = r + 1
            expanded.append(point)
    analyses = [_analysis(path, k, a) for k, a in enumerate(data.get("analyses", []))]
    columns = [c for a in analyses for c in a.columns]
    twice = sorted({c for c in columns if columns.count(c) > 1})
    if twice:
        raise SpecError(f"{path}: index column '{twice[0]}' comes from two analyses "
                        f"(give one of them a 'prefix')")
    plots = list(data.get("plots", []))
    for plot in plots:
        _unknown(f"{path}: [[plots]]", plot, PLOT_KEYS)
        if "x" not in plot or "y" not in plot:
            raise SpecError(f"{path}: [[plots]] needs 'x' and 'y'")
    results = data.get("results")
    if results is not None and not str(results).startswith("results/"):
        raise SpecError(f"{path}: results must be a folder under results/, got '{results}'")
    nprocs = data.get("nprocs", 1)
    if not isinstance(nprocs, int) or isinstance(nprocs, bool) or nprocs < 1:
        raise SpecError(f"{path}: nprocs must be an integer >= 1, got {nprocs!r}")
    return Spec(path=path, name=data.get("name") or path.stem, deck=deck, preset=preset, nprocs=nprocs,
                points=expanded, swept=swept, analyses=analyses, plots=plots,
                results=PROJECT_ROOT / results if results else None)
