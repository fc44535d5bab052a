"""Plots of the analyses (matplotlib, PNG), coloured as the studies colour speeds.

Study 001 colours speeds in five bands: 0, (0, 0.25], (0.25, 0.5],
(0.5, 0.75] and (0.75, 1] x v_max (dark blue, light blue, green, yellow, red).
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from postprocess.io.output import save_figure  # noqa: E402

SPEED_BAND_COLOURS = ["#00008b", "#87cefa", "#2e8b57", "#ffd700", "#d62728"]


def speed_bands(speed: np.ndarray, vmax: float | None = None) -> np.ndarray:
    """Band index 0..4 of each speed: 0 at rest, then quarters of v_max."""
    vmax = float(np.max(speed)) if vmax is None else vmax
    if vmax <= 0:
        return np.zeros(len(speed), dtype=int)
    fraction = speed / vmax
    return np.where(fraction <= 0, 0, np.clip(np.ceil(fraction * 4).astype(int), 1, 4))


def unit_label(quantity: str, unit: str | None) -> str:
    """An axis label with its unit; without one, the deck's own units are meant."""
    return f"{quantity} [{unit}]" if unit else f"{quantity} (deck units)"


def force_time(obstacles: dict, path, force_unit: str | None = None, time_unit: str | None = None) -> None:
    """Normal and shear force on each obstacle against time (study 001, eq. 4 and Fig. 8)."""
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    for name, series in obstacles.items():
        axes[0].plot(series["time"], series["normal"], label=name)
        axes[1].plot(series["time"], series["shear"], label=name)
    axes[0].set_ylabel(unit_label("normal force F_n", force_unit))
    axes[1].set_ylabel(unit_label("shear force F_s", force_unit))
    axes[1].set_xlabel(unit_label("time t", time_unit))
    axes[0].legend()
    save_figure(fig, path)
    plt.close(fig)


def lorenz_curves(results: dict, path) -> None:
    fig, ax = plt.subplots(figsize=(5, 5))
    y = 100 * np.asarray(results["depth_fraction"])
    ax.plot(y, 100 * np.asarray(results["lorenz_small"]), ":", label=f"small, G = {results['gini_small']:.2f}")
    ax.plot(y, 100 * np.asarray(results["lorenz_large"]), "-", label=f"large, G = {results['gini_large']:.2f}")
    ax.plot([0, 100], [0, 100], "k--", lw=0.8, label="perfect mixing")
    ax.set_xlabel("depth from the top y/y_max [%]")
    ax.set_ylabel("cumulative share [%]")
    ax.legend()
    save_figure(fig, path)
    plt.close(fig)


def deposit_map(frame, flow_axis: str, vertical_axis: str, path, length_unit: str | None = None) -> None:
    """Side view of a frame, particles in the five speed bands of study 001."""
    speed = np.sqrt(sum((frame[c] ** 2 for c in ("vx", "vy", "vz") if c in frame),
                        np.zeros(frame.natoms)))
    bands = speed_bands(speed)
    fig, ax = plt.subplots(figsize=(8, 3))
    ax.scatter(frame[flow_axis], frame[vertical_axis], s=2,
               c=[SPEED_BAND_COLOURS[b] for b in bands])
    ax.set_aspect("equal")
    ax.set_xlabel(unit_label(f"{flow_axis} (flow)", length_unit))
    ax.set_ylabel(unit_label(vertical_axis, length_unit))
    save_figure(fig, path)
    plt.close(fig)


def deposit_plan(frame, path, across: str = "y", along: str = "x", height: str = "z",
                 length_unit: str | None = None, obstacles=()) -> None:
    """Plan view of a deposit (study 001, Figs. 7 and 10), balls coloured by height.

    ``obstacles``: (name, along_lo, along_hi, across_lo, across_hi) footprints
    drawn over the balls, e.g. the dam the deposit piles against.
    """
    fig, ax = plt.subplots(figsize=(9, 4))
    order = np.argsort(frame[height])
    points = ax.scatter(frame[along][order], frame[across][order], s=1.5,
                        c=frame[height][order], cmap="viridis")
    fig.colorbar(points, ax=ax, label=unit_label(f"height {height}", length_unit))
    for name, a0, a1, c0, c1 in obstacles:
        ax.add_patch(matplotlib.patches.Rectangle((a0, c0), a1 - a0, c1 - c0, fill=False,
                                                  edgecolor="k", lw=1.2))
        ax.annotate(name, ((a0 + a1) / 2, c1), ha="center", va="bottom", fontsize=8)
    ax.set_aspect("equal")
    ax.set_xlabel(unit_label(f"{along} (down the chute)", length_unit))
    ax.set_ylabel(unit_label(f"{across} (across)", length_unit))
    save_figure(fig, path)
    plt.close(fig)


