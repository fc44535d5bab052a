"""Packing of a granular mass: radical Voronoi compactness and the basal layer (study 003).

* Compactness of a particle = its area (2-D) or volume (3-D) over its cell in
  the radical (Laguerre, power) tessellation, which puts the face between two
  particles where their tangent lengths are equal, so a polydisperse packing
  is divided fairly (the plain Voronoi split would give small beads too much
  space). Study 003, section 2, Fig. 4 uses Voronoi cells for the same ratio.
  The tessellation is computed by lifting each centre p to (p, |p|^2 - r^2)
  and taking the lower convex hull (Aurenhammer 1987); cells of particles on
  the convex hull of the set are unbounded and are left out (NaN).
* Mean compactness = sum of particle areas / sum of their cell areas, over
  bounded cells.
* Basal-layer thickness, study 003 eq. 4.1: h_layer = pi sum d_i^2 / (4 C L),
  the small beads of the basal layer spread over the deposit length L at
  compactness C (0.78 in the study; ``basal_compactness='measured'`` uses the
  measured compactness of those beads). A small bead belongs to the basal
  layer when its centre lies beneath the contour under the lowest large beads
  (study's Fig. 17; ours: the lowest large bottom per large-diameter bin along
  the flow, joined by straight lines, flat beyond the ends);
  L is the span between the rear and front percentiles along the flow of the
  deposit's main body (postprocess/deposit.py), so that, as in the study,
  discs that rolled away on their own count neither in L nor in the layer.
* Mean angular velocity of those basal small beads (|omega|, when the dump has
  omega columns).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from postprocess.analysis import Analysis, Param
from postprocess.deposit import main_body
from postprocess.params import (BODY_GAP, FRONT_PERCENTILE, REAR_PERCENTILE, THRESHOLD, axis,
                                check_body_gap, check_percentiles)
from postprocess.particles import frame_dimension, split_threshold


def power_cells(points: np.ndarray, radii: np.ndarray) -> list[np.ndarray | None]:
    """Vertices of each particle's radical-tessellation cell; None where unbounded or empty."""
    n, dim = points.shape
    if n <= dim + 1:    # every particle lies on the hull of the set: every cell is unbounded
        return [None] * n
    lifted = np.column_stack([points, np.einsum("ij,ij->i", points, points) - radii**2])
    try:
        hull = ConvexHull(lifted)
    except QhullError as exc:
        first_line = str(exc).strip().splitlines()[0]
        raise ValueError(f"the radical tessellation failed; are the positions degenerate (all on "
                         f"a line or plane, or coincident)? qhull says: {first_line}") from None
    lower = hull.equations[:, dim] < -1e-12
    facets = hull.simplices[lower]
    # power centre c of a facet: 2 (p_j - p_0) . c = w_j - w_0 with w = |p|^2 - r^2
    p0 = points[facets[:, 0]]
    a = 2.0 * (points[facets[:, 1:]] - p0[:, None, :])
    b = lifted[facets[:, 1:], dim] - lifted[facets[:, 0], dim][:, None]
    # qhull triangulates co-spherical sets (lattices) into some flat simplices;
    # their centre is undefined and their neighbours carry the same vertex
    scale = np.abs(a).max(axis=(1, 2)) ** dim
    flat = np.abs(np.linalg.det(a)) <= 1e-10 * np.maximum(scale, 1e-300)
    facets, a, b = facets[~flat], a[~flat], b[~flat]
    centres = np.linalg.solve(a, b[..., None])[..., 0]
    unbounded = np.zeros(n, dtype=bool)
    unbounded[np.unique(hull.simplices[~lower])] = True
    incident = [[] for _ in range(n)]
    for f, vertices in enumerate(facets):
        for v in vertices:
            incident[v].append(f)
    cells = []
    for i in range(n):
        if unbounded[i] or not incident[i]:
            cells.append(None)
        else:
            cells.append(centres[incident[i]])
    return cells


