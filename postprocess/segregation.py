"""Segregation of a bidisperse mass: Lorenz curves and Gini coefficients (study 003, 3.3.1).

Layers are cut along the normal axis (the slope normal; y in 2-D dumps, z in
3-D). Depth is measured down from the top of the mass, so L(y*) is the share
of a species' area (2-D) or volume (3-D) above depth y* = y/y_max (eq. 3.2),
and G = 1 - 2 int_0^1 L dy* (eq. 3.3). Each particle's area or volume is split
exactly between the layers it crosses (disc segments, sphere caps), so the
result does not depend on the layer thickness once it is below d_s/2.

Sign convention (the study is ambiguous here): with the small beads gathered
at the base L_s stays near 0 until the base and G_s approaches
1 - (their share of the height), as in the study's Fig. 7b (0.86). With the
small beads on top L_s rises first and this formula gives a negative G_s;
the study prints 0.12 for that case (Fig. 7c), which is not what eq. 3.3
gives for a top layer. We report the signed value.
"""

from __future__ import annotations

import math

import numpy as np

from postprocess.analysis import Analysis, Param
from postprocess.params import THRESHOLD, axis, check_positive
from postprocess.particles import frame_dimension, split_threshold


def _disc_area_below(level, centre, r):
    """Area of discs (centre, r) below ``level`` (broadcasts)."""
    d = np.clip(level - centre, -r, r)
    # segment area below a chord at signed distance d from the centre
    return r**2 * (np.arccos(-d / r)) + d * np.sqrt(np.maximum(r**2 - d**2, 0.0))


def _sphere_volume_below(level, centre, r):
    h = np.clip(level - (centre - r), 0.0, 2 * r)
    return math.pi * h**2 * (3 * r - h) / 3.0


def layer_amounts(height, radius, edges, dimension):
    """Area (2-D) or volume (3-D) of each particle class between consecutive ``edges``."""
    below = _disc_area_below if dimension == 2 else _sphere_volume_below
    cumulative = np.array([below(level, height, radius).sum() for level in edges])
    return np.diff(cumulative)


def gini_from_lorenz(depth_fraction, lorenz):
    """G = 1 - 2 int_0^1 L dy* by the trapezoid rule."""
    return float(1.0 - 2.0 * np.trapezoid(lorenz, depth_fraction))


class Segregation(Analysis):
    """Lorenz curves and Gini coefficients of the small and large classes of each frame.

    Results: the last frame's scalars, ``depth_fraction``, ``lorenz_small``
    and ``lorenz_large`` (its curves), ``threshold``, ``layer``,
    ``normal_axis``, ``dimension``; ``series`` (per frame: timestep,
    gini_small, gini_large).
    """

    name = "segregation"
    summary = "Lorenz curves and Gini coefficients of the small and large beads (study 003)"
    params = (
        axis("normal_axis", None, "the slope normal (default y in 2-D dumps, z in 3-D)"),
        Param("layer", None, "layer thickness (default d_s/4, d_s the mean small diameter)"),
        THRESHOLD,
    )
    scalars = ("gini_small", "gini_large", "threshold", "layer")
    series_columns = ("timestep", "gini_small", "gini_large")
    csv_columns = ("depth_fraction", "lorenz_small", "lorenz_large")    # the last frame's curves
    has_plot = True

    def _check(self, values):
        check_positive(values, "layer", "threshold")
        return values

    def csv_rows(self):
        r = self.results
        return list(zip(r["depth_fraction"], r["lorenz_small"], r["lorenz_large"]))

    def report(self):
        r = self.results
        return f"gini_small = {r['gini_small']:.6g}, gini_large = {r['gini_large']:.6g}"

    def plot(self, path, last_frame):
        from postprocess.plots import lorenz_curves

        lorenz_curves(self.results, path)

    def _prepare(self):
        self._frames = []

    def _single_frame(self, frame):
        self._frames.append(self._one(frame))

    def _one(self, frame):
        dim = frame_dimension(frame)
        axis = self.normal_axis or ("y" if dim == 2 else "z")
        radius, height = frame["radius"], frame[axis]
        threshold = self.threshold or split_threshold(radius)
        small = radius < threshold
        if not small.any() or small.all():
            raise ValueError(f"radius threshold {threshold:g} "
                             f"leaves one class empty")
        d_small = 2.0 * radius[small].mean()
        layer = self.layer or d_small / 4.0
        top, bottom = float(np.max(height + radius)), float(np.min(height - radius))
        nlayers = max(int(math.ceil((top - bottom) / layer)), 1)
        edges = top - np.arange(nlayers + 1) * (top - bottom) / nlayers    # top down
        depth = (top - edges) / (top - bottom)
        curves = {}
        for name, members in (("small", small), ("large", ~small)):
            amounts = -layer_amounts(height[members], radius[members], edges, dim)
            lorenz = np.concatenate([[0.0], np.cumsum(amounts)]) / amounts.sum()
            curves[name] = lorenz
        return {
            "timestep": frame.timestep,
            "gini_small": gini_from_lorenz(depth, curves["small"]),
            "gini_large": gini_from_lorenz(depth, curves["large"]),
            "depth_fraction": depth.tolist(),
            "lorenz_small": curves["small"].tolist(),
            "lorenz_large": curves["large"].tolist(),
            "threshold": threshold,
            "layer": layer,
            "normal_axis": axis,
            "dimension": dim,
        }

    def _conclude(self):
        last = dict(self._frames[-1])
        last["series"] = [{"timestep": f["timestep"], "gini_small": f["gini_small"],
                           "gini_large": f["gini_large"]} for f in self._frames]
        return last
