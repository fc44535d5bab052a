"""Project LAMMPS plugins: sources, build folder and the launcher hook.

The lammps wheel's ``lmp`` launcher calls every entry point in group
``lammps.plugins`` and adds the returned folders to ``LAMMPS_PLUGIN_PATH``;
LAMMPS then loads each ``*plugin.so`` there at start-up.
"""

import os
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


def plugin_path() -> str:
    """Entry point: the folder holding the built ``*plugin.so`` files."""
    export_run_environment()
    return str(BUILD_DIR)
