"""Avalanches in a rotating drum (study 002, sections 3.1, 3.3 and 3.5).

* Mobile set: particles whose speed relative to the drum, |v - Omega x (r - c)|,
  exceeds ``vthresh`` (0.05 m/s in the study). Omega is ``omega``, or, with
  ``drum_log`` (the deck's energy.txt), the drum's angular velocity at each
  frame's time (the stop-and-go cycles change it).
* Per frame: N and N / N_total (Fig. 10: the mobile particles over all the
  particles in the drum), the mobile set's centre-of-mass height h above
  the drum's lowest point and its speed relative to the drum (Fig. 8), its
  density (particle area over the area of its alpha shape, Fig. 9; ours:
  the shape of the centres grown by their mean radius, so that a small
  avalanche does not read far above 1; non-round particles sit closer than
  their equivalent discs, up to 1.27 measured), and the surface angle of the whole filling,
  raw and as the 10-frame moving average (postprocess.drum_surface; Fig. 3),
  positive when the surface rises the way the drum turns (counter-clockwise
  for omega > 0: rising to +x).
* Avalanches as events, with phi_MS before and phi_R after each
  (postprocess.avalanche_events). The angles of repose and of marginal
  stability are the mean and standard deviation over the avalanches that
  start after ``from_time`` (with ``stages``, the deck's stages.txt: the
  start of the stop-and-go cycles, section 3.1).
* ``bulk_slide_share``: the share of the counted avalanches' frames in which more than
  half of the particles move, the whole filling sliding on the particles at
  the wall (the study's ball-bearing effect of round particles, the "neck"
  of Fig. 10).
* Particle radius: the dump's ``radius`` (the drum deck writes each
  particle's equivalent radius); particle areas are pi r^2.
"""

from __future__ import annotations

import math

import numpy as np

from postprocess.analysis import Analysis, Param
from postprocess.avalanche_events import attach_angles, find_avalanches, moving_average
from postprocess.drum_log import cycles_start, read_energy, read_stages
from postprocess.drum_surface import alpha_shape, grown_area, surface_angle
from postprocess.params import check_positive

__all__ = ["Avalanches", "alpha_shape", "surface_angle"]


def _path_or_none(text):
    return None if text in (None, "", "none") else str(text)


