"""A deck's checkpoints: which one a resumed run starts from, and its outputs cut back to it.

Called by the deck includes through LAMMPS ``shell`` (rank 0 only; LAMMPS reads
every input file on rank 0 and broadcasts it):

    python -m workflows.engines.checkpoint open OUT SCENE RESUME EVERY   # decks/include/checkpoint.in
    python -m workflows.engines.checkpoint variables OUT             # decks/include/checkpoint_run.in
    python -m workflows.engines.checkpoint seal OUT STAGE STEP END DONE WALL_S
    python -m workflows.engines.checkpoint continue OUT
    python -m workflows.engines.checkpoint budget OUT STEP NEXT PERIOD MAX_WALL_S   # checkpoint_budget.in

``open`` writes ``OUT/checkpoint/state.in``, the variables the includes read:
a fresh run (RESUME 0) clears ``OUT/checkpoint/`` and ``OUT/run.json``; a resumed
one names the newest sealed checkpoint, its stage and its step, and says so
when the run is already finished. ``variables``, at each stage, records the
index-style variables set by then (the command line's and the deck's
defaults), and refuses, in a resumed segment, any that differs from the value
an earlier segment ran with, naming it. ``seal`` renames the restart LAMMPS has
just written (``next.restart``, and the files fixes wrote beside it) to its final name, so that a stop during the
write leaves no file that a resume would read, records the size of every
output file at that step, and keeps the last two checkpoints. ``continue``
cuts each recorded output back to its size at the checkpoint and removes the
outputs written after it, so that the resumed segment appends each row once.

``budget`` decides, for -var max_wall_s, where the next chunk of a stage
ends: LAMMPS's own timers differ between ranks, and each rank would take its
own branch of the deck, so rank 0 decides here and the deck reads the
answer (``OUT/checkpoint/budget.in``) as one input line for all ranks.

``OUT/checkpoint/index.json`` holds the checkpoints and the segments (one per
run of the deck: first and last step, wall time, commit), which
``workflows.engines.runinfo`` copies into ``run.json``.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import time
from pathlib import Path

from postprocess.io.output import write_atomic

CHECKPOINT_DIR = "checkpoint"
KEEP = 2
# how a run is kept and stopped, not what it computes: these may change between segments. (accel
# may not: the /opt twins' wall fixes are other styles, whose restart state the stock ones do not take.)
OPERATIONAL = {"resume", "checkpoint_every", "max_wall_s", "out", "ga_python"}
# files of the run folder that are not the deck's outputs: its log and record, and the sweep runner's
_NOT_OUTPUTS = {"log.lammps", ".variables.txt", ".variables.stage.txt", "run.json",
                "attempts.log", "failed.json", "products.json"}


class CheckpointError(Exception):
    """A resume that cannot go on, in one printable line."""


def _index_path(out: Path) -> Path:
    return out / CHECKPOINT_DIR / "index.json"


def load_index(out: Path) -> dict | None:
    try:
        return json.loads(_index_path(out).read_text())
    except FileNotFoundError:
        return None


def _save_index(out: Path, index: dict) -> None:
    write_atomic(_index_path(out), json.dumps(index, indent=1, sort_keys=True).encode())


def _outputs(out: Path) -> dict[str, int]:
    """Every output file under OUT (outside checkpoint/) and its size in bytes."""
    sizes = {}
    for path in sorted(out.rglob("*")):
        rel = path.relative_to(out)
        if rel.parts[0] == CHECKPOINT_DIR or rel.name in _NOT_OUTPUTS or rel.name.endswith(".tmp") \
                or not path.is_file():
            continue
        sizes[str(rel)] = path.stat().st_size
    return sizes


def drop_repeated_titles(path: Path) -> bool:
    """Remove from a fix ave/time file the title block that its reopening on a resume wrote again.

    LAMMPS writes the title lines when the fix first writes a row, after the resumed
    segment's outputs were cut back, so they land below the rows of the segments before.
    The file is rewritten in place, not replaced: LAMMPS keeps it open for appending, and
    its next rows go to the new end."""
    with open(path, "rb") as fh:
        if fh.read(1) != b"#":
            return False
        lines = (b"#" + fh.read()).splitlines(keepends=True)
    head = 0
    while head < len(lines) and lines[head].startswith(b"#"):
        head += 1
    block = lines[:head]
    kept, k, dropped = lines[:head], head, False
    while k < len(lines):
        if lines[k:k + head] == block:
            k += head
            dropped = True
            continue
        kept.append(lines[k])
        k += 1
    if dropped:
        with open(path, "r+b") as fh:
            data = b"".join(kept)
            fh.write(data)
            fh.truncate(len(data))
    return dropped


def _tidied_outputs(out: Path) -> dict[str, int]:
    """The outputs' sizes once the title blocks a resume repeated are gone (drop_repeated_titles)."""
    for rel in _outputs(out):
        drop_repeated_titles(out / rel)
    return _outputs(out)


def _physics(variables: dict[str, str]) -> dict[str, str]:
    return {k: v for k, v in variables.items() if k not in OPERATIONAL and not k.startswith("ckpt_")}