def cell_measure(vertices: np.ndarray) -> float:
    """Area (2-D) or volume (3-D) of the convex cell with these vertices."""
    unique = np.unique(np.round(vertices, 12), axis=0)
    if unique.shape[1] == 2:
        centre = unique.mean(axis=0)
        order = np.argsort(np.arctan2(unique[:, 1] - centre[1], unique[:, 0] - centre[0]))
        x, y = unique[order, 0], unique[order, 1]
        return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    try:
        return float(ConvexHull(unique).volume)
    except QhullError:
        return 0.0


def compactness(points: np.ndarray, radii: np.ndarray, reach: float | None = None) -> np.ndarray:
    """Per-particle compactness; NaN for unbounded cells and open surface cells.

    A cell with a vertex farther than ``radius + reach`` from its particle
    (default reach: two mean diameters) opens onto empty space: a free-surface
    particle whose cell would count the void above the mass.
    """
    dim = points.shape[1]
    own = math.pi * radii**2 if dim == 2 else 4.0 / 3.0 * math.pi * radii**3
    reach = 4.0 * float(np.mean(radii)) if reach is None else reach
    out = np.full(len(radii), np.nan)
    for i, cell in enumerate(power_cells(points, radii)):
        if cell is not None:
            if np.max(np.linalg.norm(cell - points[i], axis=1)) > radii[i] + reach:
                continue
            measure = cell_measure(cell)
            if measure > 0:
                out[i] = own[i] / measure
    return out


def lower_contour(flow, height, radius, large) -> tuple[np.ndarray, np.ndarray]:
    """The contour under the lowest large beads: (positions, heights) of its nodes.

    Along the flow, in bins one large diameter wide, the node is the lowest
    bottom (height - radius) of a large bead in the bin, at that bead's
    position; between nodes the contour is linear, beyond them flat.
    """
    fl, bottom = flow[large], height[large] - radius[large]
    width = 2.0 * radius[large].mean()
    bins = np.floor((fl - fl.min()) / width).astype(int)
    by_bin = np.lexsort((bottom, bins))                 # each bin's lowest bottom first
    lowest = by_bin[np.r_[True, np.diff(bins[by_bin]) != 0]]
    lowest = lowest[np.argsort(fl[lowest])]
    return fl[lowest], bottom[lowest]


def basal_small(flow, height, radius, small) -> np.ndarray:
    """Small beads whose centres lie beneath the contour under the lowest large beads.

    Study 003, section 4.4 and Fig. 17: "a contour under such large particles
    is defined ... counting the small particles which are beneath the contour".
    """
    large = ~small
    if not large.any():
        return np.zeros(len(radius), dtype=bool)
    at, level = lower_contour(flow, height, radius, large)
    return small & (height < np.interp(flow, at, level))


def parse_basal_compactness(text: str):
    """Command-line text of ``basal_compactness``: a number, or 'measured'."""
    if text == "measured":
        return text
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"must be a number or 'measured', got '{text}'") from None


