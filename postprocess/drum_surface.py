"""The free surface of a drum filling (study 002, section 3.1 and Fig. 3).

* Alpha shape: the Delaunay triangles whose circumradius is below alpha
  (three mean radii, as in the study, after Edelsbrunner et al. 1983); its
  boundary edges bound the shape.
* Surface angle: the alpha-shape boundary particles farther than
  ``wall_clearance`` (two mean diameters) from the drum wall form the free
  surface; ordered along x, each consecutive pair gives a local slope angle
  phi_i and phi = mean(phi_i) (the study's traverse through the centroids).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import Delaunay, QhullError


def alpha_shape(points: np.ndarray, alpha: float) -> tuple[float, np.ndarray]:
    """(area, boundary vertex indices) of the alpha shape of 2-D points."""
    area, boundary, _ = alpha_shape_outline(points, alpha)
    return area, boundary


def _alpha_triangles(points: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
    """The Delaunay triangles (vertex indices) with circumradius below alpha, and their areas."""
    if len(points) < 3:
        return np.zeros((0, 3), int), np.zeros(0)
    try:
        tri = Delaunay(points)
    except QhullError:
        return np.zeros((0, 3), int), np.zeros(0)
    a, b, c = (points[tri.simplices[:, k]] for k in range(3))
    ab = np.linalg.norm(b - a, axis=1)
    bc = np.linalg.norm(c - b, axis=1)
    ca = np.linalg.norm(a - c, axis=1)
    area = 0.5 * np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        circumradius = ab * bc * ca / (4.0 * area)
    keep = (area > 0) & (circumradius < alpha)
    return tri.simplices[keep], area[keep]


def alpha_shape_outline(points: np.ndarray, alpha: float) -> tuple[float, np.ndarray, float]:
    """(area, boundary vertex indices, boundary length) of the alpha shape of 2-D points."""
    kept, areas = _alpha_triangles(points, alpha)
    if len(kept) == 0:
        return 0.0, np.arange(len(points)), 0.0
    edges = np.sort(np.concatenate([kept[:, [0, 1]], kept[:, [1, 2]], kept[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    outer = unique[counts == 1]
    boundary = np.unique(outer)
    length = float(np.linalg.norm(points[outer[:, 0]] - points[outer[:, 1]], axis=1).sum())
    return float(areas.sum()), boundary, length


def grown_area(points: np.ndarray, alpha: float, radius: float) -> float:
    """Area of the alpha shape of particle centres grown by a particle radius.

    The alpha-shape triangles and the centres, joined and buffered by
    ``radius`` (shapely): the centres' shape alone leaves out the particles'
    outer halves, and a density over it exceeds 1 for a small avalanche (and
    is undefined for one or two particles). One buffer of the union costs
    35 ms for 300 centres, 30 times less than a union of their discs (1 s),
    for the same area to 3e-4.
    """
    from shapely import MultiPoint, MultiPolygon, Polygon, unary_union

    kept, _ = _alpha_triangles(points, alpha)
    pieces = [MultiPoint([tuple(p) for p in points])]
    if len(kept):
        pieces.append(MultiPolygon([Polygon(points[k]) for k in kept]))
    return float(unary_union(pieces).buffer(radius, quad_segs=4).area)


def surface_particles(x, y, radius, centre, drum_radius, alpha=None, wall_clearance=None) -> np.ndarray:
    """Indices of the free-surface particles, ordered along x."""
    points = np.column_stack([x, y])
    rmean = float(np.mean(radius))
    alpha = 3.0 * rmean if alpha is None else alpha
    clearance = 4.0 * rmean if wall_clearance is None else wall_clearance
    _, boundary = alpha_shape(points, alpha)
    distance = np.hypot(x[boundary] - centre[0], y[boundary] - centre[1])
    free = boundary[distance < drum_radius - clearance]
    if free.size < 2:
        raise ValueError("fewer than two free-surface particles: no surface angle")
    return free[np.argsort(x[free])]


def surface_angle(x, y, radius, centre, drum_radius, alpha=None, wall_clearance=None) -> float:
    """Mean local slope angle [deg] of the free surface of a drum filling, positive rising to +x."""
    free = surface_particles(x, y, radius, centre, drum_radius, alpha, wall_clearance)
    dx, dy = np.diff(x[free]), np.diff(y[free])
    return float(np.degrees(np.mean(np.arctan2(dy, dx))))
