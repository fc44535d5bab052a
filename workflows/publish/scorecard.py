"""The scorecard: every published claim (workflows/published.toml) beside what we measured.

    python -m workflows.publish.scorecard [--out out]        # what `make scorecard` runs

Reads only committed products under results/ (sweep indexes, analysis
summaries) and never types a number in. Each claim declares its kind
(value, effect, magnitude) and its rule's parameters; the verdicts and their
tests are defined once, in published.toml's header and
workflows/publish/verdicts.py. A missing product makes its row "not run"
with the command that makes it. Writes ``OUT/scorecard.md`` and
``OUT/scorecard.json`` atomically.
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from pathlib import Path

from postprocess.io.output import write_atomic, write_json
from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish import verdicts as v
from workflows.publish.scorecard_groups import judge
from workflows.publish.summary_measures import MEASURES, drum_angle, drum_seeds

KINDS = ("value", "effect", "magnitude")


def rule_in_words(claim: dict) -> str:
    """The claim's test, as its declared parameters fix it."""
    kind = claim["kind"]
    if claim.get("measure") in MEASURES:
        part, measure = MEASURES[claim["measure"]]
        return f"qualitative measure on the summary's {part} runs: {measure.__doc__.strip()}"
    if claim.get("measure") == "drum_angle":
        return (f"value rule on the seeds' run angles where n >= {v.MIN_SEEDS} (agrees when |mean - "
                f"{claim['published']}| <= 2 sqrt(SE^2 + {claim.get('published_sd', 0.0)}^2)); with fewer, one "
                "drum run, whose avalanches are not independent seeds")
    if claim.get("measure") == "drum_seeds" and "band" in claim:
        return (f"effect over seeds: the {claim['a']['shapes']} and {claim['b']['shapes']} means of {claim['key']} "
                f"differ by less than {claim['band']:g} with 2 SE; n >= {v.MIN_SEEDS} seeds per set")
    if claim.get("measure") == "drum_seeds":
        return (f"effect over seeds: {claim['key']} of {claim['b']['shapes']} minus {claim['a']['shapes']} "
                f"{claim['direction']}, two-sided Welch p < {v.ALPHA}; n >= {v.MIN_SEEDS} seeds per set")
    if kind == "value":
        return (f"value: agrees when |mean - {claim['published']}| <= 2 sqrt(SE^2 + "
                f"{claim.get('published_sd', 0.0)}^2); not resolved when 2 SE > "
                f"{claim['resolution_relative']:g} x |published|; n >= {v.MIN_SEEDS}")
    if kind == "effect" and claim.get("shape") == "minimum":
        return (f"effect: the lowest interior {claim['along']} group below both end groups, Welch p < {v.ALPHA} "
                f"each; n >= {v.MIN_SEEDS} per group")
    if kind == "effect" and claim.get("shape") == "flat":
        return (f"effect: the range of the {claim['along']} group means + 2 SE within {claim['band_relative']:g} "
                f"x the lower end's mean; n >= {v.MIN_SEEDS} per group")
    if kind == "effect":
        return (f"effect: b - a {claim['direction']}, two-sided Welch p < {v.ALPHA}; n >= {v.MIN_SEEDS} per group")
    return (f"magnitude: 95 % interval of mean_a / mean_b against {claim['published_value']} +- {claim['band']}; "
            f"not resolved when its half-width exceeds the band; n >= {v.MIN_SEEDS} per group")


def judge_claim(claim: dict, path: Path) -> v.Judgement:
    if claim.get("measure") in MEASURES:
        part, measure = MEASURES[claim["measure"]]
        summary = json.loads(path.read_text())
        judged = measure(summary[part]) if part in summary else None
        return judged or v.Judgement(v.NOT_RUN)
    if claim.get("measure") == "drum_angle":
        return drum_angle(claim, json.loads(path.read_text()))
    if claim.get("measure") == "drum_seeds":
        return drum_seeds(claim, json.loads(path.read_text()))
    return judge(claim, path)


