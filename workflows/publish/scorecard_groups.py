"""Scorecard rules that compare groups of seeded runs in one sweep index.

Study 001 states its chute and PSM findings as comparisons between cases
("minor effects on the impact peak", "noticeable effects on the scattering",
"reduces the impact peak by a factor of about 2"), and study 003 its Fig. 11
at small size ratios as the absence of a minimum. Each rule here reads the
rows of a committed index.csv (status ok) that match a claim's ``a`` and
``b`` selections, takes ``key`` (or the sum of ``keys``, e.g. three
buildings' peaks) of every row, and compares the groups' means with their
seeds' scatter: the difference d = mean_b - mean_a, its standard error
se = sqrt(s_a^2/n_a + s_b^2/n_b), z = d / se.

How we read the studies' words, each a claim parameter with this default:
- "minor" (``minor_difference``): agrees when |z| <= 2 (not resolved by the
  seeds) or |d| <= ``minor`` (0.10) x |mean_a|; differs otherwise.
- "noticeable", "definitely higher" (``noticeable_difference``): agrees when
  |z| > 2 and |d| > ``minor`` x |mean_a|, in the claim's ``direction``
  (higher/lower) if it names one; trend only when the sign is right but the
  difference is not resolved; differs when the sign is wrong or |z| <= 1.
- "a factor of about 2", "about 20 %" (``ratio_about``): r = mean_a / mean_b
  against ``published``; agrees when |r - published| <= max(2 sd_r,
  ``about`` x published) with sd_r from the seeds' scatter (first order) and
  ``about`` 0.25 (of |published - 1| with ``tolerance_on = "effect"``, for
  a reduction quoted as a percentage); trend only when r lies on the
  published value's side of 1;
  differs otherwise.
- "no minimum" (``no_minimum``): over the groups of ``along`` (v_s), agrees
  when no interior group lies below the lower of the two end groups (the
  monodisperse ones) by more than 2 combined standard errors.
- "a minimum" (``minimum``, study 003's Fig. 11 for ratios above 2): the
  same groups; agrees when an interior group lies more than 2 combined
  standard errors below the lower end group, trend only when one lies below
  it by less, differs when none does.
Fewer than 2 seeds in a group gives "not run": a comparison needs scatter.
"""

from __future__ import annotations

import csv
import math
import statistics
from pathlib import Path

AGREES, TREND, DIFFERS, NOT_RUN = "agrees within scatter", "trend only", "differs", "not run"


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
        if all(_same(r.get(k), v) for k, v in select.items()) and all(r.get(k) not in ("", None) for k in keys):
            out.append(sum(float(r[k]) for k in keys))
    return out


class Group:
    """Mean, sample standard deviation and standard error of one case's seeds."""

    def __init__(self, data: list[float]):
        self.n = len(data)
        self.mean = statistics.fmean(data) if data else math.nan
        self.sd = statistics.stdev(data) if self.n > 1 else math.nan
        self.se = self.sd / math.sqrt(self.n) if self.n > 1 else math.nan


def _label(select: dict) -> str:
    return ", ".join(f"{k} {v}" for k, v in select.items())


def _groups(claim: dict, path: Path):
    rows = read_rows(path)
    a, b = Group(values(rows, claim["a"], claim)), Group(values(rows, claim["b"], claim))
    return a, b


def scorecard_row(measured, preset, scatter, verdict):
    return {"measured": measured, "preset": preset, "scatter": scatter, "verdict": verdict}


def _preset(claim: dict, a: Group, b: Group) -> str:
    head = f"{claim['preset']}, " if claim.get("preset") else ""
    return f"{head}{min(a.n, b.n)} seeds" if a.n == b.n else f"{head}{a.n} and {b.n} seeds"


def _difference(claim: dict, a: Group, b: Group) -> dict:
    d = b.mean - a.mean
    se = math.hypot(a.se, b.se)
    z = d / se if se > 0 else math.copysign(math.inf, d) if d else 0.0
    return {"d": d, "se": se, "z": z,
            "measured": {_label(claim["a"]): round(a.mean, 4), _label(claim["b"]): round(b.mean, 4),
                         "difference": f"{100 * d / a.mean:+.1f} %" if a.mean else round(d, 4),
                         "z": round(z, 2)}}


def minor_difference(claim: dict, path: Path) -> dict:
    """Agrees when the cases differ by no more than the seeds resolve, or by at most ``minor``."""
    a, b = _groups(claim, path)
    if a.n < 2 or b.n < 2:
        return scorecard_row(None, None, None, NOT_RUN)
    diff = _difference(claim, a, b)
    minor = claim.get("minor", 0.10)
    ok = abs(diff["z"]) <= 2 or abs(diff["d"]) <= minor * abs(a.mean)
    return scorecard_row(diff["measured"], _preset(claim, a, b), round(diff["se"], 4), AGREES if ok else DIFFERS)


