"""The main body of a deposit: its largest contact-connected cluster.

Why: without rolling resistance (study 003's contact law has none) a disc
that leaves the mass rolls on a flat bed for ever, so by t* = 250 a share
of the discs has rolled far past the deposit (how many and how far is
measured in docs/deck_choices.md). They
carry the whole-mass centre of mass downstream and lower mu = H_cm / L_cm.
Study 003
(section 4.4) measures the deposit length "without taking into account the
sparse particles that rolled individually"; we apply the same selection to
the centre-of-mass runout and to the basal layer's length.

Definition (ours; a parameter): two particles are linked when the gap
between their surfaces is at most ``link_gap`` times the smaller of their
two diameters; the body is the linked cluster of largest mass (ties: the
one holding the lowest index). A deposit at rest is one cluster (its
contacts overlap), a lone or paired roller is another.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree


def linked_pairs(points: np.ndarray, radii: np.ndarray, link_gap: float) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i < j) whose surface gap is <= link_gap * 2 min(r_i, r_j)."""
    points = np.asarray(points, float)
    radii = np.asarray(radii, float)
    if len(radii) < 2:
        return np.empty(0, int), np.empty(0, int)
    tree = cKDTree(points)
    # each particle searches as far as its largest possible partner could reach
    reach = radii + radii.max() + 2.0 * link_gap * radii
    neighbours = tree.query_ball_point(points, reach, return_sorted=False)
    counts = np.fromiter((len(n) for n in neighbours), int, len(neighbours))
    i = np.repeat(np.arange(len(radii)), counts)
    j = np.fromiter((k for n in neighbours for k in n), int, counts.sum())
    keep = i < j
    i, j = i[keep], j[keep]
    gap = np.linalg.norm(points[i] - points[j], axis=1) - radii[i] - radii[j]
    linked = gap <= 2.0 * link_gap * np.minimum(radii[i], radii[j])
    return i[linked], j[linked]


def main_body(points, radii, masses=None, link_gap: float = 0.5) -> np.ndarray:
    """Boolean mask of the particles in the linked cluster of largest mass."""
    if link_gap < 0:
        raise ValueError(f"link_gap must be >= 0, got {link_gap}")
    radii = np.asarray(radii, float)
    n = len(radii)
    if n == 0:
        return np.zeros(0, bool)
    masses = np.ones(n) if masses is None else np.asarray(masses, float)
    i, j = linked_pairs(points, radii, link_gap)
    graph = coo_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    _, labels = connected_components(graph, directed=False)
    cluster_mass = np.bincount(labels, weights=masses)
    return labels == int(np.argmax(cluster_mass))
