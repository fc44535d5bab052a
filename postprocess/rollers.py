"""Where the discs that roll away from a 2-D deposit leave the mass, and how they move (study 003).

A roller is a disc outside the main body (postprocess/deposit.py: the
linked cluster of largest mass) in the last frame. Walking the frames, its
departure is the first frame after the last one in which it belonged to
that frame's main body. At departure we record its time, position, speed
and spin ratio |omega| r / |v| (1 for rolling without slip, which
dissipates nothing on a flat bed), and where it left, by these rules (ours;
``near`` is a parameter, in large-disc diameters d_l):

- ``front``: within ``near`` d_l behind the body's leading edge (its largest x);
- ``foot``: otherwise within ``near`` d_l of the foot, the corner x = ``foot_x``
  where the incline meets the horizontal plane;
- ``surface``: otherwise, launched from the free surface behind the front.

A disc that was never in a frame's body (a frame rate too coarse to catch
it inside) departs at the first frame.
"""

from __future__ import annotations

import numpy as np

from postprocess.deposit import main_body


def _body(frame, link_gap: float) -> np.ndarray:
    points = np.column_stack([frame["x"], frame["y"]])
    radius = np.asarray(frame["radius"], float)
    return main_body(points, radius, radius ** 2, link_gap)


def departures(frames, foot_x: float = 0.0, near: float = 3.0, link_gap: float = 0.5) -> dict:
    """Each roller's departure, and the count of discs outside the body in every frame."""
    if len(frames) < 2:
        raise ValueError(f"rollers need at least 2 frames, got {len(frames)}")
    ids = np.asarray(frames[-1]["id"], int)
    for f in frames:
        if not np.array_equal(np.asarray(f["id"], int), ids):
            raise ValueError(f"frame at step {f.timestep} holds other ids than the last frame (sort them by id)")
    bodies = [_body(f, link_gap) for f in frames]
    rollers = np.flatnonzero(~bodies[-1])
    d_l = 2 * float(np.max(frames[-1]["radius"]))
    inside = np.array([b[rollers] for b in bodies])           # frames x rollers
    events = []
    for col, i in enumerate(rollers):
        was_in = np.flatnonzero(inside[:, col])
        k = min(was_in[-1] + 1, len(frames) - 1) if was_in.size else 0
        f, body = frames[k], bodies[k]
        x, y = float(f["x"][i]), float(f["y"][i])
        v = float(np.hypot(f["vx"][i], f["vy"][i]))
        spin = abs(float(f["omegaz"][i])) * float(f["radius"][i]) / v if v > 0 else float("nan")
        front = float(np.max(np.asarray(f["x"])[body])) if body.any() else float("nan")
        where = ("front" if x >= front - near * d_l else "foot" if abs(x - foot_x) <= near * d_l else "surface")
        last = frames[-1]
        v_end = float(np.hypot(last["vx"][i], last["vy"][i]))
        events.append({"id": int(ids[i]), "time": float(f.time if f.time is not None else f.timestep), "x": x,
                       "y": y, "speed": v, "spin_ratio": spin, "body_front": front, "where": where,
                       "speed_end": v_end,
                       "spin_ratio_end": abs(float(last["omegaz"][i])) * float(last["radius"][i]) / v_end
                       if v_end > 0 else float("nan"),
                       "x_end": float(last["x"][i]), "large": bool(float(last["radius"][i]) > 0.75 * d_l / 2)})
    times = [float(f.time if f.time is not None else f.timestep) for f in frames]
    outside = [int(np.count_nonzero(~b)) for b in bodies]
    where = [e["where"] for e in events]
    return {"rollers": len(events), "d_l": d_l, "events": events,
            "by_place": {p: where.count(p) for p in ("front", "foot", "surface")},
            "series": {"time": times, "outside_body": outside}}
