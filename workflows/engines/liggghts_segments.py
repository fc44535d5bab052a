"""Checkpoints, resume and a wall-time limit for the LIGGGHTS chute, driven from outside LIGGGHTS.

LIGGGHTS-PUBLIC 3.8 has no `python` command, no string tests and no
is_file(), so the checkpoints of the LAMMPS decks (decks/include/checkpoint*.in)
cannot run inside it. The runner cuts the flow into segments instead: each
segment is one LIGGGHTS launch that starts from the last checkpoint (or the
start file), runs to the next multiple of `checkpoint_every` steps and writes
`next.restart` (decks/liggghts/chute.liggghts: `segment_steps`,
`from_restart`, `restart_in`). Between launches the runner

* appends the segment's outputs to the run's own: forces.txt rows and
  dump.flow frames after the last step already written (the segment's dump
  repeats its first step's frame), log.liggghts;
* then seals the checkpoint: renames next.restart to ckpt_<step>.restart and
  writes checkpoint/index.json (atomically), with the size of every output at
  that step; the last two checkpoints are kept.

A checkpoint is complete or absent: a launch killed before its end leaves
only its segment folder, which the next launch replaces. A resume cuts every
output back to its size at the last sealed checkpoint (a kill between the
merge and the seal leaves longer outputs) and goes on from there. Resuming a
finished run (run.json written) does nothing and says so; resuming with other
deck variables is refused, naming them. `max_wall_s`: a segment is not begun
when the last one's wall time would take the run past the limit; the run
stops with status 75 and `resume 1` carries it on.
"""

from __future__ import annotations

import json
import shutil
import time
from pathlib import Path

from postprocess.io.output import write_atomic, write_json

STOPPED_FOR_TIME = 75          # EX_TEMPFAIL, as the LAMMPS decks (docs/checkpoints.md)
OUTPUTS = ("forces.txt", "dump.flow", "log.liggghts")
KEEP = 2


class Stopped(Exception):
    """The wall-time limit stopped the run between segments."""


def _index(ck: Path) -> dict:
    path = ck / "index.json"
    return json.loads(path.read_text()) if path.is_file() else {"checkpoints": [], "segments": []}


def _sizes(out: Path) -> dict:
    return {name: (out / name).stat().st_size if (out / name).is_file() else 0 for name in OUTPUTS}


def _cut_back(out: Path, sizes: dict) -> None:
    for name in OUTPUTS:
        path = out / name
        if not path.is_file():
            continue
        if sizes.get(name, 0) == 0:
            path.unlink()
        elif path.stat().st_size > sizes[name]:
            with open(path, "r+b") as f:
                f.truncate(sizes[name])


def _frames(data: bytes):
    """(timestep, bytes) of each frame of a LAMMPS text dump."""
    marker = b"ITEM: TIMESTEP\n"
    starts = []
    k = data.find(marker)
    while k >= 0:
        starts.append(k)
        k = data.find(marker, k + 1)
    for a, b in zip(starts, starts[1:] + [len(data)]):
        step = int(data[a + len(marker):data.index(b"\n", a + len(marker))])
        yield step, data[a:b]


def merge(segment: Path, out: Path, after: int) -> None:
    """Append the segment's rows and frames past step `after` to the run's outputs."""
    forces = segment / "forces.txt"
    if forces.is_file():
        lines = forces.read_bytes().splitlines(keepends=True)
        have = (out / "forces.txt").is_file()
        keep = [ln for ln in lines if (ln.startswith(b"#") and not have) or
                (not ln.startswith(b"#") and ln.strip() and int(ln.split()[0]) > after)]
        with open(out / "forces.txt", "ab") as f:
            f.writelines(keep)
    dump = segment / "dump.flow"
    if dump.is_file():
        with open(out / "dump.flow", "ab") as f:
            for step, frame in _frames(dump.read_bytes()):
                if after == 0 or step > after:
                    f.write(frame)
    log = segment / "log.liggghts"
    if log.is_file():
        with open(out / "log.liggghts", "ab") as f:
            f.write(log.read_bytes())


def run_segments(out: Path, deck_vars: dict, launch, every: int, resume: bool, max_wall_s: float,
                 prepare) -> dict:
    """Run the deck in segments of `every` steps; `launch(vars)` runs LIGGGHTS once and returns its wall
    time, `prepare()` writes the meshes and start file of a fresh run. Returns the run's record fields."""
    ck = out / "checkpoint"
    index = _index(ck) if resume else {"checkpoints": [], "segments": []}
    if resume and (out / "run.json").is_file():
        print(f"liggghts_run: {out} finished already; nothing to do")
        return {}
    if resume and index["checkpoints"]:
        changed = sorted(k for k in set(index["variables"]) | set(deck_vars)
                         if k not in ("out",) and index["variables"].get(k) != deck_vars.get(k))
        if changed:
            def shown(value):
                return "(the deck's default)" if value is None else value
            raise ValueError("resume with other variables: " + ", ".join(
                f"{k} {shown(index['variables'].get(k))} -> {shown(deck_vars.get(k))}" for k in changed))
        _cut_back(out, index["checkpoints"][-1]["sizes"])
    else:
        shutil.rmtree(ck, ignore_errors=True)
        for name in (*OUTPUTS, "values.txt", "dump.deposit", "run.json"):
            (out / name).unlink(missing_ok=True)
        prepare()
        index = {"checkpoints": [], "segments": [], "variables": dict(deck_vars)}
    ck.mkdir(parents=True, exist_ok=True)
    for stray in ck.glob("ckpt_*.restart"):
        if stray.name not in {c["file"] for c in index["checkpoints"]}:
            stray.unlink()
    started, last_wall = time.perf_counter(), 0.0
    while True:
        last = index["checkpoints"][-1] if index["checkpoints"] else None
        if max_wall_s > 0 and time.perf_counter() - started + last_wall > max_wall_s:
            raise Stopped(f"max_wall_s {max_wall_s:g} reached at step {last['step'] if last else 0}; "
                          "continue with -var resume 1")
        segment = ck / "segment"
        shutil.rmtree(segment, ignore_errors=True)
        segment.mkdir()
        variables = {**deck_vars, "out": str(segment), "segment_steps": str(every),
                     "from_restart": "1" if last else "0",
                     "restart_in": str(ck / last["file"]) if last else "none"}
        last_wall = launch(variables)
        after = last["step"] if last else 0
        values = dict(line.split(None, 1) for line in (segment / "values.txt").read_text().splitlines() if line)
        end = int(values["segment_end"]) if "segment_end" in values else int(values["steps"])
        merge(segment, out, after)
        index["segments"].append({"first_step": after, "last_step": end, "wall_s": round(last_wall, 3)})
        if not (segment / "next.restart").is_file():    # the flow's end: the deposit, the values
            shutil.move(segment / "dump.deposit", out / "dump.deposit")
            shutil.move(segment / "values.txt", out / "values.txt")
            write_json(ck / "index.json", index)
            shutil.rmtree(segment)
            return {"segments": index["segments"], "wall_s": sum(s["wall_s"] for s in index["segments"])}
        name = f"ckpt_{end}.restart"
        (segment / "next.restart").rename(ck / name)
        index["checkpoints"].append({"step": end, "file": name, "sizes": _sizes(out)})
        for old in index["checkpoints"][:-KEEP]:
            (ck / old["file"]).unlink(missing_ok=True)
        index["checkpoints"] = index["checkpoints"][-KEEP:]
        write_atomic(ck / "index.json", (json.dumps(index, indent=1) + "\n").encode())
