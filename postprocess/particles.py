"""Per-particle helpers shared by the analyses: dimension, masses, frames matched by id, unwrapping."""

from __future__ import annotations

import math
import warnings

import numpy as np

from postprocess.io.dump_frame import WrappedCoordinatesError


def frame_dimension(frame) -> int:
    """2 when every z is the same (LAMMPS writes z = 0 in 2-D runs), else 3."""
    if "z" not in frame or frame.natoms == 0:
        return 2
    z = frame["z"]
    return 2 if np.all(z == z[0]) else 3


def particle_masses(frame, density: float = 1.0, dimension: int | None = None) -> np.ndarray:
    """A ``mass`` column, else discs (2-D, pi r^2 per unit thickness) or spheres (3-D) of ``density``."""
    if "mass" in frame:
        return frame["mass"]
    if "radius" not in frame:
        raise ValueError(f"neither a mass nor a radius column; columns are {', '.join(frame.columns)}")
    r = frame["radius"]
    dim = dimension or frame_dimension(frame)
    return density * (math.pi * r**2 if dim == 2 else 4.0 / 3.0 * math.pi * r**3)


def split_threshold(radius) -> float:
    """The radius splitting small from large beads: the middle of the widest gap in the sorted radii."""
    r = np.unique(radius)
    if r.size < 2:
        raise ValueError("all particles have the same radius: no small and large classes")
    k = int(np.argmax(np.diff(r)))
    return float(0.5 * (r[k] + r[k + 1]))


def common_atoms(first_ids, last_ids, first_count: int, last_count: int) -> tuple[np.ndarray, np.ndarray]:
    """Masks of the atoms present in both of two frames, matched by id.

    ``*_ids`` are the frames' ``id`` columns (sorted, as the readers give
    them), or None for a dump without ids: its frames are then taken to hold
    the same atoms in the same order, which needs equal counts. The masked
    atoms come in the same (id) order in both frames.
    """
    if first_ids is None or last_ids is None:
        if first_count != last_count:
            raise ValueError(f"the frames hold {first_count} and {last_count} atoms and no id "
                             f"column to match them by")
        return np.ones(first_count, bool), np.ones(last_count, bool)
    common = np.intersect1d(first_ids, last_ids)
    return np.isin(first_ids, common), np.isin(last_ids, common)


class WrappedPositionsWarning(UserWarning):
    """Wrapped positions along a periodic axis are compared between frames, as the caller allowed."""


def unwrapped_positions(frame, axis: str, allow_wrapped: bool, warned: set, who: str) -> np.ndarray:
    """``frame.unwrapped(axis)``; with ``allow_wrapped``, the wrapped positions where the dump has
    nothing to unwrap by, warning once per axis (``warned`` holds the axes warned about)."""
    try:
        return frame.unwrapped(axis)
    except WrappedCoordinatesError as exc:
        if not allow_wrapped:
            raise
        if axis not in warned:
            warned.add(axis)
            warnings.warn(WrappedPositionsWarning(f"{who}: {exc}; comparing wrapped positions as asked"),
                          stacklevel=3)
        return frame[axis]