def staleness(path: Path) -> list[str] | None:
    """The inputs changed since the product beside ``path`` was made; None when its provenance
    records no inputs (products written before provenance did)."""
    from workflows.sweeps.provenance import changed_inputs

    record = path.parent / "provenance.json"
    if not record.exists():
        return None
    return changed_inputs(json.loads(record.read_text()))    # (the inputs are this checkout's files)


def evaluate(claim: dict, root: Path = PROJECT_ROOT) -> dict:
    """One row of scorecard.json for one claim."""
    path = root / claim["source"]
    judged = judge_claim(claim, path) if path.exists() else v.Judgement(v.NOT_RUN)
    if judged.verdict != v.NOT_RUN:
        changed = staleness(path)
        if changed is None:
            judged.notes = {**judged.notes, "provenance": "records no inputs; staleness unknown"}
        elif changed:
            judged.notes = {**judged.notes, "changed inputs": changed[:5] + (["..."] if len(changed) > 5 else [])}
            judged.verdict = v.STALE
    published = claim["published"] if isinstance(claim["published"], (int, float)) else None
    return {"study": claim["study"], "claim_id": claim["id"], "kind": claim["kind"],
            "quantity": claim["quantity"], "ours": claim.get("ours"),
            "published": published, "published_text": str(claim["published"]),
            "published_sd": claim.get("published_sd", 0.0), "citation": claim["citation"],
            "measured": judged.measured, "n_seeds": judged.n_seeds, "se": judged.se, "p": judged.p,
            "notes": judged.notes, "verdict": judged.verdict, "rule": rule_in_words(claim),
            "preset": claim.get("preset"), "product": claim["source"], "command": claim["command"]}


def load_claims(path: Path) -> list[dict]:
    claims = tomllib.loads(path.read_text())["claim"]
    for claim in claims:
        where = f"{path}: claim {claim.get('id')}"
        if claim.get("kind") not in KINDS:
            raise ValueError(f"{where}: kind must be one of {', '.join(KINDS)}, got {claim.get('kind')!r}")
        if "measure" in claim and claim["measure"] not in {*MEASURES, "drum_angle", "drum_seeds"}:
            raise ValueError(f"{where}: unknown measure {claim['measure']!r}")
        needed = {"value": ["published", "resolution_relative"],
                  "magnitude": ["a", "b", "published_value", "band"]}.get(claim["kind"], [])
        if claim.get("measure") == "drum_seeds":
            needed = ["a", "b", "key"] + ([] if "band" in claim else ["direction"])
        if claim["kind"] == "effect" and "measure" not in claim:
            needed = {"minimum": ["along"], "flat": ["along", "band_relative"]}.get(claim.get("shape"),
                                                                                      ["a", "b", "direction"])
        missing = [k for k in needed if k not in claim]
        if missing:
            article = "an" if claim["kind"][0] in "aeiou" else "a"
            raise ValueError(f"{where}: {article} {claim['kind']} claim needs {', '.join(missing)}")
    return claims


def counts_line(rows: list[dict]) -> str:
    counts = {x: sum(r["verdict"] == x for r in rows) for x in v.VERDICTS}
    return ", ".join(f"{n} {x}" for x, n in counts.items() if n)


def markdown(rows: list[dict]) -> str:
    lines = ["# Scorecard", "", "Built by `make scorecard` (workflows/publish/scorecard.py) from the committed products "
             "under `results/`; published values, citations and each claim's declared test from "
             "`workflows/published.toml`, whose header defines every verdict.", "",
             "| study | quantity | kind | published | measured | seeds | SE | p | verdict |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        measured = "-" if r["measured"] is None else json.dumps(r["measured"]).replace("|", "/")
        quantity = f"{r['quantity']} [ours: {r['ours']}]" if r["ours"] else r["quantity"]
        verdict = f"not run (`{r['command']}`)" if r["verdict"] == v.NOT_RUN else r["verdict"]
        cells = [r["study"], quantity, r["kind"], f"{r['published_text']} ({r['citation']})", measured,
                 f"{r['n_seeds']}" + (f" ({r['preset']})" if r["preset"] else ""),
                 "-" if r["se"] is None else f"{r['se']:g}", "-" if r["p"] is None else f"{r['p']:g}", verdict]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", counts_line(rows)]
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
