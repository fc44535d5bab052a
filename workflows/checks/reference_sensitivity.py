"""What each scene reference catches: its quantities' shifts under changes of physics.

    python -m workflows.checks.reference sensitivity SCENE [SCENE ...]

Every seed the reference measured is run unchanged and once per change of the
scene's physics (each friction coefficient alone x 1.1, the stiffness x 0.5),
and each quantity's paired shift is printed in units of its tolerance. Each
scene's table goes to results/reference_sensitivity/<scene>.md with its
verdicts in <scene>.json; results/reference_sensitivity.md assembles them,
headed by a summary of every scene over its references (a scene's stock
reference and its release reference: workflows/checks/release_references.py).
"""

from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path

import numpy as np

from workflows.checks.reference import SENSITIVITY_DIR, load, measure

# scene -> the changes of physics the reference must see: (what, the variables that make it), and the
# coefficients it cannot feel, with the reason. Each friction coefficient changes alone.
# The "x 0.5" rows are diagnostics, not changes the reference must catch: they place the 10 % change on
# the friction curve. A reference that catches x 0.5 but does not feel x 1.1 can see friction; it is the
# flow that hardly depends on the particles' friction near the decks' mu_p (0.5-0.84).
_HALF_BB = ("diagnostic: ball-ball friction x 0.5", {"mu_bb_factor": 0.5})
_STUDY_001 = [("ball-ball friction x 1.1", {"mu_bb_factor": 1.1}), ("ball-wall friction x 1.1", {"mu_bw_factor": 1.1}),
              ("side-wall friction x 1.1", {"mu_side": 0.11}), ("stiffness x 0.5", {"kn_factor": 0.5}), _HALF_BB]
SENSITIVITY = {
    "chute": (_STUDY_001, {}),
    "psm": (_STUDY_001, {"side-wall friction x 1.1":
                         "few balls of the tiny PSM reach its side walls, and only late in the flow: x 1.1 moves "
                         "the stock quantities by under 0.005 tolerance (+0.00 in every cell) and leaves the "
                         "release's first 0.12 s untouched, to the last bit"}),
    "channel": ([("ball-ball friction x 1.1", {"mu_bb_factor": 1.1}), ("side-wall friction x 1.1", {"mu_side": 0.11}),
                 ("stiffness x 0.5", {"kn_factor": 5e-4}), _HALF_BB],
                {"ball-wall friction": "CS4's is infinite (Table 1: no ball-wall sliding; 1e6 in the deck), "
                                       "so x 1.1 changes nothing"}),
    "bidisperse": ([("friction x 1.1 (discs and walls: one coefficient, Table 1)", {"mu": 0.55}),
                    ("stiffness x 0.5", {"kL": 0.05}), ("diagnostic: friction x 0.5", {"mu": 0.25})], {}),
    "bidisperse_small": ([("friction x 1.1 (discs and walls: one coefficient, Table 1)", {"mu": 0.55}),
                          ("stiffness x 0.5", {"kL": 0.05}), ("diagnostic: friction x 0.5", {"mu": 0.25})], {}),
    "heap": ([("friction x 1.1 (discs and walls)", {"mu": 0.77}), ("stiffness x 0.5", {"kn": 5e3}),
              ("diagnostic: friction x 0.5", {"mu": 0.35})], {}),
    "drum": ([("friction x 1.1 (particles and drum: one coefficient, Table 1)", {"mu": 0.55}),
              ("stiffness x 0.5", {"k_scale": 0.005}), ("diagnostic: friction x 0.5", {"mu": 0.25})], {}),
}
# a release reference sees the changes of its stock scene
SENSITIVITY.update({"chute_release": SENSITIVITY["chute"], "psm_release": SENSITIVITY["psm"],
                    "channel_release": SENSITIVITY["channel"], "bidisperse_release": SENSITIVITY["bidisperse"],
                    "heap_release": SENSITIVITY["heap"], "drum_release": SENSITIVITY["drum"]})


