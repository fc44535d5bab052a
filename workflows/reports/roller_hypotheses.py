"""Study 003: which of our scene's choices make the rolled-away discs (issue 37, step 2).

    python -m workflows.reports.roller_hypotheses [--out results/003_bidisperse/rollers]
        [--work out/roller_hypotheses] [--seeds 1 2 3] [--jobs 2]

Each hypothesis is one change of decks/bidisperse.in (its variables, so the
command is the deck's), run at ``small`` for the cases of rollers_report
(ratio 5 at v_s 0.05 and 0.2; ratio 1.5 at v_s 0) and each seed. Per case it
gives the mean over seeds of the runaway count (discs that end beyond the
body's front: postprocess runout), mu_global, mu_body and the main body's
front and height (in large diameters beyond the foot), each with its
standard error, and the change against the baseline with Welch's p. Writes
OUT/hypotheses.json, OUT/hypotheses.md (one row per hypothesis and case)
and OUT/hypotheses_provenance.json. Finished runs in --work are analysed
again without rerunning.

The hypotheses here are those the deck's variables reach (every one issue
37 names). With --only, the rows of the hypotheses not run
again are kept from the last hypotheses.json (with the commit they ran at).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from postprocess.io.output import write_atomic, write_json
from workflows.engines.deck_runner import PROJECT_ROOT, DeckError, run_deck

DECK = "decks/bidisperse.in"
CASES = {"ratio 5, v_s 0.05": {"ratio": 5, "vs": 0.05}, "ratio 5, v_s 0.2": {"ratio": 5, "vs": 0.2},
         "ratio 1.5, v_s 0": {"ratio": 1.5, "vs": 0.0}}
# label -> (variables, what it tests)
HYPOTHESES = {
    "baseline": ({}, "today's deck at small (k_L x 1/10, Walton-Braun, mu 0.5, travel 50 d_l, box 30 d_l)"),
    "study's k_L": ({"kL": 1.0}, "the softened contact of small (k_L x 1/10) against the study's k_L"),
    "hooke contact": ({"contact": "hooke"}, "the contact law: LAMMPS hooke with e = 0.2 for discs and walls "
                                            "instead of Walton-Braun"),
    "travel 25 d_l": ({"travel": 25}, "the length unit: the release 25 large diameters up the incline, not 50"),
    "box 15 d_l": ({"box_len": 15}, "the deposit box's shape: 15 large diameters long, not 30 (deeper)"),
    "longer settle": ({"settle_ke": 1e-8, "settle_max": 400}, "the settling before release: E_k below 1e-8 of "
                                                             "E_p, not 1e-6"),
    "mu 0.7 (diagnostic)": ({"mu": 0.7}, "friction above the study's 0.5, discs and walls: a diagnostic"),
    "walls mu 0.25": ({"mu_wall": 0.25}, "the wall contact: the bed, back and gate with half the discs' friction"),
    "walls mu 1.0": ({"mu_wall": 1.0}, "the wall contact: the bed, back and gate with twice the discs' friction"),
    "walls e 0.5": ({"e_wall": 0.5}, "the wall contact: a restitution of 0.5 against the walls, not 0.2"),
    "rolling mu_R 0.01 (diagnostic)": ({"contact": "hooke", "roll_mu": 0.01},
                                       "rolling resistance (the study names none), pair granular's sds torque "
                                       "with mu_R 0.01 on the hooke contact: a diagnostic"),
    "rolling mu_R 0.05 (diagnostic)": ({"contact": "hooke", "roll_mu": 0.05}, "as above, mu_R 0.05"),
    "rolling mu_R 0.2 (diagnostic)": ({"contact": "hooke", "roll_mu": 0.2}, "as above, mu_R 0.2"),
    "foot arc 3 d_l": ({"foot_arc": 3}, "the foot: an arc of radius 3 large diameters tangent to the incline and "
                                         "the flat, against the study's sharp corner (its Fig. 1)"),
    "foot arc 10 d_l": ({"foot_arc": 10}, "as above, radius 10 large diameters"),
    "gate lifted at 1": ({"gate_lift": 1}, "the gate lifted along the bed's normal at 1 sqrt(g d_s), its lower "
                                           "edge a plate's edge, against its removal at once (the study does not "
                                           "say how it opens)"),
    "gate lifted at 0.2": ({"gate_lift": 0.2}, "as above, at 0.2 sqrt(g d_s)"),
}
# the row a hypothesis is compared with, where it is not the baseline: rolling resistance exists only on
# the hooke contact, so it is measured against the hooke contact without it
AGAINST = {h: "hooke contact" for h in HYPOTHESES if h.startswith("rolling")}
# hypotheses of issue 37 that no deck option reaches yet (none: each has its row)
NOT_RUN: dict[str, str] = {}
RUN = {"preset": "small", "init": "mixed"}
# the commit of the first table's runs (results/003_bidisperse/rollers/hypotheses_provenance.json then),
# for its rows that carry none
EARLIER_COMMIT = "826550c"


def folder(work: Path, hypothesis: str, case: str, seed: int) -> Path:
    slug = lambda text: "".join(c if c.isalnum() else "_" for c in text).strip("_")
    return work / slug(hypothesis) / slug(case) / f"seed{seed}"


def measure(run: Path, ratio: float) -> dict:
    from postprocess.deposit import main_body
    from postprocess.io.dump import read_last
    from postprocess.runout import Runout

    initial, final = read_last(run / "dump.initial"), read_last(run / "dump.final")
    r = Runout(flow_axis="x", vertical_axis="y").run([initial, final]).results
    # the main body's front and its height at the foot side, in large diameters (the deck's unit is
    # d_s; the foot is at x = 0): the rollers are left out, as in mu_body
    x, y, radius = (np.asarray(final[c], float) for c in ("x", "y", "radius"))
    body = main_body(np.column_stack([x, y]), radius, radius ** 2)
    return {"runaway_count": r["runaway_count"], "mu_global": r["mu_global"], "mu_body": r["mu_body"],
            "front": float((x[body] + radius[body]).max()) / ratio,
            "height": float((y[body] + radius[body]).max()) / ratio}


def one(work: Path, hypothesis: str, case: str, seed: int) -> dict | str:
    run = folder(work, hypothesis, case, seed)
    if not (run / "run.json").exists():
        try:
            run_deck(DECK, run, {**RUN, **CASES[case], **HYPOTHESES[hypothesis][0], "seed": seed}, timeout=3600)
        except DeckError as error:
            lines = [ln for ln in str(error).splitlines() if ln.startswith("ERROR")]
            return lines[-1] if lines else str(error).splitlines()[0]
    return measure(run, CASES[case]["ratio"])


def summarise(values: dict, seeds: list[int]) -> dict:
    from scipy import stats

    table = {}
    for (hypothesis, case), runs in values.items():
        ok = [r for r in runs if isinstance(r, dict)]
        row = {"seeds": len(ok), "failed": [r for r in runs if isinstance(r, str)]}
        against = AGAINST.get(hypothesis, "baseline")
        base = [r for r in values.get((against, case), []) if isinstance(r, dict)]
        for key in ("runaway_count", "mu_global", "mu_body", "front", "height"):
            x = np.array([r[key] for r in ok if r[key] is not None], float)
            b = np.array([r[key] for r in base if r[key] is not None], float)
            row[key] = float(x.mean()) if len(x) else None
            row[key + "_se"] = float(x.std(ddof=1) / math.sqrt(len(x))) if len(x) > 1 else None
            if hypothesis != "baseline" and len(x) > 1 and len(b) > 1:
                row[key + "_p"] = float(stats.ttest_ind(x, b, equal_var=False).pvalue)
        row["against"] = against if hypothesis != "baseline" else None
        row["runs"] = runs
        table[f"{hypothesis} | {case}"] = row
    return table


def markdown(table: dict, seeds: list[int]) -> str:
    def cell(row, key, digits):
        if row.get(key) is None:
            return "-"
        text = f"{row[key]:.{digits}f}"
        if row.get(key + "_se") is not None:
            text += f" +- {row[key + '_se']:.{digits}f}"
        if row.get(key + "_p") is not None:
            text += f" (p {row[key + '_p']:.2g})"
        return text

    lines = ["# Study 003: where the rollers come from, one hypothesis at a time", "",
             f"Written by `python -m workflows.reports.roller_hypotheses` (workflows/reports/roller_hypotheses.py): "
             f"`decks/bidisperse.in -var preset small -var init mixed` with each hypothesis's variables, seeds "
             f"{', '.join(map(str, seeds))}; mean +- standard error over seeds, and Welch's p against the baseline "
             "of the same case (the rolling-resistance rows: against the hooke contact). The commit each row "
             "ran at is in hypotheses.json (`commit`). runaway: discs ending beyond the body's front; body front and height: the "
             "main body's farthest reach beyond the foot and its top, in large diameters (the study's Fig. 3 "
             "draws a compact deposit).", "",
             "| hypothesis | variables | case | runaway | mu_global | mu_body | body front | body height |",
             "|---|---|---|---|---|---|---|---|"]
    for key, row in table.items():
        hypothesis, case = key.split(" | ")
        variables = " ".join(f"-var {k} {v}" for k, v in HYPOTHESES[hypothesis][0].items()) or "(none)"
        failed = f" ({len(row['failed'])} failed)" if row["failed"] else ""
        lines.append(f"| {hypothesis}{failed} | `{variables}` | {case} | {cell(row, 'runaway_count', 1)} | "
                     f"{cell(row, 'mu_global', 3)} | {cell(row, 'mu_body', 3)} | {cell(row, 'front', 1)} | "
                     f"{cell(row, 'height', 1)} |")
    lines += ["", "What each tests:", ""]
    lines += [f"- **{h}**: {why}." for h, (_, why) in HYPOTHESES.items()]
    if NOT_RUN:
        lines += ["", "Not run (each needs a new deck option):", ""]
        lines += [f"- **{h}**: {why}." for h, why in NOT_RUN.items()]
    return "\n".join(lines) + "\n"


def _earlier_rows(path: Path, chosen: list[str], seeds: list[int]) -> dict:
    """The rows of an earlier hypotheses.json for the hypotheses not chosen now (same seeds only)."""
    try:
        earlier = json.loads(path.read_text())
    except FileNotFoundError:
        return {}
    if earlier.get("seeds") != seeds:
        return {}
    rows = {}
    for key, row in earlier["table"].items():
        if key.split(" | ")[0] not in chosen and key.split(" | ")[0] in HYPOTHESES:
            rows[key] = {"commit": EARLIER_COMMIT, **row}
    return rows


def _row_order(keys: set[str]) -> list[str]:
    """Rows in the order of HYPOTHESES and CASES."""
    return [f"{h} | {c}" for h in HYPOTHESES for c in CASES if f"{h} | {c}" in keys]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.reports.roller_hypotheses",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=PROJECT_ROOT / "results" / "003_bidisperse" / "rollers")
    parser.add_argument("--work", type=Path, default=PROJECT_ROOT / "out" / "roller_hypotheses")
    parser.add_argument("--seeds", nargs="+", type=int, default=[1, 2, 3])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", nargs="+", choices=sorted(HYPOTHESES), help="run these hypotheses (and the baseline)")
    args = parser.parse_args(argv)
    chosen = [h for h in HYPOTHESES if h == "baseline" or not args.only or h in args.only
              or any(AGAINST.get(o) == h for o in args.only)]
    keys = [(h, c, s) for h in chosen for c in CASES for s in args.seeds]
    with ThreadPoolExecutor(args.jobs) as pool:
        results = list(pool.map(lambda k: one(args.work, *k), keys))
    values = {}
    for (h, c, _), r in zip(keys, results):
        values.setdefault((h, c), []).append(r)
    table = summarise(values, args.seeds)
    from workflows.sweeps.provenance import record

    made = record()
    for row in table.values():
        row["commit"] = made["written_at_commit"] + ("+dirty" if made["tree_dirty"] else "")
    # rows of hypotheses not run this time are kept from the last table, with the commit they ran at
    kept = _earlier_rows(args.out / "hypotheses.json", chosen, args.seeds)
    table = {k: (table.get(k) or kept[k]) for k in _row_order(set(table) | set(kept))}
    args.out.mkdir(parents=True, exist_ok=True)
    write_json(args.out / "hypotheses.json", {"seeds": args.seeds, "cases": CASES,
                                              "hypotheses": {h: HYPOTHESES[h][0] for h in HYPOTHESES
                                                             if any(k.startswith(h + " | ") for k in table)},
                                              "table": table})
    write_json(args.out / "hypotheses_provenance.json", made)
    write_atomic(args.out / "hypotheses.md", markdown(table, args.seeds).encode())
    print(markdown(table, args.seeds))
    return 0


if __name__ == "__main__":
    sys.exit(main())
