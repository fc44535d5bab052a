"""Angle of repose of a heap from particle positions (2-D, or a 3-D slab seen side-on).

The free surface is the highest particle top ``y + r`` in bins along ``x``.
Each flank is fitted by least squares between ``lo`` and ``hi`` of the heap
height, which leaves out the rounded cap and the scattered toe; the angle is
``atan(|slope|)``. This is the usual static angle of repose of a poured heap
(e.g. Zhou et al. 2002, Powder Technol. 125:45, who also fit the flank).
"""

from __future__ import annotations

import math

import numpy as np


def surface_profile(x, y, radius, bin_width):
    """Bin centres and the highest ``y + r`` in each occupied bin along x."""
    x, top = np.asarray(x, float), np.asarray(y, float) + np.asarray(radius, float)
    edges = np.arange(x.min(), x.max() + bin_width, bin_width)
    index = np.clip(np.digitize(x, edges) - 1, 0, len(edges) - 2)
    heights = np.full(len(edges) - 1, np.nan)
    np.fmax.at(heights, index, top)
    centres = 0.5 * (edges[:-1] + edges[1:])
    keep = ~np.isnan(heights)
    return centres[keep], heights[keep]


def heap_angle(x, y, radius, bin_width=None, base=None, lo=0.2, hi=0.8):
    """Left, right and mean flank angles in degrees of a heap centred anywhere in x.

    ``base`` is the floor level (default: the lowest particle bottom);
    ``bin_width`` defaults to one mean diameter.
    """
    if not 0.0 <= lo < hi <= 1.0:
        raise ValueError(f"need 0 <= lo < hi <= 1, got lo={lo}, hi={hi}")
    radius = np.asarray(radius, float)
    if len(radius) < 10:
        raise ValueError(f"a heap needs at least 10 particles, got {len(radius)}")
    width = bin_width if bin_width is not None else 2.0 * radius.mean()
    centres, heights = surface_profile(x, y, radius, width)
    floor = base if base is not None else float(np.min(np.asarray(y, float) - radius))
    heights = heights - floor
    peak = int(np.argmax(heights))
    top = heights[peak]
    angles = {}
    for side, sl in (("left", slice(0, peak + 1)), ("right", slice(peak, None))):
        xs, hs = centres[sl], heights[sl]
        band = (hs >= lo * top) & (hs <= hi * top)
        if np.count_nonzero(band) < 3:
            raise ValueError(f"the {side} flank has fewer than 3 surface bins between "
                             f"{lo:.0%} and {hi:.0%} of the heap height")
        slope = np.polyfit(xs[band], hs[band], 1)[0]
        angles[side] = math.degrees(math.atan(abs(slope)))
    angles["mean"] = 0.5 * (angles["left"] + angles["right"])
    angles["height"] = float(top)
    return angles
