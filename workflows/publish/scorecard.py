"""The scorecard: every published claim (workflows/published.toml) beside what we measured.

    python -m workflows.publish.scorecard [--out out]        # what `make scorecard` runs

Reads only committed products under results/ (sweep indexes, analysis
summaries) and never types a number in. Each row: study | quantity |
published value with its citation | measured | preset and seeds | scatter |
verdict, one of "agrees within scatter", "trend only", "differs" or "not
run"; a missing product makes its row "not run" with the command that makes
it. Writes ``OUT/scorecard.md`` and ``OUT/scorecard.json`` atomically.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import tomllib
from pathlib import Path

from postprocess.io.output import write_atomic, write_json
from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish.scorecard_groups import AGREES, DIFFERS, NOT_RUN, TREND, scorecard_row, read_rows
from workflows.publish.scorecard_groups import RULES as GROUP_RULES
from workflows.publish.scorecard_groups import values as select_values
MONO = ("small", "medium", "large")


def within_scatter(claim: dict, path: Path) -> dict:
    """Mean over the matching rows (the seeds) against the published value: agrees when the
    difference is at most twice the seeds' standard deviation."""
    values = select_values(read_rows(path), claim.get("select", {}), claim)
    if not values:
        return scorecard_row(None, None, None, NOT_RUN)
    mean = statistics.fmean(values)
    preset = f"{claim['preset']}, " if claim.get("preset") else ""
    if len(values) < 2:    # no scatter to judge by: the value is shown, the verdict waits for seeds
        return scorecard_row(round(mean, 4), f"{preset}1 seed", None, NOT_RUN)
    scatter = statistics.stdev(values)
    verdict = AGREES if abs(mean - claim["published"]) <= 2 * scatter else DIFFERS
    return scorecard_row(round(mean, 4), f"{preset}{len(values)} seeds", round(scatter, 4), verdict)


def single_head(c: dict) -> dict:
    """Agrees when every monodisperse circular run forms exactly one head."""
    heads = {s: c[s]["head_count"] for s in MONO if s in c}
    return scorecard_row(heads, "paper, 1 seed", None, AGREES if heads and set(heads.values()) == {1} else DIFFERS)


def vortex_pair(c: dict) -> dict:
    """Agrees when the two halves' circulations have opposite signs in every monodisperse run."""
    pairs = {s: (round(c[s]["circulation_left"], 3), round(c[s]["circulation_right"], 3)) for s in MONO if s in c}
    ok = pairs and all(left * right < 0 for left, right in pairs.values())
    return scorecard_row(pairs, "paper, 1 seed", None, AGREES if ok else DIFFERS)


def head_scaling(c: dict) -> dict:
    """Over the three sizes: agrees when thickness/a against width/a is linear (R^2 >= 0.9)
    with a positive slope, trend only for a positive slope with lower R^2, else differs."""
    from postprocess.fits import linear_fit

    sizes = [s for s in MONO if s in c and c[s]["head_width_over_a"] is not None]
    fit = linear_fit([c[s]["head_width_over_a"] for s in sizes], [c[s]["head_thickness_over_a"] for s in sizes])
    shown = {s: (round(c[s]["head_width_over_a"], 1), round(c[s]["head_thickness_over_a"], 1)) for s in sizes}
    if fit["slope"] is None:
        return scorecard_row(shown, "paper, 1 seed", None, NOT_RUN)
    verdict = AGREES if fit["slope"] > 0 and fit["r2"] >= 0.9 else TREND if fit["slope"] > 0 else DIFFERS
    return scorecard_row({"width/a, thickness/a": shown, "slope": round(fit["slope"], 3), "r2": round(fit["r2"], 2)},
                "paper, 1 seed", None, verdict)


def rear_push(c: dict) -> dict:
    """Agrees when the rear's relative speed rises (is pushed forward more) with the radius."""
    lags = [c[s]["rear_lag"] for s in MONO if s in c]
    rising = all(b > a for a, b in zip(lags, lags[1:]))
    return scorecard_row({s: round(c[s]["rear_lag"], 3) for s in MONO if s in c}, "paper, 1 seed", None,
                AGREES if rising else DIFFERS)