def mu_against(values, mus, parameter: str, path, groups=None, quantity: str = "mu = H_cm / L_cm",
               group_name: str | None = None) -> dict:
    """A scalar (default mu = H_cm/L_cm) against a swept parameter (study 003, Figs. 11-12).

    ``groups`` optionally labels each point (e.g. the size ratio), one line per label.
    Repeats (seeds) at one parameter value are drawn as points; the line joins their means.
    Returns the lines drawn: {label: (parameter values, means)}.
    """
    values, mus = np.asarray(values, float), np.asarray(mus, float)
    labels = np.asarray(groups) if groups is not None else np.full(len(values), "")
    fig, ax = plt.subplots(figsize=(6, 4))
    lines = {}
    for label in dict.fromkeys(labels.tolist()):
        pick = labels == label
        x, y = values[pick], mus[pick]
        at = np.unique(x)
        lines[label] = (at, np.array([y[x == v].mean() for v in at]))
        line, = ax.plot(*lines[label], "o-", label=str(label) if label != "" else None)
        if len(at) < len(x):
            ax.plot(x, y, ".", color=line.get_color(), alpha=0.5)
    ax.set_xlabel(parameter)
    ax.set_ylabel(quantity)
    if groups is not None:
        ax.legend(title=group_name)
    save_figure(fig, path)
    plt.close(fig)
    return lines


def velocity_field_plot(field: dict, vortices: dict, path, length_unit: str | None = None,
                        title: str = "") -> None:
    """The velocity field in the frame moving with the avalanche, streamlines and vortex
    centres (study 000, Fig. 1a); ``vortices`` is postprocess.vortices.vortex_pair's result."""
    ex, ey = np.asarray(field["x_edges"]), np.asarray(field["y_edges"])
    cx, cy = 0.5 * (ex[1:] + ex[:-1]), 0.5 * (ey[1:] + ey[:-1])
    u, v = np.nan_to_num(np.asarray(field["u"], float)), np.nan_to_num(np.asarray(field["v"], float))
    w = np.asarray(field["vorticity"], float)
    fig, ax = plt.subplots(figsize=(5, 6))
    mesh = ax.pcolormesh(ex, ey, w, cmap="coolwarm", shading="flat",
                         vmin=-np.nanmax(np.abs(w)), vmax=np.nanmax(np.abs(w)))
    ax.streamplot(cx, cy, u, v, color="k", linewidth=0.6, density=1.2)
    for side, marker in (("left", "o"), ("right", "s")):
        centre = vortices.get(f"vortex_{side}")
        if centre:
            ax.plot(*centre, marker, color="gold", mec="k", ms=9,
                    label=f"{side}: Gamma = {vortices[f'circulation_{side}']:.3g}")
    fig.colorbar(mesh, ax=ax, label="vorticity (1/time)")
    ax.set_xlabel(unit_label("across the slope x", length_unit))
    ax.set_ylabel(unit_label("downstream", length_unit))
    ax.set_aspect("equal")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title(title, fontsize=9)
    save_figure(fig, path)
    plt.close(fig)


def front_lines(snapshots, path, length_unit: str | None = None) -> None:
    """Front lines at several times, offset for reading, with their heads marked (study 000,
    Fig. 1b); ``snapshots``: (label, positions, line, heads) per time."""
    fig, ax = plt.subplots(figsize=(9, 5))
    step = max((np.nanmax(np.abs(line)) for _, _, line, _ in snapshots), default=1.0) * 2.5
    for k, (label, positions, line, heads) in enumerate(snapshots):
        offset = -k * step
        ax.plot(positions, np.asarray(line, float) + offset, lw=1, label=label)
        ax.plot([h["position"] for h in heads], [h["peak"] + offset for h in heads], "v", color="k", ms=4)
    ax.set_xlabel(unit_label("across the slope x", length_unit))
    ax.set_ylabel(unit_label("front line s(x), offset per time", length_unit))
    ax.legend(fontsize=7)
    save_figure(fig, path)
    plt.close(fig)


