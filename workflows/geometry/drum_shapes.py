"""The three particle sets of study 002 (seeds/002_18fc46d6015d74b0.txt, section 2.2).

* Irregular convex polygons: ``n`` points at random on a circle of radius
  R_mean, redrawn until every internal angle is at least ``min_angle``; the
  circle is then stretched into an ellipse whose long axis is ``s`` times the
  short one, ``s`` uniform in [1, 1.5] (the short axis keeps R_mean, the
  long one is s R_mean: our reading, which gives the study's median area
  3.72e-4 m^2 within a few per cent), and turned at random.
* Non-convex particles: rigid clusters of 2 or 3 such polygons joined along
  edges (a monomer's edge laid against an edge of the cluster, midpoints
  matched, interiors disjoint, no notch narrower than ``min_angle``, the
  centroid inside the cluster and at least a tenth of sqrt(area) from its
  outline, so that a clump of discs can carry its mass there), scaled so that the cluster's circumradius
  about its centroid is R_mean.
* The set sizes are the study's 178 convex and 314 non-convex particles, and
  the non-convex particles make 62 % of the area (section 2.2, Fig. 2): the
  study says the clusters' circumradius is "approximately" R_mean, so all
  clusters are scaled by one common factor that makes the 62 % exact (ours).
* The all-convex set replaces each cluster by its convex hull scaled to the
  cluster's area; the round set has regular ``round_sides``-gons (32) of each
  particle's area. Each particle keeps its area in all three sets.

Study choices left open, and taken here as parameters: the number of
corners of a monomer (``corners``, default 5 to 8, uniform), the least
internal angle (``min_angle``, default 60 deg), the share of three-monomer
clusters (``triple_share``, default 0.5) and the monomer size in a cluster
(drawn like a convex particle, before the cluster is scaled).

Polygons are (n, 2) arrays of corners, counter-clockwise, centred on their
centroid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Point, Polygon
from shapely.ops import unary_union

MEAN_RADIUS = 1.225e-2          # R_mean [m], Table 1
CONVEX_COUNT = 178              # section 2.2
NONCONVEX_COUNT = 314
NONCONVEX_AREA_SHARE = 0.62
SHAPE_SETS = ("round", "convex", "nonconvex")


def _following(a: np.ndarray) -> np.ndarray:
    """Each corner's successor: np.roll(a, -1, axis=0), without its overhead (the rejection loops
    below call it hundreds of thousands of times)."""
    return np.concatenate((a[1:], a[:1]))


def _preceding(a: np.ndarray) -> np.ndarray:
    """Each corner's predecessor: np.roll(a, 1, axis=0)."""
    return np.concatenate((a[-1:], a[:-1]))


def polygon_area(corners: np.ndarray) -> float:
    """Signed area (positive counter-clockwise), the shoelace formula."""
    x, y = corners[:, 0], corners[:, 1]
    return 0.5 * float(np.dot(x, _following(y)) - np.dot(_following(x), y))


def _edge_fan(corners: np.ndarray):
    """x0, y0, x1, y1 of each edge, its cross product and the area (the triangle fan with the origin)."""
    x0, y0 = corners[:, 0], corners[:, 1]
    x1, y1 = _following(x0), _following(y0)
    cross = x0 * y1 - x1 * y0
    return x0, y0, x1, y1, cross, 0.5 * cross.sum()