def sensitivity(scene: str, jobs: int = 2) -> tuple[str, dict]:
    """What the reference catches: each change of SENSITIVITY[scene], run at every seed measured.

    Each seed is run as it is and once per change, so each change has n paired
    shifts (changed - unchanged, the same seed). A cell gives their mean in
    tolerance units with its 95 % interval (Student's t over the n pairs), and
    in how many of the n changed draws the one-draw test flags that quantity.
    A change is felt when some quantity's interval excludes 0, and caught in
    k of n draws when the test would flag k of them in some quantity. One draw
    (the test seed alone) tells a caught change from chaos no better than the
    test does; n pairs measure the effect. Returns the table and, per change,
    {"caught": k, "n": n, "felt": bool, "untouched": every shift exactly 0}.
    """
    from concurrent.futures import ThreadPoolExecutor

    from scipy import stats

    reference = load(scene)
    changes, unfelt = SENSITIVITY[scene]
    names = list(reference["quantities"])
    seeds = reference["seeds_measured"]
    plan = [("none", {})] + list(changes)
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(jobs) as pool:
        futures = {(k, seed): pool.submit(_measure_or_why, scene, seed, Path(tmp) / f"change{k}_seed{seed}",
                                          variables)
                   for k, (_, variables) in enumerate(plan) for seed in seeds}
        values = {key: future.result() for key, future in futures.items()}
    failed = {key: why for key, why in values.items() if isinstance(why, str)}
    rows, verdicts = [], {}
    for k, (what, _) in enumerate(plan[1:], start=1):
        paired = [seed for seed in seeds if (k, seed) not in failed and (0, seed) not in failed]
        if len(paired) < 3:
            rows.append(f"| {what} | " + " | ".join("-" for _ in names) + " | runs failed | - |")
            verdicts[what] = {"caught": 0, "n": len(paired), "felt": False, "untouched": False}
            continue
        untouched = all(values[(k, seed)][name] == values[(0, seed)][name] for seed in paired for name in names)
        t95 = float(stats.t.ppf(0.975, len(paired) - 1))
        cells, felt, flagged = [], False, set()
        for name in names:
            q = reference["quantities"][name]
            shifts = np.array([values[(k, seed)][name] - values[(0, seed)][name] for seed in paired]) / q["tolerance"]
            half = t95 * float(np.std(shifts, ddof=1)) / math.sqrt(len(paired))
            mean = float(np.mean(shifts))
            felt |= abs(mean) > half
            hits = [seed for seed in paired if abs(values[(k, seed)][name] - q["reference"]) > q["tolerance"]]
            flagged.update(hits)
            cells.append(f"{mean:+.2f} [{mean - half:+.2f}, {mean + half:+.2f}] {len(hits)}/{len(paired)}")
        rows.append(f"| {what} | " + " | ".join(cells) + f" | {'yes' if felt else 'no'} | "
                    f"{len(flagged)}/{len(paired)} |")
        verdicts[what] = {"caught": len(flagged), "n": len(paired), "felt": felt, "untouched": untouched}
    unchanged = sum(any(abs(values[(0, seed)][n] - reference["quantities"][n]["reference"]) >
                        reference["quantities"][n]["tolerance"] for n in names)
                    for seed in seeds if (0, seed) not in failed)
    lines = [f"## {scene}", "", f"`{reference['deck']}`, preset {reference['preset']}, seeds "
             f"{', '.join(map(str, seeds))}, each run unchanged and once per change. A cell: the mean shift "
             "(changed - unchanged, same seed) in units of the quantity's tolerance, its 95 % interval, and in "
             "how many draws the one-draw test flags the quantity. Felt: some interval excludes 0. Caught: draws "
             "flagged in some quantity.", "",
             "| change | " + " | ".join(names) + " | felt | caught |", "|---" * (len(names) + 3) + "|", *rows, "",
             f"Unchanged, the test flags {unchanged} of the {len(seeds)} seeds measured (their own reference: "
             "the 99 % bound expects about 1 % of quantities)."]
    for (k, seed), why in sorted(failed.items()):
        lines += ["", f"Failed, left out of the pairs: {plan[k][0]}, seed {seed}: {why}"]
    for what, why in unfelt.items():
        lines += ["", f"Not felt: {what}: {why}."]
    for what, verdict in verdicts.items():
        if verdict["untouched"]:
            lines += ["", f"Untouched: {what}: every quantity of every seed is the same to the last bit, so no "
                          "ball meets what it changes in these runs."]
    from workflows.sweeps.provenance import record

    made = record()
    lines += ["", f"Made by `python -m workflows.checks.reference sensitivity {scene}` at commit "
              f"{made['written_at_commit']} (inputs {'dirty' if made['tree_dirty'] else 'clean'}), "
              f"{made['written'][:10]}, on {made['machine']['cpu']} ({made['machine']['cores']} cores)."]
    return "\n".join(lines) + "\n", {"changes": verdicts, "not_felt": unfelt}


