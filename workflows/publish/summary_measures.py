"""Qualitative measures of the study summaries (study 000's fronts, study 002's findings).

Each reads one part of a committed summary.json and returns a Judgement:
what was measured, on how many seeds, and whether the measure's own
criterion (its docstring) holds. The summaries hold no per-seed values that
a test could use, so these rows are ``single run`` below 3 seeds and
``not resolved`` above: a criterion met on one run is shown, never claimed.
"""

from __future__ import annotations

from postprocess.fits import linear_fit
from workflows.publish import verdicts as v

MONO = ("small", "medium", "large")


def _shown(measured, seeds: int, met: bool) -> v.Judgement:
    verdict = v.SINGLE_RUN if seeds < v.MIN_SEEDS else v.NOT_RESOLVED
    return v.Judgement(verdict, measured, seeds, notes={"criterion met": bool(met)})


def single_head(c: dict):
    """Every monodisperse circular run forms exactly one head."""
    heads = {s: c[s]["head_count"] for s in MONO if s in c}
    return _shown(heads, 1, heads and set(heads.values()) == {1})


def vortex_pair(c: dict):
    """The two halves' circulations have opposite signs in every monodisperse run."""
    pairs = {s: (round(c[s]["circulation_left"], 3), round(c[s]["circulation_right"], 3)) for s in MONO if s in c}
    return _shown(pairs, 1, pairs and all(left * right < 0 for left, right in pairs.values()))


def head_scaling(c: dict):
    """Thickness/a against width/a over the three sizes is linear (R^2 >= 0.9), slope > 0."""
    sizes = [s for s in MONO if s in c and c[s]["head_width_over_a"] is not None]
    fit = linear_fit([c[s]["head_width_over_a"] for s in sizes], [c[s]["head_thickness_over_a"] for s in sizes])
    shown = {s: (round(c[s]["head_width_over_a"], 1), round(c[s]["head_thickness_over_a"], 1)) for s in sizes}
    if fit["slope"] is None:
        return _shown(shown, 1, False)
    return _shown({"width/a, thickness/a": shown, "slope": round(fit["slope"], 3), "r2": round(fit["r2"], 2)},
                  1, fit["slope"] > 0 and fit["r2"] >= 0.9)


def rear_push(c: dict):
    """The rear's relative speed rises (is pushed forward more) with the radius."""
    lags = [c[s]["rear_lag"] for s in MONO if s in c]
    return _shown({s: round(c[s]["rear_lag"], 3) for s in MONO if s in c}, 1,
                  all(b > a for a, b in zip(lags, lags[1:])))


def drag_instability(lin: dict):
    """For every monodisperse size the full interaction's front grows in every seed, and the
    free-draining control's rate is under a tenth of it."""
    by, ok, shown = lin["by_size"], True, {}
    for s in MONO:
        full, free = by.get(f"{s}_full"), by.get(f"{s}_self")
        if not full or not free:
            return None
        rate, control = full["mean_growth_rate_per_tau"], free["mean_growth_rate_per_tau"]
        ok &= all(r is not None and r > 0 for r in full["growth_rate_per_tau"]) and abs(control) < 0.1 * rate
        shown[s] = (round(rate, 3), float(f"{control:.2g}"))
    return _shown({"growth rate x tau (full, control)": shown}, len(by[f"{MONO[0]}_full"]["growth_rate_per_tau"]), ok)


def head_width(lin: dict):
    """Head width against particles per head: slope > 0 with R^2 >= 0.8."""
    fit = lin["head_width_fit"]["full"]
    if fit["slope"] is None:
        return None
    seeds = len(lin["by_size"][f"{MONO[0]}_full"]["growth_rate_per_tau"])    # the seeds of each size
    return _shown({"slope m/particle": float(f"{fit['slope']:.3g}"), "r2": round(fit["r2"], 2),
                   "heads": fit["heads"]}, seeds, fit["slope"] > 0 and fit["r2"] >= 0.8)


def head_tail(t: dict):
    """The head is at least 1.5 x the tail's thickness for every size."""
    ratios = {s: round(x["head_to_tail"], 2) for s, x in t.items() if x["head_to_tail"] is not None}
    return _shown(ratios, 1, ratios and min(ratios.values()) >= 1.5)


