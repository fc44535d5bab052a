"""Test helpers over postprocess.io.dump: frames as (timestep, columns) pairs."""

from postprocess.io.dump import iter_frames
from postprocess.io.dump import read_last as _read_last


def read_frames(path):
    return [(f.timestep, f.columns) for f in iter_frames(path)]


def read_last(path):
    return _read_last(path).columns
