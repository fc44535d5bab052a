"""Head-tail structure of a 2-D avalanche seen in a vertical section (study 000, model II, Fig. 2).

The flow runs along ``flow_axis`` (x, downstream +x by default) over a wall
at height ``wall`` on ``normal_axis`` (y). In bins of ``bin_width``
(default one mean diameter) along the flow:

* thickness h(x): the highest particle top (centre + radius) above the wall;
* along-slope velocity u(x): the mean flow velocity of the particles.

The head is the bin of greatest thickness; its thickness is compared with
the tail's mean (the occupied bins upstream of the head). The study finds a
head-tail structure (a thick head, a thin elongated tail) and along-slope
velocity "peaks inside the avalanche", not at its front: ``speed_peak``
is where u is largest, ``speed_peak_behind_front`` its distance behind the
front (the most downstream particle edge), in mean diameters, and
``peak_over_front`` the peak speed over that of the frontmost occupied bin
(1 when the front is fastest).
"""

from __future__ import annotations

import numpy as np

from postprocess.analysis import Analysis, Param
from postprocess.params import axis, check_positive


def binned_profiles(flow, height, speed, radius, bin_width):
    """Bin centres, thickness (highest top) and mean speed per bin; NaN where a bin is empty."""
    lo = flow.min()
    nbins = max(int(np.ceil((flow.max() - lo) / bin_width)), 1)
    index = np.minimum(((flow - lo) / bin_width).astype(int), nbins - 1)
    thickness = np.full(nbins, -np.inf)
    np.maximum.at(thickness, index, height + radius)
    count = np.bincount(index, minlength=nbins).astype(float)
    total = np.bincount(index, weights=speed, minlength=nbins)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_speed = total / count
    thickness[count == 0] = np.nan
    mean_speed[count == 0] = np.nan
    return lo + (np.arange(nbins) + 0.5) * bin_width, thickness, mean_speed


class HeadTail(Analysis):
    """Thickness and along-slope velocity profiles of each frame; head against tail.

    Results: the last frame's scalars and its profiles (``positions``,
    ``thickness``, ``speed``); ``series`` per frame.
    """

    name = "headtail"
    summary = "head-tail structure: thickness and along-slope velocity profiles (study 000, model II)"
    params = (
        axis("flow_axis", "x", "the along-slope axis"),
        axis("normal_axis", "y", "the axis normal to the slope"),
        Param("downstream", 1, "flow direction along the flow axis", parse=int, choices=(-1, 1)),
        Param("wall", 0.0, "the wall's position on the normal axis"),
        Param("bin_width", None, "bin width along the flow (default one mean diameter)"),
    )
    scalars = ("head_thickness", "tail_thickness", "head_to_tail", "head_position", "front",
               "speed_peak", "speed_peak_behind_front", "peak_over_front", "length")
    series_columns = ("timestep", "time", "front", "head_position", "head_thickness", "tail_thickness",
                      "head_to_tail", "speed_peak", "speed_peak_behind_front", "peak_over_front")
    csv_columns = ("position", "thickness", "speed")    # the last frame's profiles

    def _check(self, values):
        if values["flow_axis"] == values["normal_axis"]:
            raise ValueError(f"flow_axis and normal_axis must differ, got {values['flow_axis']!r} twice")
        check_positive(values, "bin_width")
        return values

    def _prepare(self):
        self._frames = []

    def _single_frame(self, frame):
        flow = self.downstream * frame[self.flow_axis]
        height = frame[self.normal_axis] - self.wall
        radius = frame["radius"] if "radius" in frame else np.zeros(frame.natoms)
        velocity = f"v{self.flow_axis}"
        speed = self.downstream * frame[velocity] if velocity in frame else np.full(frame.natoms, np.nan)
        diameter = 2 * float(radius.mean()) if radius.any() else 1.0
        at, thickness, mean_speed = binned_profiles(flow, height, speed, radius, self.bin_width or diameter)
        head = int(np.nanargmax(thickness))
        tail = thickness[:head]
        tail = tail[np.isfinite(tail)]
        front = float(np.max(flow + radius))
        row = {"timestep": frame.timestep,
               "time": frame.time if frame.time is not None else float(frame.timestep),
               "front": self.downstream * front, "length": float(front - np.min(flow - radius)),
               "head_position": self.downstream * float(at[head]),
               "head_thickness": float(thickness[head]),
               "tail_thickness": float(tail.mean()) if tail.size else None,
               "speed_peak": None, "speed_peak_behind_front": None, "peak_over_front": None,
               "positions": (self.downstream * at).tolist(), "thickness": thickness.tolist(),
               "speed": mean_speed.tolist()}
        row["head_to_tail"] = row["head_thickness"] / row["tail_thickness"] if row["tail_thickness"] else None
        if np.any(np.isfinite(mean_speed)):
            peak = int(np.nanargmax(mean_speed))
            row["speed_peak"] = self.downstream * float(at[peak])
            row["speed_peak_behind_front"] = float((front - at[peak]) / diameter)
            frontmost = int(np.flatnonzero(np.isfinite(mean_speed))[-1])
            if mean_speed[frontmost] > 0:
                row["peak_over_front"] = float(mean_speed[peak] / mean_speed[frontmost])
        self._frames.append(row)

    def _conclude(self):
        last = dict(self._frames[-1])
        last["series"] = [{k: f[k] for k in self.series_columns} for f in self._frames]
        return last

    def csv_rows(self):
        r = self.results
        return list(zip(r["positions"], r["thickness"], r["speed"]))

    def report(self):
        r = self.results
        ratio = f"{r['head_to_tail']:.3g}" if r["head_to_tail"] is not None else "none"
        behind = (f"{r['speed_peak_behind_front']:.3g}" if r["speed_peak_behind_front"] is not None
                  else "none")
        return (f"head thickness = {r['head_thickness']:.6g}, head/tail = {ratio}, "
                f"speed peak {behind} diameters behind the front")
