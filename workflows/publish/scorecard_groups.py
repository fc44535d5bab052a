"""The scorecard's readers of sweep indexes: a claim's seeds, grouped by case.

A committed index.csv (status ok rows) holds one row per run. A claim picks
its rows by ``select`` (one case), by ``a`` and ``b`` (two cases) or by the
levels of ``along`` within ``select`` (a series, e.g. mu over v_s), and reads
``key`` of each row, or the sum of ``keys`` (three buildings' peaks). Each
case's values are its seeds; workflows/publish/verdicts.py judges them.
"""

from __future__ import annotations

import csv
from pathlib import Path

from workflows.publish import verdicts as v


def _same(text, value) -> bool:
    try:
        return float(text) == float(value)
    except (TypeError, ValueError):
        return str(text) == str(value)


def read_rows(path: Path) -> list[dict]:
    with open(path) as fh:
        return [r for r in csv.DictReader(fh) if r.get("status") == "ok"]


def values(rows: list[dict], select: dict, claim: dict) -> list[float]:
    """The claim's quantity (``key``, or the sum of ``keys``) of each row matching ``select``."""
    keys = claim["keys"] if "keys" in claim else [claim["key"]]
    out = []
    for r in rows:
        if all(_same(r.get(k), x) for k, x in select.items()) and all(r.get(k) not in ("", None) for k in keys):
            out.append(sum(float(r[k]) for k in keys))
    return out


def label(select: dict) -> str:
    return ", ".join(f"{k} {x}" for k, x in select.items())


def _level(text: str) -> float | str:
    try:
        return float(text)
    except ValueError:
        return text


def series(claim: dict, rows: list[dict]) -> dict[float | str, v.Group]:
    """The groups of each level of ``along`` among the rows ``select`` picks: numbers in order, or
    names (Table 2's initial configurations) in alphabetical order."""
    along, select = claim["along"], claim.get("select", {})
    found = {_level(r[along]) for r in rows if all(_same(r.get(k), x) for k, x in select.items())}
    levels = sorted(found, key=lambda x: (isinstance(x, str), x)) if found else []
    return {x: v.Group(values(rows, {**select, along: x}, claim)) for x in levels}


def judge(claim: dict, path: Path) -> v.Judgement:
    """The verdict of a value, effect or magnitude claim on a sweep index."""
    rows = read_rows(path)
    kind = claim["kind"]
    if kind == "value":
        return v.value(values(rows, claim.get("select", {}), claim), claim["published"],
                       claim.get("published_sd", 0.0), claim["resolution_relative"] * abs(claim["published"]))
    if kind == "effect" and claim.get("shape") == "minimum":
        return v.minimum(series(claim, rows))
    if kind == "effect" and claim.get("shape") == "flat":
        groups = series(claim, rows)
        if len(groups) < 2:
            return v.Judgement(v.NOT_RUN)
        levels = list(groups)
        # the band: of the lower end of a numeric series (the monodisperse ends), of the lowest group
        # where the levels are names
        if any(isinstance(x, str) for x in levels):
            lower_end = min(g.mean for g in groups.values())
        else:
            lower_end = min(groups[levels[0]].mean, groups[levels[-1]].mean)
        return v.flat(groups, claim["band_relative"] * abs(lower_end))
    a, b = v.Group(values(rows, claim["a"], claim)), v.Group(values(rows, claim["b"], claim))
    if kind == "effect":
        judged = v.effect(a, b, claim["direction"])
    elif kind == "magnitude":
        judged = v.magnitude(a, b, claim["published_value"], claim["band"])
    else:
        raise ValueError(f"claim {claim['id']}: unknown kind {kind!r}")
    if isinstance(judged.measured, dict):    # name the cases instead of a and b
        names = {"a": label(claim["a"]), "b": label(claim["b"])}
        judged.measured = {names.get(k, k): x for k, x in judged.measured.items()}
    return judged
