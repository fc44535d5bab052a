"""Whether a run folder's outputs are whole: every row and frame once, in order, to the run's last step.

    python -m workflows.checks.outputs_complete RUN_DIR [--json OUT.json]

For a run that was stopped and resumed (docs/checkpoints.md), and for any
other. Each `fix ave/time` file (its first line "# Time-averaged data for
fix ...") and each LAMMPS dump (text, plain or compressed, or binary: the
reader of postprocess.io) is read for its steps, which must rise by one stride with
no step missing or repeated; a title block written again in the middle of a
file is reported. The last step of each must lie within one stride of the
run's last step (run.json's `steps`, the last segment's `last_step`), so a
file that stopped early fails. Exit status 0 when every file is whole, 1
otherwise, 2 for a folder with no run.json.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from postprocess.io.dump import DumpFormatError, is_binary, iter_frames
from postprocess.io.dump_text import compression
from postprocess.io.output import write_json

_SKIPPED = {"log.lammps", "run.json", "products.json", "attempts.log", "failed.json"}


def _table_steps(path: Path) -> tuple[list[int], int]:
    """The first column of a fix ave/time file's rows, and how many title blocks it holds."""
    steps, titles, in_title = [], 0, False
    with open(path, errors="replace") as fh:
        for line in fh:
            if line.startswith("#"):
                titles += not in_title
                in_title = True
                continue
            in_title = False
            if line.strip():
                steps.append(int(line.split()[0]))
    return steps, titles


def _verdict(steps: list[int], last_step: int) -> tuple[str, int | None]:
    if not steps:
        return "empty", None
    strides = {b - a for a, b in zip(steps, steps[1:])}
    if any(s <= 0 for s in strides):
        repeated = next(b for a, b in zip(steps, steps[1:]) if b <= a)
        return f"step {repeated} repeated or out of order", None
    if len(strides) > 1:
        stride = min(strides)
        gap = next(a for a, b in zip(steps, steps[1:]) if b - a != stride)
        return f"rows missing after step {gap}", stride
    stride = strides.pop() if strides else None
    if stride is not None and last_step - steps[-1] >= stride:
        return f"ends at step {steps[-1]}, {last_step - steps[-1]} steps before the run's end", stride
    return "whole", stride


def check(run_dir: Path) -> dict:
    record = json.loads((run_dir / "run.json").read_text())
    segments = record.get("segments") or []
    last_step = segments[-1]["last_step"] if segments else record.get("steps")
    files = {}
    for path in sorted(p for p in run_dir.iterdir() if p.is_file() and p.name not in _SKIPPED
                       and p.suffix not in (".jpg", ".png", ".json", ".data")):
        titles = 0
        try:
            with open(path, "rb") as fh:
                head = fh.read(64)
            if head.startswith(b"# Time-averaged data for fix"):
                steps, titles = _table_steps(path)
            elif compression(path) or head.startswith(b"ITEM:") or is_binary(path):
                steps = [frame.timestep for frame in iter_frames(path)]
            else:
                continue
        except (DumpFormatError, ValueError, IndexError) as exc:
            files[path.name] = {"verdict": f"unreadable: {exc}"}
            continue
        verdict, stride = _verdict(steps, last_step)
        if titles > 1 and verdict == "whole":
            verdict = f"{titles} title blocks"
        files[path.name] = {"rows": len(steps), "first": steps[0] if steps else None,
                            "last": steps[-1] if steps else None, "stride": stride, "verdict": verdict}
    return {"run": str(run_dir), "last_step": last_step, "segments": len(segments),
            "segment_steps": [[s["first_step"], s["last_step"]] for s in segments],
            "contiguous": all(b["first_step"] == a["last_step"] for a, b in zip(segments, segments[1:])),
            "files": files, "whole": all(f["verdict"] == "whole" for f in files.values())}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="workflows.checks.outputs_complete", description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--json", type=Path, help="write the report here")
    args = parser.parse_args(argv)
    if not (args.run_dir / "run.json").is_file():
        print(f"ERROR: {args.run_dir}: no run.json (not a finished run of a deck)", file=sys.stderr)
        return 2
    report = check(args.run_dir)
    report["whole"] = report["whole"] and report["contiguous"]
    for name, entry in report["files"].items():
        rows = f"{entry['rows']} rows, steps {entry['first']}..{entry['last']} by {entry['stride']}" \
            if "rows" in entry else ""
        print(f"{name}: {entry['verdict']}{'; ' + rows if rows else ''}")
    print(f"segments {report['segment_steps']}: {'contiguous' if report['contiguous'] else 'NOT contiguous'}; "
          f"{'whole' if report['whole'] else 'NOT whole'}")
    if args.json:
        write_json(args.json, report)
    return 0 if report["whole"] else 1


if __name__ == "__main__":
    sys.exit(main())
