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

Frames with no atoms are skipped (the first frame is the first that holds
atoms). When the compared frames hold different atoms (a pour inserts them,
a deck deletes or loses them), H_cm and L_cm use the atoms present in both,
matched by id; ``atoms_compared`` says how many, and an
:class:`~postprocess.analysis.AtomSetWarning` is issued. ``runaway_count``
counts only those atoms too. The per-frame series (front, E_k/E_p,i) use
each frame's own atoms.
"""

from __future__ import annotations

import math
import warnings
from collections import deque

import numpy as np

from postprocess.analysis import Analysis, AtomSetWarning
from postprocess.deposit import check_body_gap, main_body
from postprocess.particles import common_atoms, frame_dimension, particle_masses

AXES = ("x", "y", "z")

__all__ = ["Runout", "frame_dimension", "particle_masses"]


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
        self._rows = []       # per frame: time, front, rear, ek, ep
        self._vertical = self.vertical_axis
        # particle snapshots of the two compared frames
        self._picked = {}
        self._recent = deque(maxlen=max([1] + [-k for k in self.frames if k < 0]))

    def _snapshot(self, frame, m, x, h):
        """Keep what the compared frames need: ids, masses, positions, radii."""
        count = len(self._rows)
        has_radius = "radius" in frame
        snap = {"timestep": frame.timestep, "natoms": frame.natoms,
                "id": frame["id"] if "id" in frame else None, "m": m, "x": x, "h": h,
                "points": np.column_stack([frame[a] for a in AXES if a in frame]) if has_radius else None,
                "radius": frame["radius"] if has_radius else None}
        for k in self.frames:
            if k == count:
                self._picked[k] = snap
        self._recent.append(snap)

    def _single_frame(self, frame):
        if self._vertical is None:
            self._vertical = "y" if frame_dimension(frame) == 2 else "z"
        m = particle_masses(frame, self.density)
        x, h = frame[self.flow_axis], frame[self._vertical]
        ek = 0.0
        velocities = [c for c in ("vx", "vy", "vz") if c in frame]
        if velocities:
            ek = 0.5 * float(np.sum(m * sum(frame[c] ** 2 for c in velocities)))
        self._snapshot(frame, m, x, h)
        time = frame.time if frame.time is not None else frame.timestep * self.dt
        front, rear = np.percentile(x, [self.front_percentile, self.rear_percentile])
        self._rows.append((time, float(front), float(rear), ek,
                           float(np.sum(m * self.g * (h - self.base_level)))))

    def _conclude(self):
        rows = np.array(self._rows)
        for index in self.frames:
            if not -len(rows) <= index < len(rows):
                raise ValueError(f"frame index {index} is out of range for {len(rows)} frames with atoms")
        first, last = self._pick(self.frames[0]), self._pick(self.frames[1])
        in_first, in_last = common_atoms(first["id"], last["id"], first["natoms"], last["natoms"])
        compared = int(in_first.sum())
        if compared == 0:
            raise ValueError(f"the compared frames at steps {first['timestep']} and {last['timestep']} "
                             f"have no atom in common")
        if compared != first["natoms"] or compared != last["natoms"]:
            warnings.warn(AtomSetWarning(
                f"runout: the atoms changed between the frames at steps {first['timestep']} "
                f"({first['natoms']} atoms) and {last['timestep']} ({last['natoms']}); H_cm and L_cm "
                f"use the {compared} present in both, matched by id"), stacklevel=2)
        (x0, h0), (x1, h1) = _centre(first, in_first), _centre(last, in_last)
        h_cm, l_cm = float(abs(h1 - h0)), float(abs(x1 - x0))
        ep_initial = rows[0, 4]
        ratio = rows[:, 3] / ep_initial if ep_initial > 0 else np.full(len(rows), np.nan)
        peak = int(np.nanargmax(ratio)) if np.any(np.isfinite(ratio)) else 0
        stopped = np.nonzero(ratio[peak:] < self.stop_ratio)[0]
        final = rows[self.frames[1]]
        result = {
            "H_cm": h_cm,
            "L_cm": l_cm,
            "mu_global": _ratio(h_cm, l_cm),
            "atoms_first": first["natoms"],
            "atoms_last": last["natoms"],
            "atoms_compared": compared,
            "front": float(final[1]),
            "deposit_length": float(final[1] - final[2]),
            "stop_time": float(rows[peak + stopped[0], 0]) if stopped.size else None,
            "time": rows[:, 0].tolist(),
            "front_series": rows[:, 1].tolist(),
            "ek_over_ep_initial": ratio.tolist(),
            "vertical_axis": self._vertical,
        }
        result.update(self._body_runout(first, last, in_first, in_last))
        return result

    def _pick(self, k):
        return self._picked[k] if k >= 0 else self._recent[k]

    def _body_runout(self, first, last, in_first, in_last):
        """mu = H_cm / L_cm of the last frame's main body, over the atoms of both frames."""
        if self.body_gap is None or first["radius"] is None or last["radius"] is None:
            return {"H_cm_body": None, "L_cm_body": None, "mu_body": None,
                    "body_count": None, "runaway_count": None}
        body = main_body(last["points"], last["radius"], last["m"], self.body_gap)
        # the compared atoms come in the same order in both frames
        body_last = body & in_last
        body_first = np.zeros_like(in_first)
        body_first[np.flatnonzero(in_first)[body[in_last]]] = True
        count = int(body_last.sum())
        if count == 0:
            h_cm = l_cm = math.nan
        else:
            (x0, h0), (x1, h1) = _centre(first, body_first), _centre(last, body_last)
            h_cm, l_cm = float(abs(h1 - h0)), float(abs(x1 - x0))
        return {"H_cm_body": h_cm, "L_cm_body": l_cm,
                "mu_body": _ratio(h_cm, l_cm),
                "body_count": count, "runaway_count": int(in_last.sum()) - count}


def _ratio(h_cm: float, l_cm: float) -> float:
    """H/L; inf for a drop with no runout, NaN (null in JSON) when nothing moved."""
    if l_cm > 0:
        return h_cm / l_cm
    return math.inf if h_cm > 0 else math.nan


def _centre(snap, selected):
    """Mass-weighted centre (flow, height) of the selected particles of a snapshot."""
    w = snap["m"][selected]
    return np.dot(w, snap["x"][selected]) / w.sum(), np.dot(w, snap["h"][selected]) / w.sum()
