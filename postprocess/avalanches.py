"""Avalanches in a rotating drum (study 002, sections 3.1, 3.3 and 3.5).

* Mobile set: particles whose speed relative to the drum, |v - omega x (r - c)|,
  exceeds ``vthresh`` (0.05 m/s in the study); with ``omega = 0`` the frame
  is fixed.
* Per frame: N and N/N_max (N_max over the run), centre-of-mass height and
  speed of the mobile set, its density (particle area over the area of its
  alpha shape), and the surface angle of the whole filling.
* Alpha shape: the Delaunay triangles whose circumradius is below alpha
  (three mean radii, as in the study); its boundary edges bound the shape.
* Surface angle: the alpha-shape boundary particles farther than
  ``wall_clearance`` (two mean diameters) from the drum wall form the free
  surface; ordered along x, each consecutive pair gives a local slope angle
  phi_i and phi = mean(phi_i) (the study's traverse, Fig. 3).
* Angle of repose phi_R and of marginal stability phi_MS: the mean of the
  troughs and of the peaks of the surface-angle series (peaks and troughs of
  prominence at least ``cycle_prominence`` degrees): the slope rises to
  phi_MS, an avalanche brings it down to phi_R.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.signal import find_peaks
from scipy.spatial import Delaunay, QhullError

from postprocess.analysis import Analysis, Param
from postprocess.params import check_positive


def alpha_shape(points: np.ndarray, alpha: float) -> tuple[float, np.ndarray]:
    """(area, boundary vertex indices) of the alpha shape of 2-D points."""
    if len(points) < 3:
        return 0.0, np.arange(len(points))
    try:
        tri = Delaunay(points)
    except QhullError:
        return 0.0, np.arange(len(points))
    a, b, c = (points[tri.simplices[:, k]] for k in range(3))
    ab = np.linalg.norm(b - a, axis=1)
    bc = np.linalg.norm(c - b, axis=1)
    ca = np.linalg.norm(a - c, axis=1)
    area = 0.5 * np.abs((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        circumradius = ab * bc * ca / (4.0 * area)
    keep = (area > 0) & (circumradius < alpha)
    kept = tri.simplices[keep]
    edges = np.sort(np.concatenate([kept[:, [0, 1]], kept[:, [1, 2]], kept[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = np.unique(unique[counts == 1])
    return float(area[keep].sum()), boundary


def surface_angle(x, y, radius, centre, drum_radius, alpha=None, wall_clearance=None):
    """Mean local slope angle [deg] of the free surface of a drum filling."""
    points = np.column_stack([x, y])
    rmean = float(np.mean(radius))
    alpha = 3.0 * rmean if alpha is None else alpha
    clearance = 4.0 * rmean if wall_clearance is None else wall_clearance
    _, boundary = alpha_shape(points, alpha)
    distance = np.hypot(x[boundary] - centre[0], y[boundary] - centre[1])
    free = boundary[distance < drum_radius - clearance]
    if free.size < 2:
        raise ValueError("fewer than two free-surface particles: no surface angle")
    free = free[np.argsort(x[free])]
    dx, dy = np.diff(x[free]), np.diff(y[free])
    return float(np.degrees(np.mean(np.arctan2(dy, dx))))


def repose_and_stability(angles, prominence=2.0):
    """(phi_R, phi_MS, their standard deviations) from a surface-angle series."""
    a = np.asarray(angles, dtype=float)
    a = a[np.isfinite(a)]
    peaks, _ = find_peaks(a, prominence=prominence)
    troughs, _ = find_peaks(-a, prominence=prominence)
    if peaks.size == 0 or troughs.size == 0:
        raise ValueError(f"the surface-angle series has no avalanche cycle of at least "
                         f"{prominence} degrees")
    return (float(a[troughs].mean()), float(a[peaks].mean()),
            float(a[troughs].std()), float(a[peaks].std()))


class Avalanches(Analysis):
    """Mobile set, avalanche statistics and surface angle per frame of a 2-D drum run.

    Results: ``n_max``, the angles of repose and marginal stability (with
    their scatter) when a drum radius is given and the series has avalanche
    cycles (else None and a ``note``); ``series`` (per frame: timestep,
    time, mobile, n_over_nmax, com_height, speed, density, surface_angle).
    """

    name = "avalanches"
    summary = "drum avalanches, surface angle, angles of repose and marginal stability (study 002)"
    params = (
        Param("centre", (0.0, 0.0), "the drum axis", nargs=2, metavar=("CX", "CY")),
        Param("omega", 0.0, "drum angular velocity [rad/s], counter-clockwise positive"),
        Param("drum_radius", None, "drum radius; needed for the surface angle"),
        Param("vthresh", 0.05, "speed relative to the drum above which a particle is mobile "
                               "(the study's 0.05 m/s)"),
        Param("alpha", None, "alpha-shape radius (default three mean radii)"),
        Param("wall_clearance", None, "surface particles nearer the wall than this are left out "
                                      "(default two mean diameters)"),
        Param("cycle_prominence", 2.0, "least prominence, in degrees, of a surface-angle cycle"),
    )
    scalars = ("angle_of_repose", "angle_of_marginal_stability", "angle_of_repose_std",
               "angle_of_marginal_stability_std", "n_max")
    series_columns = ("timestep", "mobile", "n_over_nmax", "com_height", "speed", "density", "surface_angle")

    def _check(self, values):
        if len(values["centre"]) != 2:
            raise ValueError(f"centre must be two coordinates, got {values['centre']!r}")
        if values["vthresh"] < 0:
            raise ValueError(f"vthresh must be >= 0, got {values['vthresh']}")
        check_positive(values, "drum_radius", "alpha", "wall_clearance")
        values["centre"] = tuple(float(c) for c in values["centre"])
        values["omega"] = float(values["omega"])
        return values

    def report(self):
        r = self.results
        text = f"frames = {len(r['series'])}, n_max = {r['n_max']}"
        if r.get("angle_of_repose") is not None:
            text = (f"angle_of_repose = {r['angle_of_repose']:.4g}, angle_of_marginal_stability = "
                    f"{r['angle_of_marginal_stability']:.4g}\n") + text
        return text

    def _prepare(self):
        self._frames = []

    def _single_frame(self, frame):
        x, y, r = frame["x"], frame["y"], frame["radius"]
        cx, cy = self.centre
        ux = frame["vx"] + self.omega * (y - cy)    # v - omega z x (r - c)
        uy = frame["vy"] - self.omega * (x - cx)
        mobile = np.hypot(ux, uy) > self.vthresh
        n = int(mobile.sum())
        row = {"timestep": frame.timestep, "time": frame.time, "mobile": n,
               "com_height": None, "speed": None, "density": None, "surface_angle": None}
        if n:
            m = r[mobile] ** 2
            row["com_height"] = float(np.dot(m, y[mobile]) / m.sum())
            row["speed"] = float(np.hypot(np.dot(m, ux[mobile]), np.dot(m, uy[mobile])) / m.sum())
            shape_area, _ = alpha_shape(np.column_stack([x[mobile], y[mobile]]),
                                        self.alpha or 3.0 * float(np.mean(r)))
            if shape_area > 0:
                row["density"] = float(math.pi * np.sum(r[mobile] ** 2) / shape_area)
        if self.drum_radius is not None:
            row["surface_angle"] = abs(surface_angle(x, y, r, self.centre, self.drum_radius,
                                                     self.alpha, self.wall_clearance))
        self._frames.append(row)

    def _conclude(self):
        n_max = max(f["mobile"] for f in self._frames)
        for f in self._frames:
            f["n_over_nmax"] = f["mobile"] / n_max if n_max else 0.0
        out = {"series": self._frames, "n_max": n_max, "angle_of_repose": None,
               "angle_of_marginal_stability": None, "angle_of_repose_std": None,
               "angle_of_marginal_stability_std": None}
        angles = [f["surface_angle"] for f in self._frames if f["surface_angle"] is not None]
        if angles:
            try:
                phi_r, phi_ms, sd_r, sd_ms = repose_and_stability(angles, self.cycle_prominence)
                out.update(angle_of_repose=phi_r, angle_of_marginal_stability=phi_ms,
                           angle_of_repose_std=sd_r, angle_of_marginal_stability_std=sd_ms)
            except ValueError as exc:
                out.update(note=str(exc))
        return out
