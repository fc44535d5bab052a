"""Rigid clumps of discs that fill the polygons of study 002 (our shape model).

LAMMPS has no polygon contact with Coulomb friction that can rotate with a
drum (docs/study_002.md), so each polygon becomes a rigid clump
of equal discs of radius ``disc_radius``:

* outline discs: centres on the polygon inset by ``disc_radius`` (mitred
  corners, so a corner disc touches both edges), no farther apart than
  ``spacing`` along it; the clump's surface is the polygon up to bumps of
  height r - sqrt(r^2 - s^2/4) between discs and corners rounded to r;
* interior discs on a square grid of pitch max(2 r, s) inside the inset,
  only where the outline alone cannot carry positive weights below (they
  never touch another particle, but cost time);
* the body's mass, centre of mass and inertia tensor are the polygon's
  exact values for the 2-D density (fix rigid/small ``infile``), never the
  discs' sums;
* per-disc weights w (LAMMPS per-atom masses) sum to the body mass and put
  the weighted centre on the polygon's centroid (the least change from equal
  weights that does so), so that sums over discs of w, w x and w v are the
  body's mass, moment and momentum exactly (v_d = V + omega x (x_d - X));
* per-disc shares of the body inertia I (``rot_share``) and of
  J = sum_d w_d |x_d - X|^2 (``orbit_share``): with them per-atom sums give
  the energies relative to the drum exactly (decks/drum.in, "Outputs").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from scipy.optimize import minimize
from shapely.geometry import Point, Polygon

from workflows.geometry.drum_shapes import polygon_moments


@dataclass(frozen=True)
class Clump:
    centres: np.ndarray         # (n, 2) disc centres
    weights: np.ndarray         # (n,) per-disc masses
    mass: float
    centre: np.ndarray          # (2,) centre of mass
    inertia: np.ndarray         # LAMMPS order ixx iyy izz ixy ixz iyz, tensor components
    rot_share: np.ndarray       # (n,) shares of I_zz
    orbit_share: np.ndarray     # (n,) shares of J
    outline_count: int          # discs on the outline (the rest are interior)
    disc_radius: float


def body_properties(corners: np.ndarray, density: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, centroid and inertia tensor (ixx iyy izz ixy ixz iyz) of a polygonal lamina."""
    area, centroid, (sxx, syy, sxy) = polygon_moments(corners)
    # a lamina in z = 0: I_xx = rho int y^2, I_yy = rho int x^2, I_zz = their sum,
    # products of inertia I_xy = -rho int x y (the tensor's off-diagonal sign)
    inertia = density * np.array([sxx, syy, sxx + syy, -sxy, 0.0, 0.0])
    return density * area, centroid, inertia


def bump_height(disc_radius: float, spacing: float) -> float:
    """Height of the bumps between outline discs a distance ``spacing`` apart."""
    return disc_radius - math.sqrt(max(disc_radius ** 2 - 0.25 * spacing ** 2, 0.0))


def outline_points(ring: np.ndarray, spacing: float) -> np.ndarray:
    """Points along a closed polygon, its corners among them, no farther apart than ``spacing``."""
    points = []
    for a, b in zip(ring, np.roll(ring, -1, axis=0)):
        pieces = max(1, math.ceil(np.hypot(*(b - a)) / spacing - 1e-9))
        t = np.arange(pieces)[:, None] / pieces
        points.append(a + t * (b - a))
    return np.concatenate(points)


def _interior_points(inset: Polygon, pitch: float, centroid: np.ndarray) -> np.ndarray:
    inner = inset.buffer(-0.5 * pitch)
    if inner.is_empty:
        return np.zeros((0, 2))
    lo_x, lo_y, hi_x, hi_y = inner.bounds
    xs = centroid[0] + pitch * np.arange(math.floor((lo_x - centroid[0]) / pitch),
                                         math.ceil((hi_x - centroid[0]) / pitch) + 1)
    ys = centroid[1] + pitch * np.arange(math.floor((lo_y - centroid[1]) / pitch),
                                         math.ceil((hi_y - centroid[1]) / pitch) + 1)
    grid = [(x, y) for x in xs for y in ys if inner.covers(Point(x, y))]
    return np.array(grid).reshape(-1, 2)


