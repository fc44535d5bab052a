"""Parameters that several analyses share, declared once (see postprocess.analysis.Param)."""

from __future__ import annotations

import math

from postprocess.analysis import Param

AXES = ("x", "y", "z")


def parse_body_gap(text: str):
    """Command-line text of ``body_gap``: a number >= 0, or 'none' (every particle counts)."""
    if text.lower() == "none":
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not value >= 0:
        raise ValueError(f"must be a number >= 0 or 'none', got '{text}'")
    return value


def check_body_gap(body_gap):
    """An analysis's ``body_gap``: a link gap >= 0, or None for every particle."""
    if body_gap is not None and not body_gap >= 0:
        raise ValueError(f"body_gap must be >= 0 or None, got {body_gap!r}")
    return body_gap


def check_percentiles(values: dict) -> None:
    if not 0.0 <= values["rear_percentile"] < values["front_percentile"] <= 100.0:
        raise ValueError("need 0 <= rear_percentile < front_percentile <= 100")


def check_positive(values: dict, *names: str) -> None:
    """Each named parameter is None (its default is chosen from the frame) or > 0."""
    for name in names:
        if values[name] is not None and values[name] <= 0:
            raise ValueError(f"{name} must be > 0, got {values[name]}")


def axis(name: str, default, help: str) -> Param:
    """An axis parameter; default None means 'the analysis chooses from the frame'."""
    return Param(name, default, help, parse=str, choices=AXES if default is not None else AXES + (None,))


BODY_GAP = Param("body_gap", 0.5, "the deposit's main body links particles whose surface gap is at most "
                 "this times the smaller diameter; 'none' keeps every particle", parse=parse_body_gap)
FRONT_PERCENTILE = Param("front_percentile", 99.0, "percentile of the flow coordinate taken as the front")
REAR_PERCENTILE = Param("rear_percentile", 1.0, "percentile of the flow coordinate taken as the rear")
THRESHOLD = Param("threshold", None, "radius splitting small from large (default: the middle of the "
                  "widest gap in the sorted radii)")
ALLOW_WRAPPED = Param("allow_wrapped", False, "along a periodic axis with neither unwrapped positions nor "
                      "image flags in the dump, compare wrapped positions (with a warning) instead of "
                      "refusing", parse=None)