class Packing(Analysis):
    """Compactness, basal-layer thickness h_layer and basal angular velocity per frame.

    Results: the last frame's scalars and per-particle ``compactness``;
    ``series`` (per frame: timestep, mean_compactness, h_layer,
    basal_omega).
    """

    name = "packing"
    summary = "radical Voronoi compactness, basal layer h_layer (study 003, eq. 4.1)"
    params = (
        axis("flow_axis", "x", "the flow direction"),
        axis("normal_axis", None, "the slope normal (default y in 2-D dumps, z in 3-D)"),
        THRESHOLD,
        Param("basal_compactness", 0.78, "C of eq. 4.1: a number (the study's 0.78) or 'measured'",
              parse=parse_basal_compactness),
        FRONT_PERCENTILE,
        REAR_PERCENTILE,
        BODY_GAP,
    )
    scalars = ("mean_compactness", "bounded_cells", "h_layer", "h_layer_over_ds", "basal_count",
               "runaway_count", "deposit_length", "basal_compactness", "basal_omega", "threshold")
    series_columns = ("timestep", "mean_compactness", "h_layer", "basal_omega")

    def _check(self, values):
        if values["normal_axis"] == values["flow_axis"]:
            raise ValueError(f"normal_axis must be one of x, y, z and differ from flow_axis, "
                             f"got {values['normal_axis']!r}")
        c = values["basal_compactness"]
        if c != "measured" and not (isinstance(c, (int, float)) and 0 < float(c) <= 1):
            raise ValueError(f"basal_compactness must be in (0, 1] or 'measured', got {c!r}")
        check_percentiles(values)
        values["body_gap"] = check_body_gap(values["body_gap"])
        return values

    def report(self):
        r = self.results
        return (f"mean_compactness = {r['mean_compactness']:.6g}"
                + (f", h_layer = {r['h_layer']:.6g}" if r.get("h_layer") is not None else ""))

    def _prepare(self):
        self._frames = []

    def _single_frame(self, frame):
        dim = frame_dimension(frame)
        normal = self.normal_axis or ("y" if dim == 2 else "z")
        axes = [self.flow_axis, normal] if dim == 2 else ["x", "y", "z"]
        points = np.column_stack([frame[a] for a in axes])
        radius = frame["radius"]
        c = compactness(points, radius)
        bounded = np.isfinite(c)
        own = math.pi * radius**2 if dim == 2 else 4.0 / 3.0 * math.pi * radius**3
        mean = float(own[bounded].sum() / (own[bounded] / c[bounded]).sum()) if bounded.any() else math.nan
        result = {"timestep": frame.timestep, "mean_compactness": mean,
                  "bounded_cells": int(bounded.sum()), "compactness": c.tolist()}
        threshold = self.threshold or (split_threshold(radius)
                                       if np.unique(radius).size > 1 else None)
        if threshold is not None:
            small = radius < threshold
            flow, height = frame[self.flow_axis], frame[normal]
            body = (np.ones(len(radius), bool) if self.body_gap is None
                    else main_body(points, radius, own, self.body_gap))
            basal = basal_small(flow, height, radius, small)
            front, rear = np.percentile(flow[body], [self.front_percentile, self.rear_percentile])
            length = float(front - rear)
            keep = basal & body & (flow >= rear) & (flow <= front)
            if self.basal_compactness == "measured":
                measured = c[keep & bounded]
                cc = float(np.mean(measured)) if measured.size else math.nan
            else:
                cc = float(self.basal_compactness)
            d = 2.0 * radius[keep]
            result.update({
                "threshold": threshold,
                "basal_count": int(keep.sum()),
                "runaway_count": int((~body).sum()),
                "deposit_length": length,
                "basal_compactness": cc,
                # eq. 4.1 (2-D); in 3-D the same sum spread over L is a per-width measure
                "h_layer": float(math.pi * np.sum(d**2) / (4.0 * cc * length)) if length > 0 else math.nan,
                "h_layer_over_ds": math.nan,
                "basal_omega": None,
            })
            ds = 2.0 * radius[small].mean()
            result["h_layer_over_ds"] = result["h_layer"] / ds
            omega = [w for w in ("omegax", "omegay", "omegaz") if w in frame]
            if omega and keep.any():
                magnitude = np.sqrt(sum(frame[w][keep] ** 2 for w in omega))
                result["basal_omega"] = float(magnitude.mean())
        self._frames.append(result)

    def why_undefined(self, name: str) -> str:
        r = self.results
        if name == "mean_compactness":
            return "the last frame has no bounded radical-tessellation cell"
        if r.get("threshold") is None:
            return "all particles have the same radius: no small species, no basal layer"
        if name in ("h_layer", "h_layer_over_ds"):
            return "the deposit's main body has zero length" if not r["deposit_length"] > 0 else \
                "no basal cell is bounded, so no measured compactness"
        if name == "basal_compactness":
            return "no basal cell is bounded, so no measured compactness"
        if name == "basal_omega":
            return "the dump has no omega columns, or the basal layer is empty"
        return super().why_undefined(name)

    def _conclude(self):
        last = dict(self._frames[-1])
        last["series"] = [{k: f.get(k) for k in ("timestep", "mean_compactness", "h_layer", "basal_omega")}
                          for f in self._frames]
        return last
