"""The scorecard's verdicts: one vocabulary, each word one test (workflows/published.toml's header).

Every function here takes per-seed values (one float per independent run)
and a claim's declared parameters, and returns a ``Judgement``. None reads a
file. The seeds of one group are independent runs of one case; their
standard error is SE = s / sqrt(n). A claim's kind fixes its test:

- ``value`` (a published number, sd_pub the study's own spread, 0 if it
  gives none): ``not resolved`` when 2 SE exceeds the declared resolution;
  ``agrees`` when |mean - published| <= 2 sqrt(SE^2 + sd_pub^2); else
  ``differs``.
- ``effect`` (a sign): a two-sided Welch t test between two groups.
  ``reproduced`` when p < 0.05 with the claimed sign, ``contrary`` when
  p < 0.05 with the other, ``not resolved`` otherwise. A ``minimum`` tests
  the lowest interior group against both end groups (both must be lower at
  p < 0.05; ``contrary`` when it is above the lower end at p < 0.05). A
  ``flat`` claim ("nearly constant") tests the range of the group means:
  ``reproduced`` when range + 2 SE_range lies within the declared band,
  ``contrary`` when range - 2 SE_range lies beyond it.
- ``magnitude`` (a factor or a share): the ratio r = mean_a / mean_b with
  its 95 % interval (first-order error propagation, Student's t at the
  smaller group's n - 1 degrees of freedom). ``not resolved`` when the
  interval's half-width exceeds the declared band; ``agrees`` when it
  overlaps published +- band; ``differs`` when it is clear of it.
- ``single run``: fewer than 3 seeds in a group that a verdict needs; the
  value is shown and nothing is claimed.
- ``stale``: an input file the product's runs read (decks, plugins,
  analyses) has changed since (workflows/sweeps/provenance.py); the value
  is shown and nothing is claimed until the product is made again.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field

from scipy import stats

AGREES, DIFFERS = "agrees", "differs"
REPRODUCED, CONTRARY = "reproduced", "contrary"
NOT_RESOLVED, SINGLE_RUN, NOT_RUN, STALE = "not resolved", "single run", "not run", "stale"
VERDICTS = (AGREES, DIFFERS, REPRODUCED, CONTRARY, NOT_RESOLVED, SINGLE_RUN, NOT_RUN, STALE)
MIN_SEEDS = 3
ALPHA = 0.05


@dataclass
class Judgement:
    verdict: str
    measured: object = None
    n_seeds: int = 0
    se: float | None = None
    p: float | None = None
    notes: dict = field(default_factory=dict)


@dataclass
class Group:
    """Mean, sample standard deviation and standard error of one case's seeds."""

    values: list[float]

    @property
    def n(self) -> int:
        return len(self.values)

    @property
    def mean(self) -> float:
        return statistics.fmean(self.values) if self.values else math.nan

    @property
    def sd(self) -> float:
        return statistics.stdev(self.values) if self.n > 1 else math.nan

    @property
    def se(self) -> float:
        return self.sd / math.sqrt(self.n) if self.n > 1 else math.nan


def _round(x, digits=4):
    return None if x is None or not math.isfinite(x) else round(x, digits)


def welch_p(a: Group, b: Group) -> float:
    """Two-sided p of Welch's t test that a and b have the same mean."""
    if a.sd == 0 and b.sd == 0:
        return 0.0 if a.mean != b.mean else 1.0
    return float(stats.ttest_ind(a.values, b.values, equal_var=False).pvalue)


def value(seeds: list[float], published: float, published_sd: float, resolution: float) -> Judgement:
    """A published number against the mean of the seeds (``resolution`` in the value's units)."""
    g = Group(seeds)
    if g.n == 0:
        return Judgement(NOT_RUN)
    if g.n < MIN_SEEDS:
        return Judgement(SINGLE_RUN, _round(g.mean), g.n)
    if 2 * g.se > resolution:
        verdict = NOT_RESOLVED
    elif abs(g.mean - published) <= 2 * math.hypot(g.se, published_sd):
        verdict = AGREES
    else:
        verdict = DIFFERS
    return Judgement(verdict, _round(g.mean), g.n, _round(g.se))


