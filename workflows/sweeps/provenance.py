"""What a committed product records about how it was made, and whether its inputs changed since.

A product (results/<study>/<spec>/provenance.json) records the command that
wrote it, the commits its runs ran at and whether the tree was dirty, the
machine (CPU model, cores), the date, and its inputs: the git blob of every
file under INPUT_ROOTS (the decks and their includes, the plugins, the
analyses, and the scene generators the decks run: workflows/geometry makes
the drum's particles) when it was written. ``changed_inputs`` lists the input files whose
content differs now, so the scorecard can call a product stale.
"""

from __future__ import annotations

import datetime
import os
import platform
import subprocess
import sys
from pathlib import Path

from workflows.engines.deck_runner import PROJECT_ROOT

# what a run reads: its deck and includes, the plugins LAMMPS loads, the analyses of its index
INPUT_ROOTS = ("decks", "lammps_plugins", "postprocess", "workflows/geometry")


def _git(*args: str) -> str:
    return subprocess.run(["git", "-C", str(PROJECT_ROOT), *args], capture_output=True, text=True,
                          timeout=60, check=True).stdout


def input_blobs(root: Path = PROJECT_ROOT) -> dict[str, str]:
    """The git blob hash of each tracked file under INPUT_ROOTS, as the working tree holds it."""
    files = [f for f in _git("ls-files", "--", *INPUT_ROOTS).split("\n") if f and (root / f).is_file()]
    hashes = _git("hash-object", "--", *files).split() if files else []
    return dict(zip(files, hashes))


def tree_dirty() -> bool:
    """Whether a tracked input (INPUT_ROOTS) differs from its commit; products and references written
    meanwhile do not count, or writing one would mark the next dirty."""
    return bool(_git("status", "--porcelain", "--untracked-files=no", "--", *INPUT_ROOTS).strip())


def machine() -> dict:
    model = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "system": platform.system()}


def record() -> dict:
    """The fields every product's provenance holds about its making."""
    try:
        inputs, dirty, commit = input_blobs(), tree_dirty(), _git("rev-parse", "--short=12", "HEAD").strip()
    except (OSError, subprocess.SubprocessError):
        inputs, dirty, commit = {}, None, "unknown"
    return {"command": " ".join([Path(sys.argv[0]).name, *sys.argv[1:]]), "written_at_commit": commit,
            "tree_dirty": dirty, "machine": machine(),
            "written": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "inputs": inputs}


def _same_outputs(path: str, then: str, now: str | None) -> bool:
    """Whether a file's content then and now are equal, or joined by changes a deck fingerprint proved
    to leave every output the same (results/equivalent_inputs.json, workflows.checks.deck_fingerprint)."""
    if now is None:
        return False
    steps = {(e["before"], e["after"]) for e in _equivalences() if e["path"] == path}
    seen, blob = set(), then
    while blob != now and blob not in seen:
        seen.add(blob)
        blob = next((b for a, b in steps if a == blob), blob)
    return blob == now


def _equivalences() -> list[dict]:
    import json

    path = PROJECT_ROOT / "results" / "equivalent_inputs.json"
    return json.loads(path.read_text()) if path.exists() else []


def changed_inputs(recorded: dict, root: Path = PROJECT_ROOT) -> list[str] | None:
    """The input files whose content differs now from what the product's runs read (or that are
    gone): against the blobs recorded when the product was written, and between that commit and
    each earlier commit a resumed sweep's runs ran at. None when the product records no inputs,
    so that nothing can be said."""
    if not recorded.get("inputs"):
        return None
    now = input_blobs(root)
    changed = {path for path, blob in recorded["inputs"].items() if not _same_outputs(path, blob, now.get(path))}
    written = recorded.get("written_at_commit")
    for commit in recorded.get("commits", []):
        if written and commit != written and not written.startswith(commit):
            try:
                changed |= set(_git("diff", "--name-only", commit, written, "--", *INPUT_ROOTS).split())
            except subprocess.SubprocessError:
                changed.add(f"(commit {commit} unknown to git)")
    return sorted(changed)
