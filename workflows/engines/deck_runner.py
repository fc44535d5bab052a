"""Run one deck with ``lmp`` (serial or under the venv's ``mpirun``) and read its outputs.

Only files and the command line connect this to a deck: variables go in as
``-var``, results come back from ``OUT/result.json`` and ``OUT/run.json``.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

from workflows.engines.lammps_env import executable

PROJECT_ROOT = Path(__file__).resolve().parents[2]
_RUNNING: set[subprocess.Popen] = set()    # this process's deck runs, for end_running_decks


class DeckError(RuntimeError):
    """A deck run exited non-zero; carries the exit code and the output tail."""

    def __init__(self, deck: str, returncode: int, output: str):
        self.deck, self.returncode, self.output = deck, returncode, output
        tail = "\n".join(output.strip().splitlines()[-15:])
        super().__init__(f"{deck} exited with {returncode}:\n{tail}")


@dataclass
class DeckRun:
    out: Path
    output: str

    def result(self) -> dict:
        return json.loads((self.out / "result.json").read_text())

    def record(self) -> dict:
        return json.loads((self.out / "run.json").read_text())


def lmp_command(deck: str | Path, variables: dict | None = None, nprocs: int = 1) -> list[str]:
    cmd = [executable("lmp"), "-in", str(deck), "-log", "none", "-nocite"]
    for name, value in (variables or {}).items():
        cmd += ["-var", str(name), str(value)]
    if nprocs > 1:
        cmd = [executable("mpirun"), "-np", str(nprocs)] + cmd
    return cmd


def run_deck(deck: str | Path, out: str | Path, variables: dict | None = None,
             nprocs: int = 1, timeout: float = 600, check: bool = True,
             root: str | Path = PROJECT_ROOT) -> DeckRun:
    """Run ``deck`` from ``root`` (default the project root) with ``-var out OUT`` and the given variables."""
    out = Path(out).resolve()
    merged = {"preset": "tiny", **(variables or {}), "out": out}
    env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
    # lmp is a Python launcher that starts the LAMMPS binary, and mpirun starts ranks: killing only
    # the child would leave them running. Whatever ends the wait (the timeout, Ctrl-C, a SIGTERM
    # turned into SystemExit) ends the child's whole process tree.
    proc = subprocess.Popen(lmp_command(deck, merged, nprocs), cwd=root, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    _RUNNING.add(proc)
    try:
        stdout, stderr = proc.communicate(timeout=timeout)
    except BaseException:
        end_process_tree(proc)
        raise
    finally:
        _RUNNING.discard(proc)
    output = stdout + stderr
    if check and proc.returncode != 0:
        raise DeckError(str(deck), proc.returncode, output)
    return DeckRun(out=out, output=output)


def _stat_fields(stat: Path) -> list[str] | None:
    """The fields of /proc/PID/stat after "pid (comm) ": state, ppid, ...; None once PID has ended."""
    try:
        text = stat.read_text()
    except OSError:
        return None
    return text[text.rindex(")") + 2:].split()


def _descendants(pid: int) -> list[int]:
    """The processes below ``pid`` (children, their children, ...), from /proc."""
    children: dict[int, list[int]] = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        fields = _stat_fields(stat)
        if fields is not None:
            children.setdefault(int(fields[1]), []).append(int(stat.parent.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for its reaper is not)."""
    fields = _stat_fields(Path(f"/proc/{pid}/stat"))
    return fields is not None and fields[0] != "Z"


def end_process_tree(proc: subprocess.Popen, grace: float = 5.0) -> None:
    """SIGTERM to ``proc`` and every process below it, SIGKILL to those still running after ``grace``
    seconds; ``proc`` is reaped. The tree is read first: a child whose parent ends is handed to init."""
    tree = [proc.pid] + _descendants(proc.pid)
    for pid in tree:
        _signal(pid, signal.SIGTERM)
    try:
        proc.communicate(timeout=grace)
    except subprocess.TimeoutExpired:
        pass
    deadline = time.monotonic() + grace
    while time.monotonic() < deadline and any(_alive(pid) for pid in tree[1:]):
        time.sleep(0.05)
    for pid in tree:
        if _alive(pid):
            _signal(pid, signal.SIGKILL)
    proc.wait()


def _signal(pid: int, sig: int) -> None:
    try:
        os.kill(pid, sig)
    except ProcessLookupError:
        pass


def end_running_decks() -> None:
    """End every deck run of this process, with its process tree (a signal handler's last act
    before the process exits: workflows/sweeps/runner.py's pool workers)."""
    for proc in list(_RUNNING):
        end_process_tree(proc)


def snapshot_decks(out: Path) -> Path:
    """A fresh copy of decks/ under OUT/deck_snapshot, for runs that must not see later edits:
    LAMMPS and LIGGGHTS read include files when they reach them, not at the start."""
    root, tmp = out / "deck_snapshot", out / ".deck_snapshot.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(PROJECT_ROOT / "decks", tmp / "decks")
    shutil.rmtree(root, ignore_errors=True)
    os.replace(tmp, root)
    return root