def effect(a: Group, b: Group, direction: str) -> Judgement:
    """The sign of mean_b - mean_a: ``higher``, ``lower`` or ``any`` (a change either way)."""
    if direction not in ("higher", "lower", "any"):
        raise ValueError(f"direction must be higher, lower or any, got {direction!r}")
    n = min(a.n, b.n)
    shown = {"a": _round(a.mean), "b": _round(b.mean), "difference": _round(b.mean - a.mean)}
    if n == 0:
        return Judgement(NOT_RUN)
    if n < MIN_SEEDS:
        return Judgement(SINGLE_RUN, shown, n)
    p = welch_p(a, b)
    se = math.hypot(a.se, b.se)
    if p >= ALPHA:
        verdict = NOT_RESOLVED
    elif direction == "any" or (b.mean > a.mean) == (direction == "higher"):
        verdict = REPRODUCED
    else:
        verdict = CONTRARY
    return Judgement(verdict, shown, n, _round(se), float(f"{p:.3g}"))


def minimum(groups: dict[float, Group]) -> Judgement:
    """An interior minimum: the lowest interior group below both end groups."""
    levels = sorted(groups)
    if len(levels) < 3:
        return Judgement(NOT_RUN)
    means = {(x if isinstance(x, str) else f"{x:g}"): _round(g.mean) for x, g in groups.items()}
    n = min(g.n for g in groups.values())
    interior = min(levels[1:-1], key=lambda x: groups[x].mean)
    shown = {"mean": means, "lowest interior": f"{interior:g}"}
    if n < MIN_SEEDS:
        return Judgement(SINGLE_RUN, shown, n)
    low = groups[interior]
    ends = (groups[levels[0]], groups[levels[-1]])
    ps = [welch_p(low, end) for end in ends]
    below = [low.mean < end.mean for end in ends]
    lower_end = min(ends, key=lambda g: g.mean)
    if all(b and p < ALPHA for b, p in zip(below, ps)):
        verdict = REPRODUCED
    elif low.mean > lower_end.mean and welch_p(low, lower_end) < ALPHA:
        verdict = CONTRARY
    else:
        verdict = NOT_RESOLVED
    se = math.hypot(low.se, lower_end.se)
    return Judgement(verdict, shown, n, _round(se), float(f"{max(ps):.3g}"))


def flat(groups: dict[float | str, Group], band: float) -> Judgement:
    """Nearly constant: the range of the group means within ``band`` (the value's units)."""
    if len(groups) < 2:
        return Judgement(NOT_RUN)
    means = {(x if isinstance(x, str) else f"{x:g}"): _round(g.mean) for x, g in groups.items()}
    n = min(g.n for g in groups.values())
    hi = max(groups.values(), key=lambda g: g.mean)
    lo = min(groups.values(), key=lambda g: g.mean)
    spread = hi.mean - lo.mean
    shown = {"mean": means, "range": _round(spread), "band": band}
    if n < MIN_SEEDS:
        return Judgement(SINGLE_RUN, shown, n)
    se = math.hypot(hi.se, lo.se)
    if spread + 2 * se <= band:
        verdict = REPRODUCED
    elif spread - 2 * se > band:
        verdict = CONTRARY
    else:
        verdict = NOT_RESOLVED
    return Judgement(verdict, shown, n, _round(se))


def magnitude(a: Group, b: Group, published: float, band: float) -> Judgement:
    """The ratio mean_a / mean_b against published +- band."""
    n = min(a.n, b.n)
    if n == 0 or b.n and b.mean == 0:
        return Judgement(NOT_RUN)
    r = a.mean / b.mean
    shown = {"a": _round(a.mean), "b": _round(b.mean), "ratio": _round(r, 3)}
    if n < MIN_SEEDS:
        return Judgement(SINGLE_RUN, shown, n)
    se_r = abs(r) * math.hypot(a.se / a.mean, b.se / b.mean)
    half = stats.t.ppf(0.975, n - 1) * se_r
    shown["95 % interval"] = [_round(r - half, 3), _round(r + half, 3)]
    if half > band:
        verdict = NOT_RESOLVED
    elif r + half >= published - band and r - half <= published + band:
        verdict = AGREES
    else:
        verdict = DIFFERS
    return Judgement(verdict, shown, n, _round(se_r))
