"""Study 001, section 3.3: the protection structure matrix against the buildings' impact forces.

    python -m workflows.reports.psm_report RUN_NO_PSM RUN_ATTACK_110 RUN_ATTACK_45 [--json OUT]

Each RUN is the output folder of ``decks/psm.in`` (``-var psm 0``, ``-var
psm 1 -var attack 110``, ``-var psm 1 -var attack 45``). Prints, per run, each
building's peak normal force (left and right stand on the run-out, normal
(1, 0, 0); the middle one on the incline, normal (cos t, 0, -sin t)), the
peak total force on each obstacle row, and the deposit's lateral spread
(the width holding 98 % of the balls, y from the 1st to the 99th
percentile), then the ratios the study reports: buildings with/without the
matrix (about 1/2) and attack 45 against 110 (about 20 % lower).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from postprocess.io.dump import read_last
from postprocess.io.forcefile import read_force_file
from postprocess.impact import decompose
from postprocess.spread import Spread

BUILDINGS = ("left", "middle", "right")


def summarise(run: Path) -> dict:
    record = json.loads((run / "run.json").read_text())
    angle = float(str(record["variables"]["angle"]).split()[-1])
    theta = math.radians(angle)
    table = read_force_file(run / "forces.txt")
    normals = {"left": (1.0, 0.0, 0.0), "right": (1.0, 0.0, 0.0),
               "middle": (math.cos(theta), 0.0, -math.sin(theta))}
    out = {"run": str(run), "angle": angle, "buildings": {}, "rows": {}}
    for name in BUILDINGS:
        force = np.column_stack([table[f"{name}_f{c}"] for c in "xyz"])
        fn, _ = decompose(force, normals[name])
        k = int(np.argmax(fn))
        out["buildings"][name] = {"peak_normal": float(fn[k]), "time_of_peak": float(table["time"][k])}
    for row in range(1, 8):
        force = np.column_stack([table[f"row{row}_f{c}"] for c in "xyz"])
        out["rows"][f"row{row}"] = float(np.linalg.norm(force, axis=1).max())
    out["lateral_spread"] = Spread().run([read_last(run / "dump.deposit")]).results.lateral_width
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs=3, type=Path, metavar=("NO_PSM", "ATTACK_110", "ATTACK_45"))
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    for run in args.runs:
        if not (run / "forces.txt").is_file():
            parser.error(f"{run}: no forces.txt (a decks/psm.in output folder?)")
    cases = dict(zip(("no matrix", "attack 110", "attack 45"), (summarise(r) for r in args.runs)))
    print("| case | left [N] | middle [N] | right [N] | sum [N] | row peaks [N] | lateral spread [m] |")
    print("|---|---|---|---|---|---|---|")
    for name, c in cases.items():
        peaks = [c["buildings"][b]["peak_normal"] for b in BUILDINGS]
        rows = " ".join(f"{c['rows'][f'row{k}']:.2f}" for k in range(1, 8))
        print(f"| {name} | " + " | ".join(f"{p:.3g}" for p in peaks)
              + f" | {sum(peaks):.3g} | {rows} | {c['lateral_spread']:.3f} |")
    base = sum(cases["no matrix"]["buildings"][b]["peak_normal"] for b in BUILDINGS)
    s110 = sum(cases["attack 110"]["buildings"][b]["peak_normal"] for b in BUILDINGS)
    s45 = sum(cases["attack 45"]["buildings"][b]["peak_normal"] for b in BUILDINGS)
    ratios = {"matrix_110_over_none": s110 / base if base else math.nan,
              "matrix_45_over_none": s45 / base if base else math.nan,
              "attack_45_over_110": s45 / s110 if s110 else math.nan}
    print(f"\nsum of building peaks: with matrix / without = {ratios['matrix_110_over_none']:.2f} (110 deg), "
          f"{ratios['matrix_45_over_none']:.2f} (45 deg); study: about 0.5")
    print(f"attack 45 / attack 110 = {ratios['attack_45_over_110']:.2f}; study: about 0.8")
    if args.json:
        args.json.write_text(json.dumps({"cases": cases, "ratios": ratios}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