def checkpoint_every(text: str) -> int:
    """-var checkpoint_every: "auto" (-1: the deck's default) or a whole number of steps >= 0."""
    if text == "auto":
        return -1
    try:
        steps = int(text)
    except ValueError:
        steps = -1
    if steps < 0:
        raise CheckpointError(f"-var checkpoint_every must be auto or a number of steps >= 0, got {text}")
    return steps


def _state(every: int, resume_stage=0, resume_step=0, resume_end=0, done=0, restart="none", finished=0,
           resumed=0) -> str:
    lines = [
        "# written by python -m workflows.engines.checkpoint open; read by decks/include/checkpoint.in",
        f"variable ckpt_every_given equal {every}",
        f"variable ckpt_resumed equal {resumed}",
        f"variable ckpt_finished equal {finished}",
        f"variable ckpt_resume_stage equal {resume_stage}",
        f"variable ckpt_resume_step equal {resume_step}",
        f"variable ckpt_resume_end equal {resume_end}",
        f"variable ckpt_resume_done equal {done}",
        f"variable ckpt_restart string {restart}",
    ]
    return "\n".join(lines) + "\n"


def _new_segment(first_stage: int, first_step: int) -> dict:
    return {"first_stage": first_stage, "first_step": first_step, "last_step": first_step, "wall_s": 0.0,
            "commit": os.environ.get("GA_GIT_REV", "unknown"), "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "epoch": time.time()}


# seconds kept, under -var max_wall_s, for the checkpoint and the exit; the margin on the measured step time
BUDGET_KEEP_S = 5.0
BUDGET_MARGIN = 1.25


def budget(out: Path, step: int, next_step: int, period: int, max_wall_s: float) -> str:
    """Where the chunk from ``step`` ends under max_wall_s: budget.in sets ckpt_next, or ckpt_out_of_time 1.

    The chunk ends at the last multiple of ``period`` that the measured time per step (x 1.25) reaches
    with 5 s left; the first chunk after a step not yet timed (a new segment, a stage that restarts
    the step count) is one period."""
    index = load_index(out)
    segment = index["segments"][-1]
    now = time.time()
    left = max_wall_s - (now - segment["epoch"]) - BUDGET_KEEP_S
    mark = segment.get("mark")
    if mark and step > mark[1]:
        fit = int(max(left, 0.0) / (BUDGET_MARGIN * (now - mark[0]) / (step - mark[1])))
    else:
        fit = period if left > 0 else 0
    segment["mark"] = [now, step]
    _save_index(out, index)
    reach = (step + fit) // period * period
    if reach <= step:
        lines = ["variable ckpt_out_of_time equal 1"]
    elif reach < next_step:
        lines = [f"variable ckpt_next equal {reach}", "variable ckpt_forced equal 1"]
    else:
        lines = []
    write_atomic(out / CHECKPOINT_DIR / "budget.in", ("\n".join(lines) + "\n").encode())
    return f"{left:.1f} s left of max_wall_s"


def open_run(out: Path, scene: str, resume: bool, every_text: str) -> str:
    """Prepare OUT for a fresh or a resumed segment; returns the message for the log."""
    try:
        every = checkpoint_every(every_text)
    except CheckpointError as exc:
        raise CheckpointError(f"{scene}: {exc}") from None
    folder = out / CHECKPOINT_DIR
    index = load_index(out) if resume else None
    if resume and index is not None and index.get("finished"):
        write_atomic(folder / "state.in", _state(every, finished=1).encode())
        return f"resume: the run in {out} is finished (run.json); nothing to do"
    if resume and index is not None:
        if index["scene"] != scene:
            raise CheckpointError(f"resume: {out} holds a run of the {index['scene']} deck, not of {scene}")
    if resume and index is not None and index["checkpoints"]:
        last = index["checkpoints"][-1]
        if not (folder / last["file"]).is_file():
            raise CheckpointError(f"resume: {folder / last['file']} is named in index.json but missing")
        index["segments"].append(_new_segment(last["stage"], last["step"]))
        _save_index(out, index)
        write_atomic(folder / "state.in", _state(every, last["stage"], last["step"], last["end"], last["done"],
                                                 str(folder / last["file"]), resumed=1).encode())
        return (f"resume: from {folder / last['file']}, stage {last['stage']}, step {last['step']}"
                + (" (the stage's end)" if last["done"] else f" of {last['end']}"))
    note = f"resume: no checkpoint in {out}; starting at step 0" if resume else "fresh run"
    shutil.rmtree(folder, ignore_errors=True)
    (out / "run.json").unlink(missing_ok=True)
    folder.mkdir(parents=True)
    _save_index(out, {"scene": scene, "variables": None, "checkpoints": [], "segments": [_new_segment(0, 0)],
                      "finished": False})
    write_atomic(folder / "state.in", _state(every).encode())
    return note


def check_variables(out: Path) -> str:
    """Record the parameters set by this stage; refuse those that differ from an earlier segment's."""
    from workflows.engines.runinfo import parse_variables

    listing = out / ".variables.stage.txt"
    variables = _physics(parse_variables(listing.read_text(errors="replace"), style="index"))
    listing.unlink()
    index = load_index(out)
    recorded = index["variables"] or {}
    # (a parameter the earlier segments did not reach yet has not been used: it is recorded now)
    changed = sorted(k for k in variables if k in recorded and variables[k] != recorded[k])
    if changed:
        what = "; ".join(f"{k} {recorded[k]} -> {variables[k]}" for k in changed)
        raise CheckpointError(f"resume: the physics variables differ from the run in {out}: {what}")
    index["variables"] = {**recorded, **variables}
    _save_index(out, index)
    return "parameters recorded"


def seal(out: Path, stage: int, step: int, end: int, done: int, wall_s: float) -> str:
    folder = out / CHECKPOINT_DIR
    index = load_index(out)
    if index is None:
        raise CheckpointError(f"seal: no {_index_path(out)}; the deck did not run checkpoint open")
    seq = index["checkpoints"][-1]["seq"] + 1 if index["checkpoints"] else 1
    name = f"ckpt.{seq}.restart"
    # (with the restart, the files a fix writes beside it: fix rigid/small's bodies, next.restart.rigid)
    for companion in sorted(folder.glob("next.restart.*")):
        os.replace(companion, folder / (name + companion.name[len("next.restart"):]))
    os.replace(folder / "next.restart", folder / name)
    index["checkpoints"].append({"seq": seq, "file": name, "stage": stage, "step": step, "end": end, "done": done,
                                 "outputs": _tidied_outputs(out), "sealed": time.time()})
    for old in index["checkpoints"][:-KEEP]:
        for path in [folder / old["file"], *folder.glob(old["file"] + ".*")]:
            path.unlink(missing_ok=True)
    index["checkpoints"] = index["checkpoints"][-KEEP:]
    index["segments"][-1].update(last_step=step, wall_s=round(wall_s, 3))
    _save_index(out, index)
    return f"checkpoint {folder / name}: stage {stage}, step {step}"


def continue_run(out: Path) -> str:
    """Cut OUT's outputs back to the newest checkpoint's record."""
    index = load_index(out)
    last = index["checkpoints"][-1]
    recorded = last["outputs"]
    for rel, size in _outputs(out).items():
        path = out / rel
        if rel not in recorded:
            if path.stat().st_mtime >= last["sealed"]:
                path.unlink()
            continue
        if size < recorded[rel]:
            raise CheckpointError(f"continue: {path} has {size} bytes, {recorded[rel]} at the checkpoint: "
                                  "the deck rewrote it instead of appending")
        if size > recorded[rel]:
            os.truncate(path, recorded[rel])
    missing = [rel for rel in recorded if not (out / rel).is_file()]
    if missing:
        raise CheckpointError(f"continue: outputs of the checkpoint are gone: {', '.join(missing)}")
    return f"outputs cut back to step {last['step']}"


def finish(out: Path, last_step: int, wall_s: float) -> list[dict]:
    """Close the current segment and mark the run finished; returns the segments for run.json."""
    index = load_index(out)
    if index is None:
        return []
    _tidied_outputs(out)
    index["segments"][-1].update(last_step=last_step, wall_s=round(wall_s, 3))
    index["finished"] = True
    _save_index(out, index)
    return index["segments"]


def _status(out: Path, text: str, error: bool) -> None:
    """OUT/checkpoint/status.in, which the include reads after the shell command: the message in
    LAMMPS's log, and a stop on an error (a shell command's exit status does not reach the deck)."""
    words = text.replace("'", "`")
    lines = [f"print 'ERROR: {words}'", "quit 2"] if error else [f"print '{words}'"]
    (out / CHECKPOINT_DIR).mkdir(parents=True, exist_ok=True)
    write_atomic(out / CHECKPOINT_DIR / "status.in", ("\n".join(lines) + "\n").encode())


def main(argv: list[str]) -> int:
    usage = ("usage: python -m workflows.engines.checkpoint open OUT SCENE RESUME EVERY | "
             "variables OUT | seal OUT STAGE STEP END DONE WALL_S | continue OUT | "
             "budget OUT STEP NEXT PERIOD MAX_WALL_S")
    actions = {("open", 5): lambda: open_run(Path(argv[1]), argv[2], argv[3] == "1", argv[4]),
               ("seal", 7): lambda: seal(Path(argv[1]), int(argv[2]), int(argv[3]), int(argv[4]), int(argv[5]),
                                        float(argv[6])),
               ("continue", 2): lambda: continue_run(Path(argv[1])),
               ("variables", 2): lambda: check_variables(Path(argv[1])),
               ("budget", 6): lambda: budget(Path(argv[1]), int(argv[2]), int(argv[3]), int(argv[4]),
                                             float(argv[5]))}
    action = actions.get((argv[0] if argv else "", len(argv)))
    if action is None:
        print(usage, file=sys.stderr)
        return 2
    try:
        _status(Path(argv[1]), action(), error=False)
    except (CheckpointError, OSError, ValueError, KeyError) as exc:
        message = str(exc) if isinstance(exc, CheckpointError) else f"checkpoint {argv[0]}: {exc}"
        _status(Path(argv[1]), message, error=True)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
