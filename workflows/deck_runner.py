"""Run one deck with ``lmp`` (serial or under the venv's ``mpirun``) and read its outputs.

Only files and the command line connect this to a deck: variables go in as
``-var``, results come back from ``OUT/result.json`` and ``OUT/run.json``.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from workflows.lammps_env import executable

PROJECT_ROOT = Path(__file__).resolve().parent.parent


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
    proc = subprocess.run(lmp_command(deck, merged, nprocs), cwd=root, env=env,
                          capture_output=True, text=True, timeout=timeout)
    output = proc.stdout + proc.stderr
    if check and proc.returncode != 0:
        raise DeckError(str(deck), proc.returncode, output)
    return DeckRun(out=out, output=output)


def snapshot_decks(out: Path) -> Path:
    """A fresh copy of decks/ under OUT/deck_snapshot, for runs that must not see later edits:
    LAMMPS and LIGGGHTS read include files when they reach them, not at the start."""
    root, tmp = out / "deck_snapshot", out / ".deck_snapshot.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    shutil.copytree(PROJECT_ROOT / "decks", tmp / "decks")
    shutil.rmtree(root, ignore_errors=True)
    os.replace(tmp, root)
    return root
