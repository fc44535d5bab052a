"""Avalanches as events in a drum run, and the angles around each (study 002, sections 3.1, 3.3).

* An avalanche is a run of frames in which at least ``min_mobile``
  particles move faster than v_thresh relative to the drum (section 3.3);
  runs separated by less than ``merge_gap`` are one avalanche, and runs
  shorter than ``min_duration`` are left out (a rattler, not an avalanche).
* phi_MS of an avalanche: the largest smoothed surface angle from the end
  of the previous avalanche to its first frame (the slope is stable up to
  phi_MS, section 3.1).
* phi_R of an avalanche: the mean raw surface angle over the ``rest_window``
  after its last frame, the slope at rest it leaves behind.
* The smoothed angle is the study's 10-frame moving average (Fig. 3,
  bottom), centred, over the frames present at the ends.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np


def moving_average(values, width: int = 10) -> np.ndarray:
    """Centred moving average over ``width`` frames; NaN entries are left out of each window."""
    v = np.asarray(values, dtype=float)
    if width < 1:
        raise ValueError(f"the moving-average width must be >= 1 frame, got {width}")
    ok = np.isfinite(v)
    filled = np.where(ok, v, 0.0)
    kernel = np.ones(width)
    lo = (width - 1) // 2
    sums = np.convolve(filled, kernel)[width - 1 - lo:width - 1 - lo + len(v)]
    counts = np.convolve(ok.astype(float), kernel)[width - 1 - lo:width - 1 - lo + len(v)]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(counts > 0, sums / counts, np.nan)


@dataclass
class Avalanche:
    first: int                 # frame indices, inclusive
    last: int
    start: float               # times of those frames
    end: float
    peak_mobile: int
    angle_before: float | None = None     # phi_MS of this avalanche
    angle_after: float | None = None      # phi_R of this avalanche

    def as_dict(self) -> dict:
        d = asdict(self)
        d["duration"] = self.end - self.start
        return d


def find_avalanches(times, mobile, min_mobile: int, merge_gap: float = 0.05,
                    min_duration: float = 0.05) -> list[Avalanche]:
    t = np.asarray(times, dtype=float)
    n = np.asarray(mobile)
    if len(t) != len(n):
        raise ValueError("times and mobile counts differ in length")
    if min_mobile < 1:
        raise ValueError(f"min_mobile must be >= 1 particle, got {min_mobile}")
    active = n >= min_mobile
    runs, k = [], 0
    while k < len(active):
        if active[k]:
            j = k
            while j + 1 < len(active) and active[j + 1]:
                j += 1
            if runs and t[k] - t[runs[-1][1]] < merge_gap:
                runs[-1][1] = j
            else:
                runs.append([k, j])
            k = j + 1
        else:
            k += 1
    events = []
    for first, last in runs:
        if t[last] - t[first] < min_duration:
            continue
        events.append(Avalanche(first, last, float(t[first]), float(t[last]),
                                int(n[first:last + 1].max())))
    return events


def attach_angles(events: list[Avalanche], times, raw_angle, smooth_angle, rest_window: float = 0.2):
    """Fill in each avalanche's phi_MS (before) and phi_R (after); None where the run gives no interval."""
    t = np.asarray(times, dtype=float)
    raw = np.asarray(raw_angle, dtype=float)
    smooth = np.asarray(smooth_angle, dtype=float)
    for k, event in enumerate(events):
        begin = events[k - 1].last + 1 if k else 0
        before = smooth[begin:event.first + 1]
        if k and before.size and np.isfinite(before).any():
            event.angle_before = float(np.nanmax(before))
        limit = events[k + 1].first if k + 1 < len(events) else len(t)
        after = np.arange(event.last + 1, limit)
        after = after[t[after] <= t[event.last] + rest_window] if after.size else after
        values = raw[after]
        if after.size and t[after[-1]] - t[event.last] >= 0.5 * rest_window and np.isfinite(values).any():
            event.angle_after = float(np.nanmean(values))
    return events
