"""Runout of an avalanche: centre-of-mass travel, global friction, front, stop time.

Study 003, eq. 3.1: mu = H_cm / L_cm with H_cm = |y_cm,final - y_cm,initial|
and L_cm = |x_cm,final - x_cm,initial|, between the first and last frames (or
the frames given). ``mu_body`` is the same ratio for the deposit's main body
(postprocess/deposit.py: the linked cluster of largest mass in the last
frame, the same particles' centre of mass in the first), leaving out the
discs that rolled away on their own. The kinetic-energy series is
E_k / E_p,i (study 003, section 3.1 and Fig. 13): E_k = 1/2 sum m v^2 over the translational
velocities, E_p,i = sum m g (h - base_level) of the initial frame.

Masses come from a ``mass`` column, else from ``radius`` and ``density`` as
discs (2-D, area pi r^2 per unit thickness) or spheres (3-D).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from postprocess.analysis import Analysis
from postprocess.deposit import check_body_gap, main_body

AXES = ("x", "y", "z")


def frame_dimension(frame) -> int:
    """2 when every z is the same (LAMMPS writes z = 0 in 2-D runs), else 3."""
    if "z" not in frame or frame.natoms == 0:
        return 2
    z = frame["z"]
    return 2 if np.all(z == z[0]) else 3


def particle_masses(frame, density: float = 1.0, dimension: int | None = None) -> np.ndarray:
    if "mass" in frame:
        return frame["mass"]
    if "radius" not in frame:
        raise ValueError(f"frame at step {frame.timestep} has neither a mass nor a radius column")
    r = frame["radius"]
    dim = dimension or frame_dimension(frame)
    return density * (math.pi * r**2 if dim == 2 else 4.0 / 3.0 * math.pi * r**3)


class Runout(Analysis):
    """Centre-of-mass runout between two frames and the kinetic-energy history.

    Parameters: ``flow_axis`` (default x), ``vertical_axis`` (default y in
    2-D dumps, z in 3-D), ``g`` (gravity, default 9.81; 1 in the study's
    dimensionless units), ``base_level`` (height of zero potential energy),
    ``dt`` (time per timestep when frames carry no time), ``front_percentile``
    (99), ``rear_percentile`` (1), ``stop_ratio`` (E_k/E_p,i below which the
    flow counts as stopped, 1e-4), ``density`` (for masses from radii),
    ``frames`` ((first, last) indices, default (0, -1)), ``body_gap`` (the
    link gap of :func:`postprocess.deposit.main_body` in units of the smaller
    diameter, default 0.5; None: no ``mu_body``).
    """

    name = "runout"

    def __init__(self, flow_axis="x", vertical_axis=None, g=9.81, base_level=0.0, dt=1.0,
                 front_percentile=99.0, rear_percentile=1.0, stop_ratio=1e-4, density=1.0,
                 frames=(0, -1), body_gap=0.5):
        if flow_axis not in AXES:
            raise ValueError(f"flow_axis must be one of x, y, z, got {flow_axis!r}")
        if vertical_axis is not None and (vertical_axis not in AXES or vertical_axis == flow_axis):
            raise ValueError(f"vertical_axis must be one of x, y, z and differ from flow_axis, "
                             f"got {vertical_axis!r}")
        if not 0.0 <= rear_percentile < front_percentile <= 100.0:
            raise ValueError("need 0 <= rear_percentile < front_percentile <= 100")
        if g <= 0 or dt <= 0 or stop_ratio <= 0 or density <= 0:
            raise ValueError("g, dt, stop_ratio and density must be > 0")
        super().__init__(flow_axis=flow_axis, vertical_axis=vertical_axis, g=g,
                         base_level=base_level, dt=dt, front_percentile=front_percentile,
                         rear_percentile=rear_percentile, stop_ratio=stop_ratio, density=density,
                         frames=tuple(frames), body_gap=check_body_gap(body_gap))

    def _prepare(self):
        self._rows = []       # per frame: time, xcm, hcm, front, rear, ek, ep
        self._vertical = self.vertical_axis
        # particle snapshots of the two compared frames, for the main body
        self._picked = {}
        self._recent = deque(maxlen=max([1] + [-k for k in self.frames if k < 0]))

    def _snapshot(self, frame, m, x, h):
        if self.body_gap is None or "radius" not in frame:
            return
        count = len(self._rows)
        coords = np.column_stack([frame[a] for a in AXES if a in frame])
        ids = frame["id"] if "id" in frame else np.arange(frame.natoms, dtype=float)
        snap = {"id": ids, "m": m, "x": x, "h": h, "points": coords, "radius": frame["radius"]}
        for k in self.frames:
            if k == count:
                self._picked[k] = snap
        self._recent.append(snap)

    def _single_frame(self, frame):
        if self._vertical is None:
            self._vertical = "y" if frame_dimension(frame) == 2 else "z"
        m = particle_masses(frame, self.density)
        x, h = frame[self.flow_axis], frame[self._vertical]
        total = m.sum()
        ek = 0.0
        velocities = [c for c in ("vx", "vy", "vz") if c in frame]
        if velocities:
            ek = 0.5 * float(np.sum(m * sum(frame[c] ** 2 for c in velocities)))
        self._snapshot(frame, m, x, h)
        time = frame.time if frame.time is not None else frame.timestep * self.dt
        front, rear = np.percentile(x, [self.front_percentile, self.rear_percentile])
        self._rows.append((time, float(np.dot(m, x) / total), float(np.dot(m, h) / total),
                           float(front), float(rear), ek,
                           float(np.sum(m * self.g * (h - self.base_level)))))

    def _conclude(self):
        rows = np.array(self._rows)
        for index in self.frames:
            if not -len(rows) <= index < len(rows):
                raise ValueError(f"frame index {index} is out of range for {len(rows)} frames")
        first, last = rows[self.frames[0]], rows[self.frames[1]]
        h_cm = abs(last[2] - first[2])
        l_cm = abs(last[1] - first[1])
        ep_initial = rows[0, 6]
        ratio = rows[:, 5] / ep_initial if ep_initial > 0 else np.full(len(rows), np.nan)
        peak = int(np.nanargmax(ratio)) if np.any(np.isfinite(ratio)) else 0
        stopped = np.nonzero(ratio[peak:] < self.stop_ratio)[0]
        result = {
            "H_cm": h_cm,
            "L_cm": l_cm,
            "mu_global": h_cm / l_cm if l_cm > 0 else math.inf,
            "front": float(last[3]),
            "deposit_length": float(last[3] - last[4]),
            "stop_time": float(rows[peak + stopped[0], 0]) if stopped.size else None,
            "time": rows[:, 0].tolist(),
            "front_series": rows[:, 3].tolist(),
            "ek_over_ep_initial": ratio.tolist(),
            "vertical_axis": self._vertical,
        }
        result.update(self._body_runout(len(rows)))
        return result

    def _pick(self, k, count):
        if k >= 0:
            return self._picked.get(k)
        return self._recent[k] if -k <= min(len(self._recent), count) else None

    def _body_runout(self, count):
        """mu = H_cm / L_cm of the last frame's main body (the same particles in both frames)."""
        none = {"H_cm_body": None, "L_cm_body": None, "mu_body": None,
                "body_count": None, "runaway_count": None}
        first, last = self._pick(self.frames[0], count), self._pick(self.frames[1], count)
        if first is None or last is None:
            return none
        body = main_body(last["points"], last["radius"], last["m"], self.body_gap)
        ids = last["id"][body]
        in_first = np.isin(first["id"], ids)
        in_last = np.isin(last["id"], first["id"][in_first])
        if not in_first.any():
            return none

        def centre(s, sel):
            w = s["m"][sel]
            return np.dot(w, s["x"][sel]) / w.sum(), np.dot(w, s["h"][sel]) / w.sum()

        (x0, h0), (x1, h1) = centre(first, in_first), centre(last, in_last)
        h_cm, l_cm = float(abs(h1 - h0)), float(abs(x1 - x0))
        return {"H_cm_body": h_cm, "L_cm_body": l_cm,
                "mu_body": h_cm / l_cm if l_cm > 0 else math.inf,
                "body_count": int(in_last.sum()), "runaway_count": int(len(body) - in_last.sum())}