def speed_peak(t: dict):
    """The along-slope speed peaks inside, at least 5 % above the front's, for every size."""
    ratios = {s: x.get("peak_over_front") for s, x in t.items()}
    ok = ratios and all(r is not None and r >= 1.05 for r in ratios.values())
    return _shown({s: round(r, 3) if r is not None else None for s, r in ratios.items()}, 1, ok)


def drum_round_lower(f: dict):
    """Round phi_R is below both non-round sets' by more than 2 combined sd."""
    g = f.get("round_below_nonround_repose")
    if not g:
        return None
    return _shown({k: round(x["difference"], 2) for k, x in g.items()}, 1,
                  all(x["in_sd"] is not None and x["in_sd"] > 2 for x in g.values()))


def drum_convex_repose(f: dict):
    """Convex and non-convex phi_R differ by at most 2 combined sd."""
    g = f.get("convex_nonconvex_repose")
    if not g:
        return None
    return _shown(round(g["difference"], 2), 1, g["in_sd"] is not None and abs(g["in_sd"]) <= 2)


def drum_nonconvex_stability(f: dict):
    """Non-convex phi_MS exceeds convex by at least 1 combined sd (the study's own separation
    is 3.76 deg over a combined 2.96 deg, 1.3 sd)."""
    g = f.get("nonconvex_above_convex_stability")
    if not g:
        return None
    return _shown(round(g["difference"], 2), 1, g["in_sd"] is not None and g["in_sd"] >= 1)


def drum_ball_bearing(f: dict):
    """Round fillings spend the largest share of avalanche frames sliding as a whole."""
    shares = f.get("bulk_slide_share")
    if not shares or "round" not in shares:
        return None
    others = [x for k, x in shares.items() if k != "round"]
    return _shown({k: round(x, 3) for k, x in shares.items()}, 1, others and shares["round"] > max(others))


MEASURES = {"single_head": ("circular", single_head), "vortex_pair": ("circular", vortex_pair),
            "head_scaling": ("circular", head_scaling), "rear_push": ("circular", rear_push),
            "drag_instability": ("linear", drag_instability), "head_width": ("linear", head_width),
            "head_tail": ("triangle", head_tail), "speed_peak": ("triangle", speed_peak),
            "drum_round_lower": ("findings", drum_round_lower),
            "drum_convex_repose": ("findings", drum_convex_repose),
            "drum_nonconvex_stability": ("findings", drum_nonconvex_stability),
            "drum_ball_bearing": ("findings", drum_ball_bearing)}


def drum_angle(claim: dict, summary: dict):
    """A drum angle (study 002): with runs of 3 seeds or more, the value rule on the seeds' run angles;
    else one run, whose avalanches are not independent seeds (the sd over them is shown)."""
    shape = claim["select"]["shapes"]
    seeds = [a for a in summary.get("seeds", {}).get(shape, {}).get(claim["key"], []) if a is not None]
    if len(seeds) >= v.MIN_SEEDS:
        return v.value(seeds, claim["published"], claim.get("published_sd", 0.0),
                       claim["resolution_relative"] * abs(claim["published"]))
    run = summary.get("runs", {}).get(shape)
    if not run or run.get(claim["key"]) is None:
        return v.Judgement(v.NOT_RUN)
    return v.Judgement(v.SINGLE_RUN, round(run[claim["key"]], 2), 1,
                       notes={"sd over avalanches": round(run[claim["key"] + "_std"], 2),
                              "avalanches": run["n_avalanches"]})


def drum_seeds(claim: dict, summary: dict):
    """An effect between two particle sets (study 002) over their seeds' runs: the Welch test of
    ``key`` of set b against set a in ``direction``, or, with ``band`` (the key's units), whether
    the two sets' means lie within it of each other."""
    seeds = summary.get("seeds", {})

    def group(side: str) -> v.Group:
        entry = seeds.get(claim[side]["shapes"], {})
        return v.Group([x for x in entry.get(claim["key"], []) if x is not None])

    a, b = group("a"), group("b")
    if min(a.n, b.n) == 0:
        return v.Judgement(v.NOT_RUN)
    if "band" in claim:
        return v.flat({claim["a"]["shapes"]: a, claim["b"]["shapes"]: b}, claim["band"])
    return v.effect(a, b, claim["direction"])
