"""Whether two frames at one timestep are the same state: the frame a restarted run writes again.

A run continued with ``read_restart`` writes its first step, which the run
before it wrote last. The two frames hold the same atoms in the same state,
but not always the same numbers: ``read_restart`` maps atoms that had left
a periodic box back into it (a position shifted by a box length, its image
flag by one), where the earlier run's frame came before that step's
re-neighbouring. So along a periodic axis positions are compared
unwrapped (with image flags) or modulo the box length (without), to within
a few units of round-off in the box length; every other column, the box
and the atom set must be equal to the bit.
"""

from __future__ import annotations

import numpy as np

from postprocess.io.dump_frame import AXES, Frame, box_edges

ROUND_OFF = 8 * np.finfo(np.float64).eps    # relative to the box length


def same_frame(a: Frame, b: Frame) -> bool:
    """Equal step, box, atoms and values, up to periodic images (atoms in id order)."""
    if a.timestep != b.timestep or a.natoms != b.natoms or list(a.columns) != list(b.columns) \
            or list(a.text) != list(b.text) or not np.array_equal(a.box, b.box) or a.boundary != b.boundary:
        return False
    if (a.tilt is None) != (b.tilt is None) or (a.tilt is not None and not np.array_equal(a.tilt, b.tilt)):
        return False
    if not all(np.array_equal(a.text[k], b.text[k]) for k in a.text):
        return False
    compared = set()
    _, lengths = box_edges(a)
    for k, axis in enumerate(AXES):
        if not a.periodic(axis):
            continue
        image = "i" + axis
        for column, length in ((axis, lengths[k]), (axis + "s", 1.0), (axis + "u", lengths[k]),
                               (axis + "su", 1.0)):
            if column not in a.columns:
                continue
            compared.add(column)
            pa, pb = a.columns[column], b.columns[column]
            tolerance = ROUND_OFF * max(length, float(np.max(np.abs(pa), initial=0.0)))
            if column.endswith("u"):
                shift = np.zeros_like(pa)
            elif image in a.columns:
                shift = (a.columns[image] - b.columns[image]) * length
            else:
                shift = np.round((pb - pa) / length) * length
            if not np.all(np.abs(pa + shift - pb) <= tolerance):
                return False
        if image in a.columns and (axis in a.columns or axis + "s" in a.columns):
            compared.add(image)    # checked above, with the wrapped positions it shifts
    return all(np.array_equal(a.columns[k], b.columns[k], equal_nan=True) for k in a.columns if k not in compared)
