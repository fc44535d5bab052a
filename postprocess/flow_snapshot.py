"""Plan-view snapshots of a flow in study 001's five speed bands (Fig. 5), framed on the flow.

A frame's balls are drawn in plan (x down the chute, y across) at their
size, coloured by band: at rest below ``v_rest``, then the four quarters of
the frame's largest speed, as ``decks/include/chute_output.in`` colours its
``dump image`` frames. The view is framed on the flow's extent over all the
frames of a run (``flow_bounds``), so the balls fill the picture; the chute's
walls and bed breaks (``ChuteOutline``) and obstacle footprints are drawn,
with a legend of the bands and the frame's time.
"""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

from postprocess.io.output import save_figure  # noqa: E402
from postprocess.plots import SPEED_BAND_COLOURS  # noqa: E402


def bands_of(speed: np.ndarray, v_rest: float) -> np.ndarray:
    """Band 0..4 of each speed: 0 below v_rest, then quarters of the frame's largest speed
    (the deck's ``v_band``: (v >= v_rest) (1 + floor(4 v / v_max) - (v >= v_max)))."""
    speed = np.asarray(speed, float)
    vmax = float(speed.max()) if speed.size else 0.0
    moving = speed >= v_rest
    if vmax <= 0:
        return np.zeros(speed.shape, dtype=int)
    quarter = 1 + np.floor(4 * speed / vmax).astype(int) - (speed >= vmax)
    return np.where(moving, quarter, 0)


def band_labels(v_rest: float) -> list[str]:
    return [f"at rest (< {v_rest:g} m/s)", "0-25 % of the frame's top speed", "25-50 %", "50-75 %", "75-100 %"]


@dataclass
class ChuteOutline:
    """The study-001 chute in plan: side walls at y = +-half_width from x_top to x_end, the
    incline's end (x_arc) and the run-out's start (x_runout), where the bed bends."""

    x_top: float
    x_arc: float
    x_runout: float
    x_end: float
    half_width: float

    def draw(self, ax) -> None:
        for y in (-self.half_width, self.half_width):
            ax.plot([self.x_top, self.x_end], [y, y], color="0.3", lw=1.5)
        ax.plot([self.x_end, self.x_end], [-self.half_width, self.half_width], color="0.3", lw=1.5)
        ax.plot([self.x_top, self.x_top], [-self.half_width, self.half_width], color="0.3", lw=1.5)
        for x, name in ((self.x_arc, "incline | arc"), (self.x_runout, "arc | run-out")):
            ax.axvline(x, color="0.5", lw=0.8, ls="--")
            ax.annotate(name, (x, 1.0), xycoords=ax.get_xaxis_transform(), xytext=(2, -10),
                        textcoords="offset points", fontsize=7, color="0.35")


def flow_bounds(frames, margin: float = 0.05) -> tuple[float, float, float, float]:
    """The x and y extent of every ball over the frames, widened by ``margin`` of the larger side."""
    xs = np.concatenate([f["x"] for f in frames])
    ys = np.concatenate([f["y"] for f in frames])
    x0, x1, y0, y1 = xs.min(), xs.max(), ys.min(), ys.max()
    pad = margin * max(x1 - x0, y1 - y0, 1e-9)
    return x0 - pad, x1 + pad, y0 - pad, y1 + pad


def flow_snapshot(frame, path, time: float, v_rest: float, bounds, outline: ChuteOutline | None = None,
                  obstacles=()) -> None:
    """One frame in plan, its balls in their speed bands, framed on ``bounds`` (x0, x1, y0, y1).

    ``obstacles``: (name, x_lo, x_hi, y_lo, y_hi) footprints drawn over the balls.
    """
    speed = np.sqrt(frame["vx"] ** 2 + frame["vy"] ** 2 + frame["vz"] ** 2)
    bands = bands_of(speed, v_rest)
    x0, x1, y0, y1 = bounds
    aspect = (y1 - y0) / max(x1 - x0, 1e-12)
    fig, ax = plt.subplots(figsize=(10, max(2.5, min(8.0, 10 * aspect + 1.2))))
    order = np.argsort(bands)    # the fast balls on top
    diameters = 2 * np.asarray(frame["radius"], float)[order]
    balls = EllipseCollection(diameters, diameters, np.zeros(len(order)), units="xy",
                              offsets=np.column_stack([frame["x"][order], frame["y"][order]]),
                              offset_transform=ax.transData,
                              facecolors=[SPEED_BAND_COLOURS[b] for b in bands[order]], edgecolors="none")
    ax.add_collection(balls)
    if outline is not None:
        outline.draw(ax)
    for name, a0, a1, c0, c1 in obstacles:
        ax.add_patch(matplotlib.patches.Rectangle((a0, c0), a1 - a0, c1 - c0, facecolor="0.75",
                                                  edgecolor="k", lw=1.2, zorder=3))
        ax.annotate(name, ((a0 + a1) / 2, c1), ha="center", va="bottom", fontsize=8)
    handles = [matplotlib.patches.Patch(color=c, label=label)
               for c, label in zip(SPEED_BAND_COLOURS, band_labels(v_rest))]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False,
              title=f"top speed {speed.max():.2f} m/s", title_fontsize=8)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_title(f"t = {time:.3f} s, {len(speed)} balls", fontsize=10)
    ax.set_xlabel("x down the chute [m]")
    ax.set_ylabel("y across [m]")
    save_figure(fig, path)
    plt.close(fig)