def noticeable_difference(claim: dict, path: Path) -> dict:
    """Agrees when the difference is resolved beyond the seeds' scatter, larger than ``minor`` and,
    if the claim names a ``direction``, of that sign."""
    a, b = _groups(claim, path)
    if a.n < 2 or b.n < 2:
        return scorecard_row(None, None, None, NOT_RUN)
    diff = _difference(claim, a, b)
    direction = claim.get("direction")
    if direction not in (None, "higher", "lower"):
        raise ValueError(f"claim {claim['id']}: direction must be higher or lower, got {direction!r}")
    right_sign = direction is None or (diff["d"] > 0) == (direction == "higher")
    large = abs(diff["d"]) > claim.get("minor", 0.10) * abs(a.mean)
    if right_sign and abs(diff["z"]) > 2 and large:
        verdict = AGREES
    elif right_sign and abs(diff["z"]) > 1:
        verdict = TREND
    else:
        verdict = DIFFERS
    return scorecard_row(diff["measured"], _preset(claim, a, b), round(diff["se"], 4), verdict)


def ratio_about(claim: dict, path: Path) -> dict:
    """The ratio of the two cases' means against the published factor."""
    a, b = _groups(claim, path)
    if a.n < 2 or b.n < 2 or b.mean == 0:
        return scorecard_row(None, None, None, NOT_RUN)
    r = a.mean / b.mean
    sd_r = abs(r) * math.hypot(a.se / a.mean, b.se / b.mean)
    published = float(claim["published_value"])
    # "about 20 % lower" is a statement on the effect 1 - r, so its tolerance scales with the
    # effect, not with the ratio (0.25 x 0.8 would admit anything from 0 to 40 % lower)
    scale = abs(published - 1.0) if claim.get("tolerance_on") == "effect" else published
    tolerance = max(2 * sd_r, claim.get("about", 0.25) * scale)
    if abs(r - published) <= tolerance:
        verdict = AGREES
    elif (r - 1) * (published - 1) > 0:
        verdict = TREND
    else:
        verdict = DIFFERS
    measured = {_label(claim["a"]): round(a.mean, 4), _label(claim["b"]): round(b.mean, 4), "ratio": round(r, 3)}
    return scorecard_row(measured, _preset(claim, a, b), round(sd_r, 3), verdict)


def _deepest_interior(claim: dict, path: Path):
    """The ``along`` groups, and the interior one deepest below the lower end group (in standard
    errors); None when there are fewer than 3 groups or a group has fewer than 2 seeds."""
    rows = read_rows(path)
    along = claim["along"]
    levels = sorted({float(r[along]) for r in rows if all(_same(r.get(k), v)
                                                        for k, v in claim.get("select", {}).items())})
    groups = {x: Group(values(rows, {**claim.get("select", {}), along: x}, claim)) for x in levels}
    if len(levels) < 3 or any(g.n < 2 for g in groups.values()):
        return None
    ends = min((groups[levels[0]], groups[levels[-1]]), key=lambda g: g.mean)
    depths = {x: (g.mean - ends.mean) / math.hypot(g.se, ends.se) for x, g in groups.items()
              if x not in (levels[0], levels[-1])}
    deepest = min(depths, key=depths.get)           # the most significant dip, in standard errors
    lowest = min(depths, key=lambda x: groups[x].mean)    # the lowest mean (study 003's v_s,m)
    measured = {"mean": {f"{x:g}": round(g.mean, 4) for x, g in groups.items()},
                "deepest interior": f"{along} {deepest:g}: {groups[deepest].mean - ends.mean:+.4f} "
                                    f"({depths[deepest]:+.1f} se) against the lower end",
                "lowest interior": f"{along} {lowest:g}: {groups[lowest].mean - ends.mean:+.4f} "
                                   f"({depths[lowest]:+.1f} se)"}
    n = min(g.n for g in groups.values())
    head = f"{claim['preset']}, " if claim.get("preset") else ""
    scatter = round(statistics.fmean(g.sd for g in groups.values()), 4)
    return depths[deepest], measured, f"{head}{n} seeds", scatter


def no_minimum(claim: dict, path: Path) -> dict:
    """Agrees when no interior ``along`` group lies more than 2 combined standard errors below the
    lower end group."""
    found = _deepest_interior(claim, path)
    if found is None:
        return scorecard_row(None, None, None, NOT_RUN)
    depth, measured, preset, scatter = found
    return scorecard_row(measured, preset, scatter, AGREES if depth >= -2 else DIFFERS)


def minimum(claim: dict, path: Path) -> dict:
    """Agrees when an interior ``along`` group lies more than 2 combined standard errors below the
    lower end group; trend only when it lies below by less."""
    found = _deepest_interior(claim, path)
    if found is None:
        return scorecard_row(None, None, None, NOT_RUN)
    depth, measured, preset, scatter = found
    verdict = AGREES if depth < -2 else TREND if depth < 0 else DIFFERS
    return scorecard_row(measured, preset, scatter, verdict)


RULES = {"minor_difference": minor_difference, "noticeable_difference": noticeable_difference,
         "ratio_about": ratio_about, "no_minimum": no_minimum, "minimum": minimum}