def _measure_or_why(scene: str, seed: int, out: Path, variables: dict):
    """The run's quantities, or the deck's last ERROR line when it stopped (a ball that left the box)."""
    from workflows.engines.deck_runner import DeckError

    try:
        return measure(scene, seed, out, variables)
    except DeckError as error:
        errors = [line.strip() for line in str(error).splitlines() if line.startswith("ERROR")]
        return errors[-1] if errors else str(error).splitlines()[0]


def write_sensitivity(scene: str, text: str, verdicts: dict) -> Path:
    from postprocess.io.output import write_atomic

    SENSITIVITY_DIR.mkdir(parents=True, exist_ok=True)
    write_atomic(SENSITIVITY_DIR / f"{scene}.md", text.encode())
    write_atomic(SENSITIVITY_DIR / f"{scene}.json", (json.dumps(verdicts, indent=1) + "\n").encode())
    parts = [p.read_text() for p in sorted(SENSITIVITY_DIR.glob("*.md"))]
    head = ("# What each scene reference catches\n\nWritten by `python -m workflows.checks.reference sensitivity "
            "SCENE` (workflows/checks/reference_sensitivity.py): every seed measured, run unchanged and once per "
            "change of physics; each quantity's paired shift in units of its tolerance.\n\n")
    path = SENSITIVITY_DIR.parent / "reference_sensitivity.md"
    write_atomic(path, (head + summary() + "\n" + "\n".join(parts)).encode())
    return path


CAUGHT_SHARE = 7 / 8    # a change is caught when the one-draw test flags at least this share of its draws


def summary() -> str:
    """One row per scene and change (diagnostics left out): each reference's flagged draws, and the verdict.

    Caught when some reference flags CAUGHT_SHARE of its draws; else untouched when every shift is exactly
    0, or not felt with the scene's stated reason (SENSITIVITY's second item), or not caught.
    """
    found = {p.stem: json.loads(p.read_text()) for p in sorted(SENSITIVITY_DIR.glob("*.json"))}
    families: dict[str, list[str]] = {}
    for reference in found:
        families.setdefault(reference.split("_")[0], []).append(reference)
    rows = []
    for family, references in sorted(families.items()):
        changes = list(dict.fromkeys(what for r in references for what in found[r]["changes"]
                                     if not what.startswith("diagnostic")))
        for what in changes:
            cells, verdict = [], "not caught"
            for r in references:
                v = found[r]["changes"].get(what)
                if v is None:
                    continue
                cells.append(f"{r} {v['caught']}/{v['n']}")
                if v["n"] and v["caught"] >= CAUGHT_SHARE * v["n"]:
                    verdict = "caught"
            reasons = [found[r]["not_felt"][what] for r in references if what in found[r]["not_felt"]]
            if verdict != "caught" and all(found[r]["changes"].get(what, {"untouched": True})["untouched"]
                                           for r in references):
                verdict = "untouched (no ball meets it)"
            elif verdict != "caught" and reasons:
                verdict = f"not felt: {reasons[0]}"
            rows.append(f"| {family} | {what} | {', '.join(cells)} | {verdict} |")
        for r in references:
            for what, why in found[r]["not_felt"].items():
                if what not in changes:
                    rows.append(f"| {family} | {what} | - | not felt: {why} |")
    rows = list(dict.fromkeys(rows))
    return ("## Summary\n\nPer scene and change (the x 0.5 diagnostics left out): in how many of the changed "
            "draws each of the scene's references flags some quantity. Caught: some reference flags at least "
            f"{CAUGHT_SHARE:.0%} of them.\n\n| scene | change | draws flagged | verdict |\n|---|---|---|---|\n"
            + "\n".join(rows) + "\n")
