"""The one place that makes the lammps wheel usable from Python and tests.

The wheel's ``liblammps.so`` links ``libmpi.so.12`` from the ``mpich`` wheel,
which sits in ``<venv>/lib`` where the dynamic loader does not look. Loading
it once with RTLD_GLOBAL satisfies liblammps without LD_LIBRARY_PATH.
A ``.pth`` hook written by ``make setup`` calls :func:`make_mpi_visible` at
interpreter start, so a bare ``from lammps import lammps`` works in the venv.
"""

from __future__ import annotations

import ctypes
import os
import sys
from pathlib import Path

VENV_BIN = Path(sys.prefix) / "bin"
_loaded = False


def _libmpi_path() -> Path | None:
    candidate = Path(sys.prefix) / "lib" / "libmpi.so.12"
    if candidate.exists():
        return candidate
    from importlib import metadata

    try:
        files = metadata.files("mpich") or []
    except metadata.PackageNotFoundError:
        return None
    for f in files:
        if f.name == "libmpi.so.12":
            return Path(f.locate())
    return None


def make_mpi_visible() -> None:
    """Preload MPICH's libmpi so liblammps and mpi4py find it."""
    global _loaded
    if _loaded:
        return
    path = _libmpi_path()
    if path is not None:
        ctypes.CDLL(str(path), mode=ctypes.RTLD_GLOBAL)
        _loaded = True


def lammps(*args, **kwargs):
    """A ``lammps.lammps`` instance with MPI visible and project plugins on the path."""
    make_mpi_visible()
    import lammps_plugins

    plugin_dir = lammps_plugins.plugin_path()
    paths = os.environ.get("LAMMPS_PLUGIN_PATH", "")
    if plugin_dir not in paths.split(":"):
        os.environ["LAMMPS_PLUGIN_PATH"] = f"{plugin_dir}:{paths}" if paths else plugin_dir
    from lammps import lammps as _lammps

    return _lammps(*args, **kwargs)


def executable(name: str) -> str:
    """Path of a venv tool (``lmp``, ``mpirun``); never the system's Open MPI."""
    path = VENV_BIN / name
    if not path.exists():
        raise FileNotFoundError(f"{path} not found: run `make setup` first")
    return str(path)
