"""Write a deck's ``run.json`` from the variable listing LAMMPS leaves behind.

Called by ``decks/include/run_json.in`` through LAMMPS ``shell`` (rank 0 only):

    python -m workflows.engines.runinfo OUTDIR SCENE NPROCS WALL_S [STEP]

It reads ``OUTDIR/.variables.txt`` (``info variables`` output), writes
``OUTDIR/run.json`` under a temporary name and renames it, then removes the
listing. With STEP (the last step), it closes the run's last segment in
``OUTDIR/checkpoint/index.json`` (workflows.engines.checkpoint) and writes
the segments: one per run of the deck, a resumed run's included, and
``wall_s`` their sum.
"""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path

from postprocess.io.output import write_json
from workflows.engines.checkpoint import finish

# "Variable[  3]: name,   style = index,   def = value"
_LINE = re.compile(r"^Variable\[\s*\d+\]:\s*(\S+?),\s*style\s*=\s*(\S+?),\s*def\s*=\s?(.*)$")
# bookkeeping variables of the include files, not the user's parameters
_INTERNAL = re.compile(r"^(run_t[01]|ga_python|guard_.*|ckpt_.*)$")


def parse_variables(text: str, style: str | None = None) -> dict[str, str]:
    """Map variable name to its definition, from ``info variables`` output (only ``style``'s, if given)."""
    found = {}
    for line in text.splitlines():
        m = _LINE.match(line.strip())
        if m and not _INTERNAL.match(m.group(1)) and style in (None, m.group(2)):
            found[m.group(1)] = m.group(3).strip()
    return found


def recorded_number(record: dict, name: str) -> float:
    """A deck variable's number from a run.json record: its value (the last word of an
    equal-style "formula value"), or the formula where the value reads "(undefined)" after
    the run (a region's rotation variable)."""
    words = str(record["variables"][name]).split()
    try:
        return float(words[-1])
    except ValueError:
        return float(words[0])


def main(argv: list[str]) -> int:
    if len(argv) not in (4, 5):
        print("usage: python -m workflows.engines.runinfo OUTDIR SCENE NPROCS WALL_S [STEP]", file=sys.stderr)
        return 2
    out, scene, nprocs, wall = Path(argv[0]), argv[1], int(argv[2]), float(argv[3])
    segments = finish(out, int(argv[4]), wall) if len(argv) == 5 else []
    listing = out / ".variables.txt"
    try:
        variables = parse_variables(listing.read_text(errors="replace"))
    except OSError as exc:
        print(f"runinfo: {listing}: {exc.strerror}", file=sys.stderr)
        return 2
    record = {
        "deck": scene,
        "preset": variables.get("preset"),
        "out": str(out),
        "variables": variables,
        "lammps_version": os.environ.get("GA_LAMMPS_VERSION", "unknown"),
        "plugin_version": os.environ.get("GA_PLUGIN_VERSION", "unknown"),
        "git_revision": os.environ.get("GA_GIT_REV", "unknown"),
        "nprocs": nprocs,
        "wall_s": round(sum(s["wall_s"] for s in segments), 3) if segments else wall,
        "segments": segments,
        "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    write_json(out / "run.json", record, sort_keys=True)
    listing.unlink()
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