def drag_instability(lin: dict) -> dict:
    """Agrees when, for every monodisperse size, the full interaction's front grows (rate > 0 in
    every seed) and the free-draining control's rate is under a tenth of it."""
    by = lin["by_size"]
    ok, shown = True, {}
    for s in MONO:
        full, free = by.get(f"{s}_full"), by.get(f"{s}_self")
        if not full or not free:
            return scorecard_row(None, None, None, NOT_RUN)
        rate, control = full["mean_growth_rate_per_tau"], free["mean_growth_rate_per_tau"]
        ok &= all(r is not None and r > 0 for r in full["growth_rate_per_tau"]) and abs(control) < 0.1 * rate
        shown[s] = (round(rate, 3), float(f"{control:.2g}"))
    seeds = len(by[f"{MONO[0]}_full"]["growth_rate_per_tau"])
    return scorecard_row({"growth rate x tau (full, control)": shown}, f"paper, {seeds} seeds", None,
                AGREES if ok else DIFFERS)


def head_width(lin: dict) -> dict:
    """Agrees for a positive slope with R^2 >= 0.8, trend only for a positive slope below it."""
    fit = lin["head_width_fit"]["full"]
    if fit["slope"] is None:
        return scorecard_row(None, None, None, NOT_RUN)
    verdict = AGREES if fit["slope"] > 0 and fit["r2"] >= 0.8 else TREND if fit["slope"] > 0 else DIFFERS
    return scorecard_row({"slope m/particle": float(f"{fit['slope']:.3g}"), "r2": round(fit["r2"], 2),
                 "heads": fit["heads"]}, "paper, 2 seeds x 4 sizes", None, verdict)


def head_tail(t: dict) -> dict:
    """Agrees when the head is at least 1.5 x the tail's thickness for every size."""
    ratios = {s: round(v["head_to_tail"], 2) for s, v in t.items() if v["head_to_tail"] is not None}
    return scorecard_row(ratios, "paper, 1 seed", None, AGREES if ratios and min(ratios.values()) >= 1.5 else DIFFERS)


def speed_peak(t: dict) -> dict:
    """Agrees when the along-slope speed peaks inside, at least 5 % above the front's, for every size."""
    ratios = {s: v.get("peak_over_front") for s, v in t.items()}
    ok = ratios and all(r is not None and r >= 1.05 for r in ratios.values())
    return scorecard_row({s: round(r, 3) if r is not None else None for s, r in ratios.items()}, "paper, 1 seed", None,
                AGREES if ok else DIFFERS)


def drum_angle(claim: dict, summary: dict) -> dict:
    """Study 002's angles: agrees when |ours - published| <= 2 x the combined standard deviation
    over avalanches (ours, and the study's where it gives one), else differs."""
    run = summary.get("runs", {}).get(claim["select"]["shapes"])
    if not run or run.get(claim["key"]) is None:
        return scorecard_row(None, None, None, NOT_RUN)
    ours, sd = run[claim["key"]], run[claim["key"] + "_std"]
    combined = math.hypot(sd, claim.get("published_sd", 0.0))
    verdict = AGREES if abs(ours - claim["published"]) <= 2 * combined else DIFFERS
    return scorecard_row(round(ours, 2), f"{summary['preset']}, 1 seed, {run['n_avalanches']} avalanches",
                round(sd, 2), verdict)


def drum_round_lower(f: dict) -> dict:
    """Agrees when round phi_R is below both non-round sets' by more than 2 combined sd."""
    g = f.get("round_below_nonround_repose")
    if not g:
        return scorecard_row(None, None, None, NOT_RUN)
    gaps = {k: round(v["difference"], 2) for k, v in g.items()}
    ok = all(v["in_sd"] is not None and v["in_sd"] > 2 for v in g.values())
    trend = all(v["difference"] > 0 for v in g.values())
    return scorecard_row(gaps, "small, 1 seed", None, AGREES if ok else TREND if trend else DIFFERS)


def drum_convex_repose(f: dict) -> dict:
    """Agrees when convex and non-convex phi_R differ by at most 2 combined sd."""
    g = f.get("convex_nonconvex_repose")
    if not g:
        return scorecard_row(None, None, None, NOT_RUN)
    ok = g["in_sd"] is not None and abs(g["in_sd"]) <= 2
    return scorecard_row(round(g["difference"], 2), "small, 1 seed", round(g["combined_sd"], 2), AGREES if ok else DIFFERS)