def polygon_moments(corners: np.ndarray) -> tuple[float, np.ndarray, np.ndarray]:
    """(area, centroid, second moments [Ixx, Iyy, Ixy] about the centroid) of a lamina of unit density.

    Ixx = int y^2 dA, Iyy = int x^2 dA, Ixy = int x y dA, from the triangle
    fan of each edge with the origin (Steger 1996, "On the calculation of
    arbitrary moments of polygons"), shifted to the centroid.
    """
    x0, y0, x1, y1, cross, area = _edge_fan(corners)
    cx = ((x0 + x1) * cross).sum() / (6.0 * area)
    cy = ((y0 + y1) * cross).sum() / (6.0 * area)
    ixx = ((y0 * y0 + y0 * y1 + y1 * y1) * cross).sum() / 12.0
    iyy = ((x0 * x0 + x0 * x1 + x1 * x1) * cross).sum() / 12.0
    ixy = ((x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * cross).sum() / 24.0
    centred = np.array([ixx - area * cy * cy, iyy - area * cx * cx, ixy - area * cx * cy])
    return float(area), np.array([cx, cy]), centred


def centred(corners: np.ndarray) -> np.ndarray:
    """The corners about the centroid (polygon_moments' centroid, without the second moments)."""
    x0, y0, x1, y1, cross, area = _edge_fan(corners)
    c = np.array([((x0 + x1) * cross).sum() / (6.0 * area), ((y0 + y1) * cross).sum() / (6.0 * area)])
    return corners - c


def internal_angles(corners: np.ndarray) -> np.ndarray:
    """Internal angles [rad] of a counter-clockwise polygon (> pi at reflex corners)."""
    before = _preceding(corners) - corners
    after = _following(corners) - corners
    turn = np.arctan2(after[:, 0] * before[:, 1] - after[:, 1] * before[:, 0],
                      (before * after).sum(axis=1))
    return np.where(turn < 0, turn + 2 * math.pi, turn)


def _as_array(polygon: Polygon) -> np.ndarray:
    ring = polygon.exterior
    if not ring.is_ccw:
        ring = ring.reverse()
    return np.asarray(ring.coords)[:-1]


def convex_hull(corners: np.ndarray) -> np.ndarray:
    return _as_array(Polygon(corners).convex_hull)


def regular_polygon(sides: int, area: float) -> np.ndarray:
    """A regular polygon of given area centred on the origin (area = n/2 R^2 sin(2 pi/n))."""
    radius = math.sqrt(2.0 * area / (sides * math.sin(2.0 * math.pi / sides)))
    t = 2.0 * math.pi * np.arange(sides) / sides
    return radius * np.column_stack([np.cos(t), np.sin(t)])


def scaled_to_area(corners: np.ndarray, area: float) -> np.ndarray:
    c = centred(corners)
    return c * math.sqrt(area / polygon_area(c))


@dataclass(frozen=True)
class ShapeOptions:
    mean_radius: float = MEAN_RADIUS
    corners: tuple[int, int] = (5, 8)
    min_angle: float = 60.0             # degrees
    max_stretch: float = 1.5
    triple_share: float = 0.5
    round_sides: int = 32


def irregular_convex(rng: np.random.Generator, opts: ShapeOptions) -> np.ndarray:
    """One irregular convex polygon (section 2.2), centred, turned at random."""
    least = math.radians(opts.min_angle)
    n = int(rng.integers(opts.corners[0], opts.corners[1] + 1))
    if (n - 2) * math.pi / n < least:
        raise ValueError(f"a {n}-gon cannot have all internal angles >= {opts.min_angle} deg")
    for _ in range(10000):
        t = np.sort(rng.uniform(0.0, 2.0 * math.pi, n))
        circle = np.column_stack([np.cos(t), np.sin(t)])
        if internal_angles(circle).min() >= least:
            break
    else:
        raise RuntimeError("no polygon met the least internal angle in 10000 draws")
    stretch = rng.uniform(1.0, opts.max_stretch)
    corners = opts.mean_radius * circle * np.array([stretch, 1.0])
    turn = rng.uniform(0.0, 2.0 * math.pi)
    rot = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    return centred(corners @ rot.T)


def _attach(cluster: Polygon, monomer: np.ndarray, rng: np.random.Generator) -> tuple[Polygon, np.ndarray] | None:
    """Lay one edge of ``monomer`` against a random edge of ``cluster``: the union and the monomer as
    placed; None if they overlap."""
    ring = _as_array(cluster)
    i = int(rng.integers(len(ring)))
    a, b = ring[i], ring[(i + 1) % len(ring)]
    j = int(rng.integers(len(monomer)))
    p, q = monomer[j], monomer[(j + 1) % len(monomer)]
    # turn the monomer so that its edge p->q runs b->a (the two counter-clockwise
    # outlines run opposite ways along a shared edge), then match midpoints
    angle = math.atan2(*(a - b)[::-1]) - math.atan2(*(q - p)[::-1])
    rot = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    placed = monomer @ rot.T
    placed += 0.5 * (a + b) - 0.5 * (placed[j] + placed[(j + 1) % len(placed)])
    piece = Polygon(placed)
    if cluster.intersection(piece).area > 1e-9 * cluster.area:
        return None
    joined = unary_union([cluster, piece.buffer(1e-12 * math.sqrt(cluster.area), join_style="mitre")])
    joined = joined.simplify(1e-9 * math.sqrt(cluster.area))
    if joined.geom_type != "Polygon" or len(joined.interiors):
        return None
    return joined, placed


CLUSTER_TRIES = 20000


def nonconvex_cluster(rng: np.random.Generator, opts: ShapeOptions) -> np.ndarray:
    """A rigid cluster of 2 or 3 convex monomers joined along edges, circumradius R_mean: its outline."""
    return nonconvex_cluster_parts(rng, opts)[0]


def nonconvex_cluster_parts(rng: np.random.Generator, opts: ShapeOptions) -> tuple[np.ndarray, list[np.ndarray]]:
    """The cluster's outline and its convex monomers, in the outline's frame (the polygon model's parts)."""
    count = 3 if rng.uniform() < opts.triple_share else 2
    # (seed 3's 314 clusters at small take up to 1375 tries; a seed whose clusters all take fewer
    # draws the same shapes under any larger bound)
    for _ in range(CLUSTER_TRIES):
        first = irregular_convex(rng, opts)
        cluster, pieces = Polygon(first), [first]
        for _ in range(count - 1):
            for _ in range(100):
                grown = _attach(cluster, irregular_convex(rng, opts), rng)
                if grown is not None:
                    cluster = grown[0]
                    pieces.append(grown[1])
                    break
            else:
                break
        else:
            _, centre, _ = polygon_moments(_as_array(cluster))
            corners = _as_array(cluster) - centre
            angles = internal_angles(corners)
            inside = cluster.exterior.distance(Point(*centre))
            if (math.pi + 1e-6 < angles.max() < 2.0 * math.pi - math.radians(opts.min_angle)
                    and cluster.contains(Point(*centre))
                    and inside > 0.1 * math.sqrt(cluster.area)):
                scale = opts.mean_radius / np.hypot(corners[:, 0], corners[:, 1]).max()
                return corners * scale, [(piece - centre) * scale for piece in pieces]
    raise RuntimeError(f"could not build a non-convex cluster in {CLUSTER_TRIES} tries")


@dataclass(frozen=True)
class ParticleSets:
    """The polygons of the three sets, particle by particle (same order and areas)."""
    convex: list[np.ndarray]
    nonconvex: list[np.ndarray]      # the mixture: convex particles, then the clusters
    round: list[np.ndarray]
    is_cluster: np.ndarray           # True for the particles that are clusters in the mixture
    nonconvex_parts: list[list[np.ndarray]]    # the mixture's convex parts: one, or a cluster's monomers

    def parts(self, shapes: str) -> list[list[np.ndarray]]:
        """Each particle as its convex parts (the polygon model): a cluster's monomers, else the polygon."""
        if shapes == "nonconvex":
            return self.nonconvex_parts
        return [[p] for p in self.polygons(shapes)]

    def polygons(self, shapes: str) -> list[np.ndarray]:
        if shapes not in SHAPE_SETS:
            raise ValueError(f"unknown shape set {shapes!r}: choose one of {', '.join(SHAPE_SETS)}")
        return getattr(self, shapes)

    def areas(self, shapes: str) -> np.ndarray:
        return np.array([polygon_area(p) for p in self.polygons(shapes)])


def particle_sets(seed: int, convex_count: int = CONVEX_COUNT, nonconvex_count: int = NONCONVEX_COUNT,
                  nonconvex_share: float = NONCONVEX_AREA_SHARE,
                  opts: ShapeOptions = ShapeOptions()) -> ParticleSets:
    """The study's three sets from one seed; particle k has the same area in each."""
    if convex_count < 0 or nonconvex_count < 0 or convex_count + nonconvex_count == 0:
        raise ValueError("need at least one particle")
    if nonconvex_count and convex_count and not 0.0 < nonconvex_share < 1.0:
        raise ValueError(f"the non-convex area share must be in (0, 1), got {nonconvex_share}")
    rng = np.random.default_rng(seed)
    monomers = [irregular_convex(rng, opts) for _ in range(convex_count)]
    built = [nonconvex_cluster_parts(rng, opts) for _ in range(nonconvex_count)]
    clusters, cluster_parts = [b[0] for b in built], [b[1] for b in built]
    if monomers and clusters:
        a_convex = sum(polygon_area(p) for p in monomers)
        a_cluster = sum(polygon_area(p) for p in clusters)
        factor = math.sqrt(nonconvex_share / (1.0 - nonconvex_share) * a_convex / a_cluster)
        clusters = [c * factor for c in clusters]
        cluster_parts = [[q * factor for q in parts] for parts in cluster_parts]
    mixture = monomers + clusters
    hulls = monomers + [scaled_to_area(convex_hull(c), polygon_area(c)) for c in clusters]
    rounds = [regular_polygon(opts.round_sides, polygon_area(p)) for p in mixture]
    flags = np.array([False] * len(monomers) + [True] * len(clusters))
    return ParticleSets(convex=hulls, nonconvex=mixture, round=rounds, is_cluster=flags,
                        nonconvex_parts=[[m] for m in monomers] + cluster_parts)
