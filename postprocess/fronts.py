"""Fronts of a 2-D slope avalanche: front line, heads, wavelength, internal flow (study 000).

Study 000, model I: particles move on the slope plane with gravity along -y
(``F_g = -e_y V g (rho_p - rho_f)``), so by default the flow runs toward -y
and the front line is the most advanced particle edge in each strip across x.

* Front line s(x): in bins of width ``bin_width`` (default one mean diameter)
  along the cross-slope axis, the largest downstream coordinate (particle
  centre plus radius), measured from the mean front.
* Heads: peaks of s(x) whose topographic prominence is at least
  ``prominence`` (default one mean diameter). Width: the distance between the
  lowest points of the line towards the neighbouring heads; thickness: the
  peak's height above the higher of those two troughs;
  particles: those between the troughs that lie ahead of that trough level.
  The study reports head width growing linearly with its particle count.
* Dominant wavelength of s(x): the peak of its Hann-windowed power spectrum,
  refined by a parabola through the peak and its neighbours.
* Velocity field in the frame moving with the avalanche (its mean velocity
  subtracted) on a ``grid`` of cells, and its vorticity dv_y/dx - dv_x/dy
  (central differences; empty cells are NaN); the circulation of each half
  left and right of the axis of motion and the vortex centres
  (postprocess/vortices.py): the study's vortex pair has opposite signs.
* Front amplitude: the RMS of the front line about its mean (or about its
  running mean over ``detrend``), per frame; its growth rate s (amplitude ~
  exp(s t)) is fitted over the early phase (postprocess/fits.py: from the
  smallest amplitude, after the starter's own disorder has relaxed, over
  ``growth_window`` of the time left): the linear starter's instability.
* Rear speed: the mean downstream speed of the rear ``rear_fraction`` of the
  particles (by downstream position) minus the centroid's (``centroid_speed``,
  the mean); > 0 when the rear is pushed forward (the study: more so for
  larger particles), < 0 when it is left behind.
* Heads' width and thickness over the mean radius a, and the linear fit of
  head width against particles per head (the study: linear), with R^2.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import find_peaks

from postprocess.analysis import Analysis, Param
from postprocess.fits import growth_rate, linear_fit
from postprocess.params import axis, check_positive
from postprocess.vortices import vortex_pair


def front_line(across, along, radius, bin_width):
    """Bin centres across the slope and the most advanced edge in each bin (NaN where empty)."""
    lo, hi = across.min(), across.max()
    nbins = max(int(np.ceil((hi - lo) / bin_width)), 1)
    index = np.minimum(((across - lo) / bin_width).astype(int), nbins - 1)
    front = np.full(nbins, -np.inf)
    np.maximum.at(front, index, along + radius)
    front[np.isinf(front)] = np.nan
    return lo + (np.arange(nbins) + 0.5) * bin_width, front


def running_mean(positions, values, width):
    """The mean of ``values`` (NaN-aware) over a window of ``width`` centred at each position."""
    good = np.isfinite(values)
    v = np.interp(positions, positions[good], values[good])
    spacing = positions[1] - positions[0] if len(positions) > 1 else width
    half = max(int(round(0.5 * width / spacing)), 1)
    padded = np.pad(v, half, mode="edge")
    kernel = np.ones(2 * half + 1) / (2 * half + 1)
    return np.convolve(padded, kernel, mode="valid")


def dominant_wavelength(positions, values):
    """Wavelength of the strongest Fourier mode of a uniformly sampled line."""
    good = np.isfinite(values)
    if good.sum() < 8:
        raise ValueError("the front line has fewer than 8 occupied bins: no wavelength")
    v = np.interp(positions, positions[good], values[good])
    v = (v - v.mean()) * np.hanning(len(v))
    power = np.abs(np.fft.rfft(v)) ** 2
    k = int(np.argmax(power[1:])) + 1
    if 1 <= k < len(power) - 1 and min(power[k - 1], power[k + 1]) > 0:
        a, b, c = np.log(power[k - 1]), np.log(power[k]), np.log(power[k + 1])
        denominator = a - 2 * b + c
        shift = 0.5 * (a - c) / denominator if denominator != 0 else 0.0
    else:
        shift = 0.0
    spacing = positions[1] - positions[0]
    return len(v) * spacing / (k + shift)


def find_heads(positions, front, prominence):
    """Heads of a front line: peaks of topographic prominence >= ``prominence``.

    A head spans from the lowest point of the line between it and the
    previous head (or the edge) to the lowest point before the next one; its
    thickness is its height above the higher of those two troughs.
    """
    good = np.isfinite(front)
    s = np.interp(positions, positions[good], front[good])
    peaks, _ = find_peaks(s, prominence=prominence)
    limits = np.r_[0, peaks, len(s) - 1]
    heads = []
    for k, p in enumerate(peaks):
        left = limits[k] + int(np.argmin(s[limits[k]:p + 1]))
        right = p + int(np.argmin(s[p:limits[k + 2] + 1]))
        base = max(s[left], s[right])
        heads.append({"position": float(positions[p]), "peak": float(s[p]),
                      "left": float(positions[left]), "right": float(positions[right]),
                      "width": float(positions[right] - positions[left]),
                      "thickness": float(s[p] - base), "base": float(base)})
    return heads


def velocity_field(across, along, v_across, v_along, grid):
    """Mean velocity per grid cell in the frame of the mean velocity, and its vorticity."""
    nx, ny = grid
    ex = np.linspace(across.min(), across.max() + 1e-12, nx + 1)
    ey = np.linspace(along.min(), along.max() + 1e-12, ny + 1)
    ix = np.clip(np.digitize(across, ex) - 1, 0, nx - 1)
    iy = np.clip(np.digitize(along, ey) - 1, 0, ny - 1)
    u0, w0 = v_across.mean(), v_along.mean()
    count = np.zeros((ny, nx))
    u = np.zeros((ny, nx))
    w = np.zeros((ny, nx))
    np.add.at(count, (iy, ix), 1)
    np.add.at(u, (iy, ix), v_across - u0)
    np.add.at(w, (iy, ix), v_along - w0)
    with np.errstate(invalid="ignore", divide="ignore"):
        u, w = u / count, w / count
    u[count == 0] = np.nan
    w[count == 0] = np.nan
    dx, dy = ex[1] - ex[0], ey[1] - ey[0]
    vorticity = np.gradient(w, dx, axis=1) - np.gradient(u, dy, axis=0)
    return {"x_edges": ex.tolist(), "y_edges": ey.tolist(), "count": count.tolist(),
            "u": u.tolist(), "v": w.tolist(), "vorticity": vorticity.tolist(),
            "frame_velocity": [float(u0), float(w0)]}


class Fronts(Analysis):
    """Front line, heads, wavelength and internal flow of each frame of a 2-D slope run.

    Results: the last frame's scalars, ``positions`` and ``front`` (its
    front line), ``heads`` (width, thickness, particles of each) and
    ``velocity_field`` (when the dump has velocities); ``series`` (per
    frame: timestep, front_mean, head_count, wavelength).
    """

    name = "fronts"
    summary = "front line, heads, wavelength, internal flow (study 000)"
    params = (
        axis("across_axis", "x", "the cross-slope axis"),
        axis("along_axis", "y", "the down-slope axis"),
        Param("downstream", -1, "flow direction along the along-axis (study 000: -1)", parse=int,
              choices=(-1, 1)),
        Param("bin_width", None, "strip width of the front line (default one mean diameter)"),
        Param("prominence", None, "least prominence of a head (default one mean diameter)"),
        Param("grid", (20, 20), "cells of the velocity field", parse=int, nargs=2, metavar=("NX", "NY")),
        Param("detrend", None, "width of a running mean subtracted from the front line before heads, "
                               "amplitude and wavelength are measured (default: the mean only); it "
                               "removes the band-wide bow of a linear starter"),
        Param("edge", 0.0, "share of the front line's bins left out at each end (a band's lagging ends)"),
        Param("growth_window", 0.5, "share of the run after the smallest amplitude over which the "
                                    "front amplitude's growth rate is fitted"),
        Param("rear_fraction", 0.1, "share of the particles, from the rear, whose speed is the rear speed"),
    )
    scalars = ("head_count", "wavelength", "front_mean", "front_amplitude", "growth_rate", "growth_r2",
               "circulation_left", "circulation_right", "rear_speed", "centroid_speed", "head_fit_slope",
               "head_fit_r2",
               "mean_radius")
    series_columns = ("timestep", "time", "front_mean", "front_amplitude", "head_count", "wavelength",
                      "circulation_left", "circulation_right", "rear_speed")
    has_plot = True

    def _check(self, values):
        if values["across_axis"] == values["along_axis"]:
            raise ValueError(f"across_axis and along_axis must be two different axes of x, y, z, "
                             f"got {values['across_axis']!r}, {values['along_axis']!r}")
        if len(values["grid"]) != 2 or min(values["grid"]) < 2:
            raise ValueError(f"grid must be two cell counts >= 2, got {values['grid']!r}")
        check_positive(values, "bin_width", "prominence", "detrend")
        if not 0 <= values["edge"] < 0.5:
            raise ValueError(f"edge must be in [0, 0.5), got {values['edge']}")
        for name in ("growth_window", "rear_fraction"):
            if not 0 < values[name] <= 1:
                raise ValueError(f"{name} must be in (0, 1], got {values[name]}")
        return values

    def report(self):
        r = self.results
        wavelength = f"{r['wavelength']:.6g}" if r["wavelength"] is not None else "none"
        return f"heads = {r['head_count']}, wavelength = {wavelength}"

    def plot(self, path, last_frame):
        from postprocess.plots import deposit_map

        deposit_map(last_frame, self.across_axis, self.along_axis, path)

    def why_undefined(self, name: str) -> str:
        r = self.results
        if name == "wavelength":
            return "the last frame's front line has too few strips for a spectrum"
        if name in ("circulation_left", "circulation_right", "rear_speed", "centroid_speed"):
            if "velocity_field" not in r:
                return f"the dump has no v{self.across_axis} and v{self.along_axis} columns"
            return "the velocity field has no cell on that side of the axis of motion"
        if name in ("growth_rate", "growth_r2"):
            return f"too few frames ({r['growth_fit']['points']}) for the amplitude's growth fit"
        if name in ("head_fit_slope", "head_fit_r2"):
            return f"the last frame has {r['head_count']} heads; a line needs 2"
        return super().why_undefined(name)

    def _prepare(self):
        self._frames = []

    def _single_frame(self, frame):
        across = frame[self.across_axis]
        along = self.downstream * frame[self.along_axis]
        radius = frame["radius"] if "radius" in frame else np.zeros(frame.natoms)
        a = float(radius.mean())
        diameter = 2 * a if a > 0 else 1.0
        positions, front = front_line(across, along, radius, self.bin_width or diameter)
        cut = int(self.edge * len(positions))
        if cut:
            positions, front = positions[cut:-cut], front[cut:-cut]
        mean_front = float(np.nanmean(front))
        reference = running_mean(positions, front, self.detrend) if self.detrend else np.full(len(front), mean_front)
        line = front - reference
        heads = find_heads(positions, line, self.prominence or diameter)
        # each particle's leading edge on the line's scale (above the mean or the running mean)
        edge_height = along + radius - np.interp(across, positions, reference)
        for head in heads:    # particles of the head: between its troughs, ahead of its base
            inside = (across >= head["left"]) & (across <= head["right"]) & (edge_height >= head["base"])
            head["particles"] = int(inside.sum())
            head["width_over_a"] = head["width"] / a if a > 0 else None
            head["thickness_over_a"] = head["thickness"] / a if a > 0 else None
        result = {"timestep": frame.timestep,
                  "time": frame.time if frame.time is not None else float(frame.timestep),
                  "front_mean": self.downstream * mean_front, "mean_radius": a,
                  "front_amplitude": float(np.sqrt(np.nanmean(line**2))),
                  "positions": positions.tolist(), "front": line.tolist(), "heads": heads,
                  "head_count": len(heads), "circulation_left": None, "circulation_right": None,
                  "vortex_left": None, "vortex_right": None, "rear_speed": None, "centroid_speed": None}
        try:
            result["wavelength"] = float(dominant_wavelength(positions, line))
        except ValueError:
            result["wavelength"] = None
        velocities = [f"v{self.across_axis}", f"v{self.along_axis}"]
        if all(v in frame for v in velocities):
            v_along = self.downstream * frame[velocities[1]]
            field = velocity_field(across, along, frame[velocities[0]], v_along, self.grid)
            result["velocity_field"] = field
            result.update(vortex_pair(field, float(across.mean())))
            rear = along <= np.quantile(along, self.rear_fraction)
            result["centroid_speed"] = float(v_along.mean())
            result["rear_speed"] = float(v_along[rear].mean() - v_along.mean())
        self._frames.append(result)

    def _conclude(self):
        last = dict(self._frames[-1])
        keys = self.series_columns
        last["series"] = [{k: f[k] for k in keys} for f in self._frames]
        growth = growth_rate([f["time"] for f in self._frames],
                             [f["front_amplitude"] for f in self._frames], self.growth_window)
        last.update(growth_rate=growth["rate"], growth_r2=growth["r2"], growth_fit=growth)
        fit = linear_fit([h["particles"] for h in last["heads"]], [h["width"] for h in last["heads"]])
        last.update(head_fit=fit, head_fit_slope=fit["slope"], head_fit_r2=fit["r2"])
        return last
