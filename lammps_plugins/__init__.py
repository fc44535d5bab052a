"""Project LAMMPS plugins: sources, build folder and the launcher hook.

The lammps wheel's ``lmp`` launcher calls every entry point in group
``lammps.plugins`` and adds the returned folders to ``LAMMPS_PLUGIN_PATH``;
LAMMPS then loads each ``*plugin.so`` there at start-up.
"""

import os
import re
import subprocess
import sys
from pathlib import Path

BUILD_DIR = Path(__file__).resolve().parent / "build"
PROJECT_ROOT = BUILD_DIR.parent.parent


def _git_revision() -> str:
    try:
        out = subprocess.run(["git", "-C", str(PROJECT_ROOT), "rev-parse", "--short=12", "HEAD"],
                             capture_output=True, text=True, timeout=5, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def export_run_environment() -> None:
    """Set the variables the decks' run.json writer reads with ``getenv``."""
    from importlib import metadata

    env = os.environ
    env.setdefault("OMP_NUM_THREADS", "1")
    env.setdefault("GA_PYTHON", sys.executable)
    env.setdefault("GA_GIT_REV", _git_revision())
    env.setdefault("GA_LAMMPS_VERSION", metadata.version("lammps"))
    try:
        env.setdefault("GA_PLUGIN_VERSION", metadata.version("granular-avalanches"))
    except metadata.PackageNotFoundError:
        env.setdefault("GA_PLUGIN_VERSION", "unknown")


# what the decks' `shell` commands (through sh) can take unquoted as -var out
_SAFE_OUT = re.compile(r"[A-Za-z0-9_./+,=:@%-]+")


def unsafe_out_message(argv: list[str]) -> str | None:
    """The error for an ``-var out`` (or ``-v out``) value that sh would split or expand, else None."""
    for k in range(len(argv) - 2):
        if argv[k] in ("-var", "-v") and argv[k + 1] == "out" and not _SAFE_OUT.fullmatch(argv[k + 2]):
            return (f"ERROR: lmp: -var out {argv[k + 2]!r}: the decks pass the output folder to shell "
                    "commands; use letters, digits and _ . / + , = : @ % - only")
    return None


def plugin_path() -> str:
    """Entry point: the folder holding the built ``*plugin.so`` files.

    It runs before LAMMPS starts, so an output folder the decks cannot use stops here, named."""
    message = unsafe_out_message(sys.argv[1:])
    if message:
        print(message, file=sys.stderr)
        sys.exit(2)
    export_run_environment()
    return str(BUILD_DIR)
