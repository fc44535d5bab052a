"""Vortices of a gridded velocity field in the frame moving with an avalanche (study 000, Fig. 1a).

The field (postprocess.fronts.velocity_field) is cut by the axis of motion,
the line across = ``axis_at`` through the centroid: a pair of counter-
rotating vortices shows as circulations of opposite sign in the two halves.
Circulation of a half: Gamma = sum of vorticity x cell area over its
occupied cells (Stokes' theorem on the cells' union). Centre of a half's
vortex: the vorticity-weighted mean position of its cells whose vorticity
has the sign of that half's circulation.
"""

from __future__ import annotations

import numpy as np


def vortex_pair(field: dict, axis_at: float) -> dict:
    ex, ey = np.asarray(field["x_edges"]), np.asarray(field["y_edges"])
    w = np.asarray(field["vorticity"], float)
    cx, cy = 0.5 * (ex[1:] + ex[:-1]), 0.5 * (ey[1:] + ey[:-1])
    gx, gy = np.meshgrid(cx, cy)
    area = (ex[1] - ex[0]) * (ey[1] - ey[0])
    out = {}
    for name, side in (("left", gx < axis_at), ("right", gx >= axis_at)):
        cells = side & np.isfinite(w)
        gamma = float(np.sum(w[cells]) * area)
        turning = cells & (np.sign(w) == np.sign(gamma)) if gamma != 0 else np.zeros_like(cells)
        weight = np.abs(w[turning])
        centre = ([float(np.dot(weight, gx[turning]) / weight.sum()),
                   float(np.dot(weight, gy[turning]) / weight.sum())] if weight.sum() > 0 else None)
        out[f"circulation_{name}"] = gamma
        out[f"vortex_{name}"] = centre
    return out
