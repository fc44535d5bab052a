"""``postprocess`` command line: one subcommand per analysis, shared output options.

    postprocess info FILE... [--json OUT]
    postprocess runout DUMP... --json OUT [--csv OUT] [--plot OUT.png] [options]
    postprocess impact FORCEFILE... --normal NX NY NZ --json OUT [--columns A,B,C] [--dt DT]
    postprocess impact DUMP... --dump --columns A,B,C --normal NX NY NZ --json OUT [--dt DT]
    postprocess segregation DUMP... --json OUT [--csv OUT] [--plot OUT.png] [options]
    postprocess packing DUMP... --json OUT [--csv OUT] [options]
    postprocess fronts DUMP... --json OUT [--csv OUT] [--plot OUT.png] [options]
    postprocess avalanches DUMP... --json OUT [--csv OUT] [--omega W --centre CX CY --drum-radius R]

Several dump files are read in time order (by the TIMESTEP of their first
frame), whatever order they are given in; see postprocess.dump.Trajectory.

Exit codes: 0 success, 2 bad input or any other failure (one line on stderr
naming the file and the frame or line; never a traceback). Warnings (say,
frames compared over a changed atom set) are one line each on stderr.
Outputs are written under a temporary name and renamed, so a failed run
leaves none.
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from pathlib import Path

from tqdm import tqdm

from postprocess import output
from postprocess.dump import DumpFormatError, Trajectory
from postprocess.forcefile import ForceFileError, read_force_file


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):    # one line, exit 2, as for any other bad input
        raise UsageError(f"{self.prog}: {message}")


class _Frames:
    """Frames of several dumps in time order, remembering where the current one came from."""

    def __init__(self, paths, progress=True):
        self.trajectory = Trajectory(paths)
        self.paths = self.trajectory.paths
        self.progress = progress
        self.last = None
        self.reading = False

    @property
    def where(self) -> str:
        """The file being read, or (after the last frame) the files read."""
        if self.reading and self.trajectory.current is not None:
            return str(self.trajectory.current)
        return str(self.paths[0]) if len(self.paths) == 1 else \
            f"{self.paths[0]} .. {self.paths[-1]} ({len(self.paths)} files)"

    def __iter__(self):
        bar = tqdm(desc="frames", unit="frame", disable=not (self.progress and sys.stderr.isatty()))
        self.reading = True
        for frame in self.trajectory:
            self.last = frame
            bar.update()
            yield frame
        self.reading = False
        bar.close()


def _body_gap(text):
    """--body-gap: a number >= 0, or 'none' (every particle counts)."""
    if text.lower() == "none":
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not value >= 0:
        raise argparse.ArgumentTypeError(f"must be a number >= 0 or 'none', got '{text}'")
    return value


def _add_body_gap(p):
    p.add_argument("--body-gap", type=_body_gap, default=0.5,
                   help="the deposit's main body links particles whose surface gap is at most this "
                        "times the smaller diameter; 'none' keeps every particle (default 0.5)")


def _add_outputs(p, csv=True, plot=True):
    p.add_argument("--json", required=True, type=Path, help="results as JSON")
    if csv:
        p.add_argument("--csv", type=Path, help="series as CSV")
    if plot:
        p.add_argument("--plot", type=Path, help="figure as PNG")


def _parser():
    parser = _Parser(prog="postprocess", description="Analyses of LAMMPS dump and force files.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    info = sub.add_parser("info", help="frames, atoms, columns and time range of dumps")
    info.add_argument("files", nargs="+", type=Path)
    info.add_argument("--json", type=Path, help="the same as JSON")

    runout = sub.add_parser("runout", help="centre-of-mass runout, mu = H_cm/L_cm, front, stop time")
    runout.add_argument("files", nargs="+", type=Path)
    runout.add_argument("--flow-axis", default="x", choices=["x", "y", "z"])
    runout.add_argument("--vertical-axis", default=None, choices=["x", "y", "z"])
    runout.add_argument("--g", type=float, default=9.81)
    runout.add_argument("--base-level", type=float, default=0.0)
    runout.add_argument("--dt", type=float, default=1.0, help="time per timestep (frames without time)")
    runout.add_argument("--density", type=float, default=1.0)
    runout.add_argument("--stop-ratio", type=float, default=1e-4)
    runout.add_argument("--frames", type=int, nargs=2, default=[0, -1], metavar=("FIRST", "LAST"),
                        help="frame indices compared for H_cm and L_cm (default 0 -1)")
    _add_body_gap(runout)
    _add_outputs(runout)

    impact = sub.add_parser("impact", help="normal and shear impact force (study 001, eq. 4)")
    impact.add_argument("files", nargs="+", type=Path, metavar="FORCEFILE")
    impact.add_argument("--normal", nargs=3, type=float, required=True, metavar=("NX", "NY", "NZ"))
    impact.add_argument("--columns", default=None, help="three force columns, comma-separated")
    impact.add_argument("--dt", type=float, default=None, help="time per TimeStep")
    impact.add_argument("--dump", action="store_true",
                        help="the files are dumps: sum the per-atom --columns in each frame")
    _add_outputs(impact)

    seg = sub.add_parser("segregation", help="Lorenz curves and Gini coefficients (study 003)")
    seg.add_argument("files", nargs="+", type=Path)
    seg.add_argument("--normal-axis", default=None, choices=["x", "y", "z"])
    seg.add_argument("--layer", type=float, default=None, help="layer thickness (default d_s/4)")
    seg.add_argument("--threshold", type=float, default=None, help="radius splitting small/large")
    _add_outputs(seg)
    pack = sub.add_parser("packing", help="radical Voronoi compactness, basal layer h_layer (study 003)")
    pack.add_argument("files", nargs="+", type=Path)
    pack.add_argument("--flow-axis", default="x", choices=["x", "y", "z"])
    pack.add_argument("--normal-axis", default=None, choices=["x", "y", "z"])
    pack.add_argument("--threshold", type=float, default=None, help="radius splitting small/large")
    pack.add_argument("--basal-compactness", default="0.78",
                      help="C of eq. 4.1: a number or 'measured' (default 0.78, the study's)")
    _add_body_gap(pack)
    _add_outputs(pack, plot=False)

    fronts = sub.add_parser("fronts", help="front line, heads, wavelength, internal flow (study 000)")
    fronts.add_argument("files", nargs="+", type=Path)
    fronts.add_argument("--across-axis", default="x", choices=["x", "y", "z"])
    fronts.add_argument("--along-axis", default="y", choices=["x", "y", "z"])
    fronts.add_argument("--downstream", type=int, default=-1, choices=[-1, 1],
                        help="flow direction along the along-axis (study 000: -1)")
    fronts.add_argument("--bin-width", type=float, default=None)
    fronts.add_argument("--prominence", type=float, default=None)
    fronts.add_argument("--grid", type=int, nargs=2, default=[20, 20], metavar=("NX", "NY"))
    _add_outputs(fronts)

    aval = sub.add_parser("avalanches", help="drum avalanches, surface angle, repose (study 002)")
    aval.add_argument("files", nargs="+", type=Path)
    aval.add_argument("--centre", type=float, nargs=2, default=[0.0, 0.0], metavar=("CX", "CY"))
    aval.add_argument("--omega", type=float, default=0.0, help="drum angular velocity [rad/s]")
    aval.add_argument("--drum-radius", type=float, default=None)
    aval.add_argument("--vthresh", type=float, default=0.05)
    _add_outputs(aval, plot=False)
    return parser


def _avalanches(args):
    from postprocess.avalanches import Avalanches

    analysis = Avalanches(centre=args.centre, omega=args.omega, drum_radius=args.drum_radius,
                          vthresh=args.vthresh)
    frames = _Frames(args.files)
    _guarded(frames, lambda: analysis.run(frames))
    r = analysis.results
    keys = ["timestep", "mobile", "n_over_nmax", "com_height", "speed", "density", "surface_angle"]
    _write(args, r, keys, [[f[k] for k in keys] for f in r["frames"]], None)
    if r.get("angle_of_repose") is not None:
        print(f"angle_of_repose = {r['angle_of_repose']:.4g}, "
              f"angle_of_marginal_stability = {r['angle_of_marginal_stability']:.4g}")
    print(f"frames = {len(r['frames'])}, n_max = {r['n_max']}")


def _fronts(args):
    from postprocess.fronts import Fronts
    from postprocess.plots import deposit_map

    analysis = Fronts(across_axis=args.across_axis, along_axis=args.along_axis,
                      downstream=args.downstream, bin_width=args.bin_width,
                      prominence=args.prominence, grid=args.grid)
    frames = _Frames(args.files)
    _guarded(frames, lambda: analysis.run(frames))
    r = analysis.results
    _write(args, r, ["timestep", "front_mean", "head_count", "wavelength"],
           [(f["timestep"], f["front_mean"], f["head_count"], f["wavelength"]) for f in r["series"]],
           lambda path: deposit_map(frames.last, args.across_axis, args.along_axis, path))
    wavelength = f"{r['wavelength']:.6g}" if r["wavelength"] is not None else "none"
    print(f"heads = {r['head_count']}, wavelength = {wavelength}")


def _packing(args):
    from postprocess.packing import Packing

    c = args.basal_compactness
    if c != "measured":
        try:
            c = float(c)
        except ValueError:
            raise UsageError(f"postprocess packing: --basal-compactness must be a number or "
                             f"'measured', got '{c}'") from None
    analysis = Packing(flow_axis=args.flow_axis, normal_axis=args.normal_axis,
                       threshold=args.threshold, basal_compactness=c, body_gap=args.body_gap)
    frames = _Frames(args.files)
    _guarded(frames, lambda: analysis.run(frames))
    r = analysis.results
    _write(args, r, ["timestep", "mean_compactness", "h_layer", "basal_omega"],
           [(f["timestep"], f["mean_compactness"], f["h_layer"], f["basal_omega"]) for f in r["series"]],
           None)
    print(f"mean_compactness = {r['mean_compactness']:.6g}"
          + (f", h_layer = {r['h_layer']:.6g}" if r.get("h_layer") is not None else ""))


def _info(args):
    frames = _Frames(args.files, progress=False)
    count = empty = 0
    atoms, steps, times = [], [], []
    columns: list[str] = []
    for frame in frames:
        count += 1
        empty += frame.natoms == 0
        atoms.append(frame.natoms)
        steps.append(frame.timestep)
        times.append(frame.time)
        columns = columns or list(frame.columns)
    timed = all(t is not None for t in times)
    summary = {
        "files": [str(p) for p in frames.paths],
        "frames": count,
        "empty_frames": empty,
        "atoms_min": min(atoms),
        "atoms_max": max(atoms),
        "columns": columns,
        "coordinates": {a: frames.last.coordinate_source(a) for a in ("x", "y", "z")},
        "timestep_first": steps[0],
        "timestep_last": steps[-1],
        "time_first": times[0] if timed else None,
        "time_last": times[-1] if timed else None,
    }
    if args.json:
        if not args.json.parent.is_dir():
            raise DumpFormatError(f"{args.json}: its folder does not exist")
        output.write_json(args.json, summary)
    span = str(summary["atoms_min"]) if summary["atoms_min"] == summary["atoms_max"] \
        else f"{summary['atoms_min']}..{summary['atoms_max']}"
    print("files:     " + "\n           ".join(summary["files"]))
    print(f"frames:    {count}" + (f" ({empty} with no atoms)" if empty else ""))
    print(f"atoms:     {span}")
    print(f"columns:   {' '.join(columns)}")
    derived = [f"{a} from {c}" for a, c in summary["coordinates"].items() if c not in (None, a)]
    if derived:
        print(f"coords:    {', '.join(derived)}")
    print(f"timesteps: {steps[0]}..{steps[-1]}")
    if timed:
        print(f"time:      {times[0]:g}..{times[-1]:g}")


def _runout(args):
    from postprocess.plots import deposit_map
    from postprocess.runout import Runout

    analysis = Runout(flow_axis=args.flow_axis, vertical_axis=args.vertical_axis, g=args.g,
                      base_level=args.base_level, dt=args.dt, density=args.density,
                      stop_ratio=args.stop_ratio, frames=args.frames, body_gap=args.body_gap)
    frames = _Frames(args.files)
    _guarded(frames, lambda: analysis.run(frames))
    r = analysis.results
    _write(args, r, ["time", "front", "ek_over_ep_initial"],
           zip(r["time"], r["front_series"], r["ek_over_ep_initial"]),
           lambda path: deposit_map(frames.last, args.flow_axis, r["vertical_axis"], path))
    print(f"mu_global = {r['mu_global']:.6g} (H_cm = {r['H_cm']:.6g}, L_cm = {r['L_cm']:.6g})")
    if r["mu_body"] is not None:
        print(f"mu_body = {r['mu_body']:.6g} ({r['body_count']} in the main body, "
              f"{r['runaway_count']} rolled away)")


def _impact(args):
    from postprocess.impact import Impact
    from postprocess.plots import force_time

    columns = [c.strip() for c in args.columns.split(",")] if args.columns else None
    analysis = Impact(normal=args.normal, columns=columns, dt=args.dt)
    if args.dump:
        from postprocess.forcefile import force_table_from_dump

        if not columns:
            raise UsageError("postprocess impact: --dump needs --columns naming three per-atom columns")
        analysis.run([force_table_from_dump(args.files, columns)])
    else:
        analysis.run(read_force_file(p) for p in args.files)
    r = analysis.results
    rows = [(name, t, fn, fs) for name, o in r["obstacles"].items()
            for t, fn, fs in zip(o["time"], o["normal"], o["shear"])]
    _write(args, r, ["obstacle", "time", "normal", "shear"], rows,
           lambda path: force_time(r["obstacles"], path))
    for name, o in r["obstacles"].items():
        print(f"{name}: peak_normal = {o['peak_normal']:.6g} at t = {o['time_of_peak']:.6g}, "
              f"peak_shear = {o['peak_shear']:.6g}, impulse_normal = {o['impulse_normal']:.6g}")


def _segregation(args):
    from postprocess.plots import lorenz_curves
    from postprocess.segregation import Segregation

    analysis = Segregation(normal_axis=args.normal_axis, layer=args.layer, threshold=args.threshold)
    frames = _Frames(args.files)
    _guarded(frames, lambda: analysis.run(frames))
    r = analysis.results
    _write(args, r, ["depth_fraction", "lorenz_small", "lorenz_large"],
           zip(r["depth_fraction"], r["lorenz_small"], r["lorenz_large"]),
           lambda path: lorenz_curves(r, path))
    print(f"gini_small = {r['gini_small']:.6g}, gini_large = {r['gini_large']:.6g}")


def _guarded(frames: _Frames, work):
    """Name the file (and, through the analysis, the frame) in errors raised while analysing."""
    try:
        work()
    except (KeyError, ValueError) as exc:
        if isinstance(exc, DumpFormatError):
            raise
        message = exc.args[0] if exc.args else str(exc)
        raise DumpFormatError(f"{frames.where}: {message}") from None


def _write(args, results, header, rows, plot):
    outputs = [(args.json, lambda p: output.write_json(p, results))]
    if getattr(args, "csv", None):
        outputs.append((args.csv, lambda p: output.write_csv(p, header, rows)))
    if getattr(args, "plot", None):
        outputs.append((args.plot, plot))
    for path, _ in outputs:
        if not path.parent.is_dir():
            raise DumpFormatError(f"{path}: its folder does not exist")
    for path, writer in outputs:
        writer(path)


COMMANDS = {"info": _info, "runout": _runout, "impact": _impact, "segregation": _segregation,
            "packing": _packing, "fronts": _fronts, "avalanches": _avalanches}


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    _say(f"postprocess: warning: {message}")


def main(argv=None) -> int:
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        warnings.showwarning = _one_line_warning
        return _main(argv)


def _say(text) -> None:
    """One line on stderr, whatever the message holds."""
    print(" ".join(str(text).split()), file=sys.stderr)


def _main(argv) -> int:
    try:
        args = _parser().parse_args(argv)
        COMMANDS[args.command](args)
    except UsageError as exc:
        _say(exc)
        return 2
    except (DumpFormatError, ForceFileError) as exc:
        _say(f"postprocess: {exc}")
        return 2
    except (ValueError, KeyError, OSError) as exc:
        message = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        _say(f"postprocess: {message}")
        return 2
    except KeyboardInterrupt:
        _say("postprocess: interrupted")
        return 130
    except Exception as exc:    # a defect of ours: still one line, never a traceback
        _say(f"postprocess: internal error ({type(exc).__name__}: {exc}); please report it "
             f"with the input that caused it")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
