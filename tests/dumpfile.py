"""Minimal reader for the small text dumps the test decks write (one or more frames)."""

from pathlib import Path

import numpy as np


def read_frames(path):
    """List of (timestep, {column: float64 array}) for every frame in a text dump."""
    lines = Path(path).read_text().splitlines()
    frames, i = [], 0
    while i < len(lines):
        assert lines[i] == "ITEM: TIMESTEP", f"{path}:{i + 1}: expected ITEM: TIMESTEP"
        step = int(lines[i + 1])
        natoms = int(lines[i + 3])
        columns = lines[i + 8].split()[2:]
        rows = [line.split() for line in lines[i + 9:i + 9 + natoms]]
        data = np.array(rows, dtype=float).reshape(natoms, len(columns))
        frames.append((step, {c: data[:, k] for k, c in enumerate(columns)}))
        i += 9 + natoms
    return frames


def read_last(path):
    return read_frames(path)[-1][1]