class Avalanches(Analysis):
    """Mobile set, avalanche events and surface angle per frame of a 2-D drum run.

    Results: ``n_total`` (particles in the last frame), ``n_avalanches``, the
    angles of repose and marginal stability with their standard deviations
    over the avalanches counted (None and a ``note`` when there are none),
    ``bulk_slide_share``; ``avalanches`` (one dict per event: first, last,
    start, end, duration, peak_mobile, angle_before, angle_after,
    counted); ``series`` (per frame: timestep, time, drum_omega, mobile,
    n_over_nmax, com_height, speed, density, surface_angle,
    surface_angle_smooth). The figure adds, with ``drum_log``, the bulk's
    energies against its centre-of-mass height (Figs. 4-6).
    """

    name = "avalanches"
    summary = "drum avalanches, surface angle, angles of repose and marginal stability (study 002)"
    has_plot = True
    params = (
        Param("centre", (0.0, 0.0), "the drum axis", nargs=2, metavar=("CX", "CY")),
        Param("omega", 0.0, "drum angular velocity [rad/s], counter-clockwise positive "
                            "(ignored with --drum-log)"),
        Param("drum_radius", None, "drum radius; needed for the surface angle"),
        Param("drum_log", None, "the drum deck's energy.txt: the drum's omega at each frame",
              parse=_path_or_none),
        Param("stages", None, "the drum deck's stages.txt: count avalanches from the first "
                              "stop-and-go cycle", parse=_path_or_none),
        Param("from_time", None, "count avalanches that start at or after this time"),
        Param("vthresh", 0.05, "speed relative to the drum above which a particle is mobile "
                               "(the study's 0.05 m/s)"),
        Param("min_mobile", 0.02, "least share of the particles that moves in an avalanche"),
        Param("merge_gap", 0.05, "avalanches closer than this [s] are one"),
        Param("min_duration", 0.05, "shortest avalanche [s]"),
        Param("rest_window", 0.2, "time after an avalanche over which phi_R is averaged [s]"),
        Param("smooth", 10, "frames of the surface angle's moving average", parse=int),
        Param("alpha", None, "alpha-shape radius (default three mean radii)"),
        Param("wall_clearance", None, "surface particles nearer the wall than this are left out "
                                      "(default two mean diameters)"),
    )
    scalars = ("angle_of_repose", "angle_of_marginal_stability", "angle_of_repose_std",
               "angle_of_marginal_stability_std", "n_avalanches", "n_total", "bulk_slide_share")
    series_columns = ("timestep", "time", "drum_omega", "mobile", "n_over_nmax", "com_height",
                      "speed", "density", "surface_angle", "surface_angle_smooth")

    def _check(self, values):
        if len(values["centre"]) != 2:
            raise ValueError(f"centre must be two coordinates, got {values['centre']!r}")
        if values["vthresh"] < 0:
            raise ValueError(f"vthresh must be >= 0, got {values['vthresh']}")
        if not 0.0 < values["min_mobile"] <= 1.0:
            raise ValueError(f"min_mobile must be a share in (0, 1], got {values['min_mobile']}")
        if values["smooth"] < 1:
            raise ValueError(f"smooth must be >= 1 frame, got {values['smooth']}")
        if values["merge_gap"] < 0 or values["min_duration"] < 0:
            raise ValueError("merge_gap and min_duration must be >= 0")
        check_positive(values, "drum_radius", "alpha", "wall_clearance", "rest_window")
        if values["stages"] is not None and values["from_time"] is not None:
            raise ValueError("give stages or from_time, not both")
        values["centre"] = tuple(float(c) for c in values["centre"])
        values["omega"] = float(values["omega"])
        return values

    def report(self):
        r = self.results
        text = f"frames = {len(r['series'])}, avalanches = {r['n_avalanches']}, n_total = {r['n_total']}"
        if r.get("angle_of_repose") is not None:
            text = (f"angle_of_repose = {r['angle_of_repose']:.4g} +- {r['angle_of_repose_std']:.2g}, "
                    f"angle_of_marginal_stability = {r['angle_of_marginal_stability']:.4g} +- "
                    f"{r['angle_of_marginal_stability_std']:.2g}\n") + text
        return text

    def plot(self, path, last_frame):
        from postprocess.plots import drum_avalanches_plot

        drum_avalanches_plot(self.results, path, self._log)

    def _prepare(self):
        self._frames = []
        self._log = read_energy(self.drum_log) if self.drum_log else None
        self._from = self.from_time
        # angles positive when the surface rises the way the drum carries the filling
        turning = self._log.drum_omega if self._log is not None else np.array([self.omega])
        self._sense = -1.0 if turning[np.argmax(np.abs(turning))] < 0 else 1.0
        if self.stages:
            self._from = cycles_start(read_stages(self.stages))

    def _single_frame(self, frame):
        x, y, r = frame["x"], frame["y"], frame["radius"]
        cx, cy = self.centre
        time = frame.time if frame.time is not None else float(frame.timestep)
        if self._log is not None:
            if frame.time is None:
                raise ValueError("the dump has no TIME (dump_modify time yes) to match the drum log")
            omega = self._log.omega_at(time)
        else:
            omega = self.omega
        ux = frame["vx"] + omega * (y - cy)    # v - Omega z x (r - c)
        uy = frame["vy"] - omega * (x - cx)
        mobile = np.hypot(ux, uy) > self.vthresh
        n = int(mobile.sum())
        row = {"timestep": frame.timestep, "time": time, "drum_omega": omega, "mobile": n,
               "n_over_nmax": n / len(x), "n_total": len(x), "com_height": None, "speed": None,
               "density": None, "surface_angle": None}
        if n:
            area = r[mobile] ** 2
            base = cy - self.drum_radius if self.drum_radius is not None else 0.0
            row["com_height"] = float(np.dot(area, y[mobile]) / area.sum()) - base
            row["speed"] = float(np.hypot(np.dot(area, ux[mobile]), np.dot(area, uy[mobile])) / area.sum())
            shape_area = grown_area(np.column_stack([x[mobile], y[mobile]]),
                                    self.alpha or 3.0 * float(np.mean(r)), float(np.mean(r[mobile])))
            row["density"] = float(math.pi * np.sum(r[mobile] ** 2) / shape_area)
        if self.drum_radius is not None:
            row["surface_angle"] = self._sense * surface_angle(x, y, r, self.centre, self.drum_radius,
                                                               self.alpha, self.wall_clearance)
        self._frames.append(row)

    def _conclude(self):
        frames = self._frames
        n_total = frames[-1]["n_total"]
        for f in frames:
            del f["n_total"]
        times = np.array([f["time"] for f in frames])
        raw = np.array([np.nan if f["surface_angle"] is None else f["surface_angle"] for f in frames])
        smooth = moving_average(raw, self.smooth)
        for f, s in zip(frames, smooth):
            f["surface_angle_smooth"] = None if not np.isfinite(s) else float(s)
        mobile = [f["mobile"] for f in frames]
        events = find_avalanches(times, mobile, max(1, math.ceil(self.min_mobile * n_total)),
                                 self.merge_gap, self.min_duration)
        attach_angles(events, times, raw, smooth, self.rest_window)
        start = -math.inf if self._from is None else self._from
        counted = [e for e in events if e.start >= start]
        table = []
        for e in events:
            d = e.as_dict()
            d["counted"] = e.start >= start
            table.append(d)
        in_events = np.zeros(len(frames), bool)
        for e in counted:
            in_events[e.first:e.last + 1] = True
        sliding = np.array(mobile) > 0.5 * n_total
        out = {"series": frames, "avalanches": table, "n_total": n_total,
               "n_avalanches": len(counted), "counted_from": None if self._from is None else self._from,
               "bulk_slide_share": float(sliding[in_events].mean()) if in_events.any() else 0.0,
               "angle_of_repose": None, "angle_of_marginal_stability": None,
               "angle_of_repose_std": None, "angle_of_marginal_stability_std": None}
        before = [e.angle_before for e in counted if e.angle_before is not None]
        after = [e.angle_after for e in counted if e.angle_after is not None]
        if before and after:
            out.update(angle_of_repose=float(np.mean(after)), angle_of_repose_std=float(np.std(after)),
                       angle_of_marginal_stability=float(np.mean(before)),
                       angle_of_marginal_stability_std=float(np.std(before)))
        elif self.drum_radius is not None:
            out["note"] = (f"no avalanche with a slope before and after it among {len(counted)} counted "
                           f"(of {len(events)}): no angles of repose and marginal stability")
        return out
