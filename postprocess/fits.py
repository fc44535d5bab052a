"""Least-squares fits the analyses report: straight lines with R^2, exponential growth."""

from __future__ import annotations

import math

import numpy as np


def linear_fit(x, y) -> dict:
    """y = slope x + intercept by least squares, with R^2 (None entries for fewer than 2 points)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 2 or np.ptp(x) == 0:
        return {"slope": None, "intercept": None, "r2": None, "points": int(len(x))}
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (slope * x + intercept)
    total = np.sum((y - y.mean()) ** 2)
    r2 = 1.0 - float(np.sum(residual**2) / total) if total > 0 else 1.0
    return {"slope": float(slope), "intercept": float(intercept), "r2": r2, "points": int(len(x))}


def growth_rate(time, amplitude, window: float) -> dict:
    """Rate s of amplitude ~ exp(s t), fitted to log(amplitude) over the early phase.

    A starter's own disorder first relaxes, so the phase starts at the
    smallest amplitude of the first half of the run, and spans ``window`` of
    the time left from there. Returns the rate, the fit's R^2, the points
    used and the phase's start and end.
    """
    t, a = np.asarray(time, float), np.asarray(amplitude, float)
    none = {"rate": None, "r2": None, "points": int(len(t)), "since": None, "until": None}
    if len(t) < 3 or not np.any(np.isfinite(a) & (a > 0)):
        return none
    first_half = t <= t[0] + 0.5 * (t[-1] - t[0])
    start = int(np.nanargmin(np.where(first_half & (a > 0), a, np.nan)))
    until = t[start] + window * (t[-1] - t[start])
    keep = (t >= t[start]) & (t <= until) & np.isfinite(a) & (a > 0)
    fit = linear_fit(t[keep], np.log(a[keep]))
    return {"rate": fit["slope"], "r2": fit["r2"], "points": fit["points"],
            "since": float(t[start]), "until": float(until) if math.isfinite(until) else None}