def head_width_fit(particles, widths, fit: dict, path, length_unit: str | None = None) -> None:
    """Head width against particles per head, with the least-squares line (study 000)."""
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(particles, widths, "o", ms=4, alpha=0.7)
    if fit.get("slope") is not None:
        xs = np.array([0, max(particles)])
        ax.plot(xs, fit["slope"] * xs + fit["intercept"], "k-",
                label=f"w = {fit['slope']:.3g} n + {fit['intercept']:.3g}, R^2 = {fit['r2']:.2f}")
        ax.legend(fontsize=8)
    ax.set_xlabel("particles in the head n")
    ax.set_ylabel(unit_label("head width w", length_unit))
    save_figure(fig, path)
    plt.close(fig)


def head_tail_plot(frame, profiles: dict, path, length_unit: str | None = None,
                   speed_unit: str | None = None) -> None:
    """A model II snapshot coloured by along-slope speed, with its thickness and speed
    profiles (study 000, Fig. 2b); ``profiles`` is postprocess.headtail's result."""
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(9, 7))
    points = axes[0].scatter(frame["x"], frame["y"], s=3, c=frame["vx"], cmap="viridis")
    fig.colorbar(points, ax=axes, location="right", label=unit_label("along-slope speed", speed_unit))
    axes[0].set_aspect("equal")
    axes[0].set_ylabel(unit_label("height y", length_unit))
    axes[1].plot(profiles["positions"], profiles["thickness"], "k-")
    axes[1].set_ylabel(unit_label("thickness", length_unit))
    axes[2].plot(profiles["positions"], profiles["speed"], "b-")
    if profiles.get("speed_peak") is not None:
        axes[2].axvline(profiles["speed_peak"], color="r", lw=0.8, label="speed peak")
        axes[2].legend(fontsize=8)
    axes[2].set_ylabel(unit_label("mean along-slope speed", speed_unit))
    axes[2].set_xlabel(unit_label("along the slope x", length_unit))
    save_figure(fig, path)
    plt.close(fig)


def drum_avalanches_plot(results: dict, path, log=None) -> None:
    """Study 002's figures from one run: Fig. 3 (surface angle), Figs. 8-10 (avalanches), 4-6 (bulk)."""
    series = results["series"]
    t = np.array([f["time"] for f in series])
    raw = np.array([np.nan if f["surface_angle"] is None else f["surface_angle"] for f in series])
    smooth = np.array([np.nan if f["surface_angle_smooth"] is None else f["surface_angle_smooth"]
                       for f in series])
    moving = [f for f in series if f["mobile"]]
    h = np.array([f["com_height"] for f in moving])
    panels = 7 if log is not None else 4
    fig, axes = plt.subplots(2, 4, figsize=(16, 7))
    ax = axes[0, 0]
    ax.plot(t, raw, lw=0.5, color="0.6", label="raw")
    ax.plot(t, smooth, lw=1.0, color="k", label="10-frame mean")
    for e in results["avalanches"]:
        ax.axvspan(e["start"], e["end"], color="#d62728", alpha=0.15 if e["counted"] else 0.05, lw=0)
    ax.set(xlabel="t [s]", ylabel="surface angle [deg]", title="Fig. 3: surface angle")
    ax.legend(fontsize=7)
    for ax, key, label, title in ((axes[0, 1], "speed", "v [m/s]", "Fig. 8: avalanche speed"),
                                  (axes[0, 2], "density", "density", "Fig. 9: avalanche density"),
                                  (axes[0, 3], "n_over_nmax", "N / N_total", "Fig. 10: mobile share")):
        values = np.array([np.nan if f[key] is None else f[key] for f in moving])
        ax.scatter(h, values, s=2, color="k", alpha=0.3)
        ax.set(xlabel="h [m]", ylabel=label, title=title)
    if log is not None:
        for ax, (xv, yv, xl, yl, title) in zip(axes[1, :3], (
                (log.com_y, log.e_trans, "com y [m]", "E_trans [J/m]", "Fig. 4"),
                (log.com_y, log.e_rot, "com y [m]", "E_rot [J/m]", "Fig. 5"),
                (log.e_trans, log.e_rot, "E_trans [J/m]", "E_rot [J/m]", "Fig. 6"))):
            ax.plot(xv, yv, lw=0.3, color="k")
            ax.set(xlabel=xl, ylabel=yl, title=title + " (relative to the drum)")
    for ax in axes.flat[panels:]:
        if not ax.has_data():
            ax.axis("off")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
