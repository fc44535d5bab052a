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

from postprocess.analysis import Analysis, AtomSetWarning, Param
from postprocess.deposit import main_body
from postprocess.params import (ALLOW_WRAPPED, AXES, BODY_GAP, FRONT_PERCENTILE, REAR_PERCENTILE, axis,
                                check_body_gap, check_percentiles)
from postprocess.particles import common_atoms, frame_dimension, particle_masses, unwrapped_positions


class Runout(Analysis):
    """Centre-of-mass runout between two frames and the kinetic-energy history.

    Results: the scalars below; ``series`` (per frame: timestep, time,
    front, ek_over_ep_initial); ``vertical_axis``. ``front`` and
    ``deposit_length`` are the last compared frame's.
    """

    name = "runout"
    summary = "centre-of-mass runout, mu = H_cm/L_cm, front, stop time (study 003, eq. 3.1)"
    params = (
        axis("flow_axis", "x", "the flow direction"),
        axis("vertical_axis", None, "the height axis (default y in 2-D dumps, z in 3-D)"),
        Param("g", 9.81, "gravity (1 in study 003's dimensionless units)"),
        Param("base_level", 0.0, "height of zero potential energy"),
        Param("dt", 1.0, "time per timestep, for frames that carry no time"),
        FRONT_PERCENTILE,
        REAR_PERCENTILE,
        Param("stop_ratio", 1e-4, "E_k/E_p,i below which the flow counts as stopped"),
        Param("density", 1.0, "particle density, for masses from radii"),
        Param("frames", (0, -1), "indices (among frames with atoms) of the two compared frames",
              parse=int, nargs=2, metavar=("FIRST", "LAST")),
        BODY_GAP,
        ALLOW_WRAPPED,
    )
    scalars = ("mu_global", "H_cm", "L_cm", "mu_body", "H_cm_body", "L_cm_body", "body_count",
               "runaway_count", "front", "deposit_length", "stop_time", "atoms_first", "atoms_last",
               "atoms_compared")
    series_columns = ("timestep", "time", "front", "ek_over_ep_initial")
    has_plot = True

    def _check(self, values):
        if values["vertical_axis"] == values["flow_axis"]:
            raise ValueError(f"vertical_axis must be one of x, y, z and differ from flow_axis, "
                             f"got {values['vertical_axis']!r}")
        check_percentiles(values)
        if not min(values[k] for k in ("g", "dt", "stop_ratio", "density")) > 0:
            raise ValueError("g, dt, stop_ratio and density must be > 0")
        values["frames"] = tuple(int(k) for k in values["frames"])
        values["body_gap"] = check_body_gap(values["body_gap"])
        return values

    def report(self):
        r = self.results
        text = (f"mu_global = {r['mu_global']:.6g} (H_cm = {r['H_cm']:.6g}, L_cm = {r['L_cm']:.6g})")
        if r["mu_body"] is not None:
            text += (f"\nmu_body = {r['mu_body']:.6g} ({r['body_count']} in the main body, "
                     f"{r['runaway_count']} rolled away)")
        return text

    def plot(self, path, last_frame):
        from postprocess.plots import deposit_map

        deposit_map(last_frame, self.flow_axis, self.results["vertical_axis"], path)

    def _prepare(self):
        self._rows = []       # per frame: timestep, time, front, rear, ek, ep
        self._vertical = self.vertical_axis
        # particle snapshots of the two compared frames
        self._picked = {}
        self._recent = deque(maxlen=max([1] + [-k for k in self.frames if k < 0]))
        self._warned = set()    # axes whose wrapped positions were allowed, warned about once

    def _snapshot(self, frame, m, x, h):
        """Keep what the compared frames need: ids, masses, positions, radii."""
        count = len(self._rows)
        has_radius = "radius" in frame
        snap = {"timestep": frame.timestep, "natoms": frame.natoms,
                "id": frame["id"] if "id" in frame else None, "m": m, "x": x, "h": h,
                # the main body is found within the last frame: wrapped positions serve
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
        x, h = self._position(frame, self.flow_axis), self._position(frame, self._vertical)
        ek = 0.0
        velocities = [c for c in ("vx", "vy", "vz") if c in frame]
        if velocities:
            ek = 0.5 * float(np.sum(m * sum(frame[c] ** 2 for c in velocities)))
        self._snapshot(frame, m, x, h)
        time = frame.time if frame.time is not None else frame.timestep * self.dt
        front, rear = np.percentile(x, [self.front_percentile, self.rear_percentile])
        self._rows.append((frame.timestep, time, float(front), float(rear), ek,
                           float(np.sum(m * self.g * (h - self.base_level)))))

    def _position(self, frame, axis_name):
        """Positions that do not jump at a periodic boundary (postprocess/io/dump_frame.py)."""
        return unwrapped_positions(frame, axis_name, self.allow_wrapped, self._warned, "runout")

    def _conclude(self):
        rows = np.array(self._rows)
        if len(rows) < 2:
            raise ValueError(f"runout compares two frames; the input has {len(rows)} frame with atoms")
        for index in self.frames:
            if not -len(rows) <= index < len(rows):
                raise ValueError(f"frame index {index} is out of range for {len(rows)} frames with atoms")
        first, last = self._pick(self.frames[0]), self._pick(self.frames[1])
        if first["timestep"] == last["timestep"]:
            raise ValueError(f"runout compares frames {self.frames[0]} and {self.frames[1]}, both at step "
                             f"{first['timestep']}: a run of zero length")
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
        for snap, selected in ((first, in_first), (last, in_last)):
            if not np.sum(snap["m"][selected]) > 0:
                raise ValueError(f"the compared atoms of the frame at step {snap['timestep']} have zero "
                                 f"total mass: no centre of mass")
        (x0, h0), (x1, h1) = _centre(first, in_first), _centre(last, in_last)
        h_cm, l_cm = float(abs(h1 - h0)), float(abs(x1 - x0))
        ep_initial = rows[0, 5]
        ratio = rows[:, 4] / ep_initial if ep_initial > 0 else np.full(len(rows), np.nan)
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
            "front": float(final[2]),
            "deposit_length": float(final[2] - final[3]),
            "stop_time": float(rows[peak + stopped[0], 1]) if stopped.size else None,
            "series": [{"timestep": int(row[0]), "time": float(row[1]), "front": float(row[2]),
                        "ek_over_ep_initial": float(e)} for row, e in zip(rows, ratio)],
            "vertical_axis": self._vertical,
        }
        result.update(self._body_runout(first, last, in_first, in_last))
        return result

    def why_undefined(self, name: str) -> str:
        r = self.results
        if name.startswith(("mu_global", "mu_body")) and r.get(name) is not None:
            part = "H_cm_body" if name == "mu_body" else "H_cm"
            return ("no runout (L_cm = 0) with a drop: H/L is infinite" if r[part] > 0 else
                    "the centre of mass did not move (H_cm = L_cm = 0)")
        if name in ("mu_body", "H_cm_body", "L_cm_body", "body_count", "runaway_count"):
            if self.body_gap is None:
                return "no main body asked for (body_gap none)"
            if r.get("body_count") == 0:
                return "the main body holds none of the compared atoms"
            return "the main body needs a radius column in the compared frames"
        if name == "stop_time":
            return f"E_k/E_p,i never fell below stop_ratio = {self.stop_ratio:g} after its peak"
        return super().why_undefined(name)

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