def drum_nonconvex_stability(f: dict) -> dict:
    """Agrees when non-convex phi_MS exceeds convex by at least 1 combined sd (the study's own
    separation is 3.76 deg over a combined 2.96 deg, 1.3 sd), trend only when above but closer."""
    g = f.get("nonconvex_above_convex_stability")
    if not g:
        return scorecard_row(None, None, None, NOT_RUN)
    verdict = AGREES if g["in_sd"] is not None and g["in_sd"] >= 1 else TREND if g["difference"] > 0 else DIFFERS
    return scorecard_row(round(g["difference"], 2), "small, 1 seed", round(g["combined_sd"], 2), verdict)


def drum_ball_bearing(f: dict) -> dict:
    """Agrees when round fillings spend the largest share of avalanche frames sliding as a whole."""
    shares = f.get("bulk_slide_share")
    if not shares or "round" not in shares:
        return scorecard_row(None, None, None, NOT_RUN)
    others = [v for k, v in shares.items() if k != "round"]
    ok = others and shares["round"] > max(others)
    return scorecard_row({k: round(v, 3) for k, v in shares.items()}, "small, 1 seed", None, AGREES if ok else DIFFERS)


SUMMARY_RULES = {"single_head": ("circular", single_head), "vortex_pair": ("circular", vortex_pair),
                 "head_scaling": ("circular", head_scaling), "rear_push": ("circular", rear_push),
                 "drag_instability": ("linear", drag_instability), "head_width": ("linear", head_width),
                 "head_tail": ("triangle", head_tail), "speed_peak": ("triangle", speed_peak),
                 "drum_round_lower": ("findings", drum_round_lower),
                 "drum_convex_repose": ("findings", drum_convex_repose),
                 "drum_nonconvex_stability": ("findings", drum_nonconvex_stability),
                 "drum_ball_bearing": ("findings", drum_ball_bearing)}


def evaluate(claim: dict, root: Path = PROJECT_ROOT) -> dict:
    path = root / claim["source"]
    base = {k: claim[k] for k in ("id", "study", "quantity", "published", "citation", "command")}
    if not path.exists():
        return {**base, **scorecard_row(None, None, None, NOT_RUN)}
    if claim["rule"] == "within_scatter":
        return {**base, **within_scatter(claim, path)}
    if claim["rule"] == "drum_angle":
        return {**base, **drum_angle(claim, json.loads(path.read_text()))}
    if claim["rule"] in GROUP_RULES:
        return {**base, **GROUP_RULES[claim["rule"]](claim, path)}
    part, rule = SUMMARY_RULES[claim["rule"]]
    summary = json.loads(path.read_text())
    if part not in summary:
        return {**base, **scorecard_row(None, None, None, NOT_RUN)}
    return {**base, **rule(summary[part])}


def load_claims(path: Path) -> list[dict]:
    claims = tomllib.loads(path.read_text())["claim"]
    for claim in claims:
        if claim["rule"] not in {"within_scatter", "drum_angle", *SUMMARY_RULES, *GROUP_RULES}:
            raise ValueError(f"{path}: claim {claim['id']}: unknown rule '{claim['rule']}'")
    return claims


def markdown(rows: list[dict]) -> str:
    lines = ["# Scorecard", "", "Built by `make scorecard` (workflows/publish/scorecard.py) from the committed products "
             "under `results/`; published values and citations from `workflows/published.toml`.", "",
             "| study | quantity | published | measured | preset and seeds | scatter | verdict |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        measured = "-" if r["measured"] is None else json.dumps(r["measured"]).replace("|", "/")
        verdict = r["verdict"]
        if verdict == NOT_RUN:
            verdict = (f"not run (`{r['command']}`)" if r["measured"] is None else
                       f"not run with enough seeds to judge (`{r['command']}`)")
        lines.append(f"| {r['study']} | {r['quantity']} | {r['published']} ({r['citation']}) | {measured} | "
                     f"{r['preset'] or '-'} | {r['scatter'] if r['scatter'] is not None else '-'} | {verdict} |")
    counts = {v: sum(r["verdict"] == v for r in rows) for v in (AGREES, TREND, DIFFERS, NOT_RUN)}
    lines += ["", ", ".join(f"{n} {v}" for v, n in counts.items())]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.publish.scorecard", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "out")
    parser.add_argument("--claims", type=Path, default=PROJECT_ROOT / "workflows" / "published.toml")
    args = parser.parse_args(argv)
    rows = [evaluate(c) for c in load_claims(args.claims)]
    args.out.mkdir(parents=True, exist_ok=True)
    write_atomic(args.out / "scorecard.md", markdown(rows).encode())
    write_json(args.out / "scorecard.json", {"rows": rows})
    print(markdown(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
