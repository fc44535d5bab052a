"""Speed against error for the study-001 scenes (issue: "model only what a scene needs").

For the channel at 55 deg (CS4) and the chute with its dam (CS6), vary the
contact stiffness (kn_factor) and the time step (dt = t_c / dt_factor), and
report each run's wall time (the deck's own, from run.json) against the change in peak normal force, time of
peak and runout, relative to the stiffest, finest run of the same table -
all measured in this run, on this machine:

    python bench/bench_scene_error.py                      # both scenes, default grids
    python bench/bench_scene_error.py --scene chute --np 2 --preset small

Each scene runs a reference (stiffest kn, finest dt), the dt ladder at the
stiffest kn and the kn ladder at the coarsest dt. The chute's stiffest kn is
the study's (Table 2, 100 N/m); the channel's stiffest is the small preset's
(Table 1's 1e8 N/m x 1e-2): the table's own value needs ~1e7 steps per second
of flow, out of reach of a 2-core machine.
Outputs: the table on stdout, out/bench/scene_error/<scene>.json, and the
committed table results/001_chute/bench_scene_error_<scene>.md (--table-dir),
which `make scorecard` copies into docs/study_001.md.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from postprocess.io.dump import read_last  # noqa: E402
from postprocess.io.forcefile import read_force_file  # noqa: E402
from postprocess.impact import decompose  # noqa: E402
from workflows.publish.committed_table import write_table  # noqa: E402
from workflows.engines.deck_runner import DeckError, run_deck  # noqa: E402

SCENES = {
    "chute": {
        "deck": "decks/chute.in",
        "fixed": {"dam": 1, "cs": "cs6", "angle": 40},
        "force": ("dam_fx", "dam_fy", "dam_fz"),
        "normal": lambda angle: (math.cos(math.radians(angle)), 0.0, -math.sin(math.radians(angle))),
        "kn": [1.0, 0.1, 0.01],
        "runout": True,
    },
    "channel": {
        "deck": "decks/channel.in",
        "fixed": {"angle": 55, "cs": "cs4"},
        "force": ("plate_fx", "plate_fy", "plate_fz"),
        "normal": lambda angle: (1.0, 0.0, 0.0),
        "kn": [1e-2, 1e-3, 1e-4],
        "runout": False,   # the plate closes the channel
    },
}
DT_FACTORS = [50, 20, 10]


def measure(scene: str, preset: str, kn: float, dt_factor: int, nprocs: int, out_root: Path,
            reuse: bool = False) -> dict:
    """One run; its wall time is the deck's own (run.json). A run that fails is a row too."""
    spec = SCENES[scene]
    out = out_root / scene / f"kn{kn:g}_dt{dt_factor}"
    variables = {**spec["fixed"], "preset": preset, "kn_factor": kn, "dt_factor": dt_factor, "lost": "warn"}
    row = {"kn_factor": kn, "dt_factor": dt_factor}
    if not (reuse and (out / "run.json").is_file()):
        try:
            output = run_deck(spec["deck"], out, variables, nprocs=nprocs, timeout=3600).output
        except DeckError as error:
            reason = next((l for l in reversed(error.output.splitlines()) if l.startswith("ERROR")), "failed")
            return {**row, "failed": reason}
        (out / "lost_warnings.txt").write_text(str(output.count("WARNING: Lost atoms")))
    record = json.loads((out / "run.json").read_text())
    table = read_force_file(out / "forces.txt")
    force = np.column_stack([table[c] for c in spec["force"]])
    fn, _ = decompose(force, spec["normal"](spec["fixed"]["angle"]))
    k = int(np.argmax(fn))
    last = read_last(out / "dump.flow")
    row.update(wall_s=float(record["wall_s"]), git_revision=record.get("git_revision"),
               peak_normal=float(fn[k]),
               time_of_peak=float(table["time"][k]), natoms_end=int(last.natoms))
    if spec["runout"]:
        row["runout"] = float(np.percentile(last["x"], 99))
    return row


def relative(rows: list[dict], has_runout: bool) -> list[str]:
    ref = rows[0]
    lines = ["| kn factor | dt = t_c / | wall [s] | speed-up | peak F_n [N] | d peak | t_peak [s] | d t_peak |"
             + (" runout [m] | d runout |" if has_runout else "") + " balls at end |",
             "|---|---|---|---|---|---|---|---|" + ("---|---|" if has_runout else "") + "---|"]
    for r in rows:
        if "failed" in r:
            lines.append(f"| {r['kn_factor']:g} | {r['dt_factor']} | failed: {r['failed']} |")
            continue
        line = (f"| {r['kn_factor']:g} | {r['dt_factor']} | {r['wall_s']:.1f} | {ref['wall_s'] / r['wall_s']:.2f} "
                f"| {r['peak_normal']:.3g} | {100 * (r['peak_normal'] / ref['peak_normal'] - 1):+.1f} % "
                f"| {r['time_of_peak']:.3f} | {r['time_of_peak'] - ref['time_of_peak']:+.3f} s |")
        if has_runout:
            line += f" {r['runout']:.3f} | {r['runout'] - ref['runout']:+.3f} m |"
        line += f" {r['natoms_end']} |"
        lines.append(line)
    return lines


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", choices=sorted(SCENES) + ["all"], default="all")
    parser.add_argument("--preset", default="small", choices=["tiny", "small"])
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--out", type=Path, default=ROOT / "out" / "bench" / "scene_error")
    parser.add_argument("--reuse", action="store_true", help="report runs already in --out instead of rerunning them")
    parser.add_argument("--table-dir", type=Path, default=ROOT / "results" / "001_chute",
                        help="where bench_scene_error_<scene>.md goes (default results/001_chute)")
    args = parser.parse_args(argv)
    scenes = sorted(SCENES) if args.scene == "all" else [args.scene]
    for scene in scenes:
        spec = SCENES[scene]
        stiff = spec["kn"][0]
        plan = [(stiff, f) for f in DT_FACTORS] + [(kn, DT_FACTORS[-1]) for kn in spec["kn"][1:]]
        rows = []
        for kn, dt_factor in plan:
            rows.append(measure(scene, args.preset, kn, dt_factor, args.np, args.out, args.reuse))
            print(f"  {scene}: kn x {kn:g}, dt = t_c/{dt_factor}: "
                  f"{rows[-1].get('wall_s', rows[-1].get('failed'))}", flush=True)
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / f"{scene}.json").write_text(json.dumps(rows, indent=2))
        caption = (f"{scene} ({spec['deck']}, {args.preset} preset, {args.np} ranks, "
                   f"{spec['fixed']}); reference = first row")
        table = relative(rows, spec["runout"])
        print(f"\n{caption}\n" + "\n".join(table) + "\n", flush=True)
        command = f"python bench/bench_scene_error.py --scene {scene} --preset {args.preset} --np {args.np}"
        write_table(args.table_dir / f"bench_scene_error_{scene}.md", caption, table, command,
                    [r["git_revision"] for r in rows if r.get("git_revision")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