def inradius(corners: np.ndarray) -> float:
    """Radius of the largest circle inside the polygon."""
    polygon = Polygon(corners)
    return float(shapely.maximum_inscribed_circle(polygon, 1e-4 * math.sqrt(polygon.area)).length)


def centred_weights(centres: np.ndarray, mass: float, centroid: np.ndarray) -> np.ndarray:
    """Weights closest to equal with sum w = M, sum w x = M X and each w >= M / (20 n)."""
    n = len(centres)
    a = np.vstack([np.ones(n), centres[:, 0], centres[:, 1]])
    b = mass * np.array([1.0, centroid[0], centroid[1]])
    w0 = np.full(n, mass / n)
    # the unbounded least change, w0 + A^T (A A^T)^-1 (b - A w0), when it stays positive
    weights = w0 + a.T @ np.linalg.solve(a @ a.T, b - a @ w0)
    floor = 0.05 * mass / n
    if weights.min() >= floor:
        return weights
    scale = mass / n
    found = minimize(lambda w: 0.5 * np.sum((w - 1.0) ** 2), np.ones(n), jac=lambda w: w - 1.0,
                     method="SLSQP", bounds=[(floor / scale, None)] * n,
                     constraints=[{"type": "eq", "fun": lambda w: a @ w - b / scale, "jac": lambda w: a}],
                     options={"ftol": 1e-15, "maxiter": 500})
    # the solver's equalities hold to its tolerance; one unbounded step makes them exact
    weights = found.x * scale
    weights = weights + a.T @ np.linalg.solve(a @ a.T, b - a @ weights)
    if weights.min() <= 0.0:
        raise ValueError("no positive disc weights put the clump's centre of mass on the polygon's "
                         "centroid; use a smaller disc radius or spacing")
    return weights


def fill_polygon(corners: np.ndarray, disc_radius: float, spacing: float, density: float) -> Clump:
    """The clump of discs for one polygon (see the module docstring).

    A particle thinner than two disc radii (the hull of a long cluster can
    be) or whose centroid lies nearer an edge than 1.5 disc radii (positive
    weights could not centre the discs there), gets discs of 2/3 of the
    smaller of those distances, at the same spacing-to-radius ratio;
    ``Clump.disc_radius`` says which radius it got.
    """
    if disc_radius <= 0 or spacing <= 0:
        raise ValueError("disc radius and spacing must be > 0")
    if spacing > 2.0 * disc_radius:
        raise ValueError(f"a disc spacing {spacing:g} over twice the disc radius {disc_radius:g} "
                         "leaves gaps in the outline")
    polygon = Polygon(corners)
    room = inradius(corners)
    centroid_point = Point(*polygon_moments(corners)[1])
    if polygon.contains(centroid_point):
        room = min(room, polygon.exterior.distance(centroid_point))
    if room < 1.5 * disc_radius:
        spacing *= room / (1.5 * disc_radius)
        disc_radius = room / 1.5
    inset = polygon.buffer(-disc_radius, join_style="mitre")
    if inset.is_empty or inset.area <= 0:
        raise ValueError(f"a particle of area {polygon.area:.4g} is too small for discs of "
                         f"radius {disc_radius:g}: its inset outline vanishes")
    # a neck narrower than 2 r splits the inset; each lobe gets its own outline
    parts = list(inset.geoms) if inset.geom_type == "MultiPolygon" else [inset]
    outline = np.concatenate([outline_points(np.asarray(part.exterior.coords)[:-1], spacing)
                              for part in parts])
    mass, centroid, inertia = body_properties(corners, density)
    try:
        centres, weights = outline, centred_weights(outline, mass, centroid)
    except ValueError:
        # interior discs give the weights room to centre the mass
        pitch = max(2.0 * disc_radius, spacing)
        centres = np.concatenate([outline, *(_interior_points(part, pitch, centroid) for part in parts)])
        weights = centred_weights(centres, mass, centroid)
    n = len(centres)
    orbit = float(np.sum(weights * np.sum((centres - centroid) ** 2, axis=1)))
    return Clump(centres=centres, weights=weights, mass=mass, centre=centroid, inertia=inertia,
                 rot_share=np.full(n, inertia[2] / n), orbit_share=np.full(n, orbit / n),
                 outline_count=len(outline), disc_radius=disc_radius)
