"""``postprocess`` command line: one subcommand per analysis, built from its declarations.

    postprocess info FILE... [--json OUT]
    postprocess ANALYSIS FILE... --json OUT [--csv OUT] [--plot OUT.png] [options]

The analyses and their options come from postprocess.registry: each
subcommand's options are its analysis's declared parameters (the defaults
live there only), ``--csv`` writes its series, ``--plot`` its figure where
it draws one. ``postprocess ANALYSIS --help`` lists them.

Several dump files are read in time order (by the TIMESTEP of their first
frame), whatever order they are given in; see postprocess.io.dump.Trajectory.

Exit codes: 0 success, 2 bad input or any other failure (one line on stderr
naming the file and the frame or line; never a traceback). Warnings (say,
frames compared over a changed atom set) are one line each on stderr.
Outputs are written under a temporary name and renamed, so a failed run
leaves none. The JSON holds no null and no NaN for a scalar: a scalar that
is undefined for the input (say, mu_global when nothing moved) is left out,
with a warning saying why (the Python API gives None there).
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

from tqdm import tqdm

from postprocess.analysis import Param
from postprocess.io import output
from postprocess.io.dump import DumpFormatError, Trajectory
from postprocess.io.dump_frame import printable
from postprocess.io.forcefile import ForceFileError
from postprocess.registry import ANALYSES


class UsageError(Exception):
    pass


class UndefinedScalarWarning(UserWarning):
    """A scalar the analysis cannot define for this input; it is left out of the JSON."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):    # one line, exit 2, as for any other bad input
        raise UsageError(f"{self.prog}: {message}")


class _Frames:
    """Frames of several dumps in time order, remembering where the current one came from."""

    def __init__(self, trajectory: Trajectory, progress=True):
        self.trajectory = trajectory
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


def _cli_type(param: Param):
    """argparse's type for a declared parameter: its parser, with errors in argparse's form."""
    def convert(text):
        try:
            return param.parse(text)
        except ValueError as exc:
            message = str(exc) if str(exc).startswith("must") else f"invalid value '{text}'"
            raise argparse.ArgumentTypeError(message) from None
    convert.__name__ = param.parse.__name__
    return convert


def _add_param(p, param: Param):
    if param.parse is None:    # a switch
        p.add_argument(param.option, dest=param.name, action="store_true", help=param.help)
        return
    shown = "" if param.required or param.default is None else \
        f" (default {' '.join(map(str, param.default)) if param.nargs else param.default})"
    p.add_argument(param.option, dest=param.name, type=_cli_type(param), nargs=param.nargs,
                   metavar=param.metavar, required=param.required,
                   default=None if param.required else param.default,
                   choices=[c for c in param.choices if c is not None] if param.choices else None,
                   help=param.help + shown)


def _parser():
    parser = _Parser(prog="postprocess", description="Analyses of LAMMPS dump and force files.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    info = sub.add_parser("info", help="frames, atoms, columns and time range of dumps")
    info.add_argument("files", nargs="+", type=Path)
    info.add_argument("--json", type=Path, help="the same as JSON")

    for name, cls in ANALYSES.items():
        if not cls.on_command_line:
            continue
        p = sub.add_parser(name, help=cls.summary, description=cls.summary)
        p.add_argument("files", nargs="+", type=Path, metavar="FILE")
        for param in cls.params + cls.input_params:
            _add_param(p, param)
        p.add_argument("--json", required=True, type=Path, help="results as JSON")
        if cls.csv_columns:
            p.add_argument("--csv", type=Path, help=f"series as CSV ({', '.join(cls.csv_columns)})")
        if cls.has_plot:
            p.add_argument("--plot", type=Path, help="figure as PNG")
    return parser


def _analyse(args):
    """Any analysis subcommand: build from the options, run on the files, write, print."""
    cls = ANALYSES[args.command]
    params = {p.name: getattr(args, p.name) for p in cls.params}
    options = {p.name: getattr(args, p.name) for p in cls.input_params}
    analysis = cls(**params)
    _check_output_folders(args)
    inputs = cls.open_inputs(args.files, options, params)
    frames = _Frames(inputs) if isinstance(inputs, Trajectory) else None
    if frames is None:
        analysis.run(inputs)
    else:
        _guarded(frames, lambda: analysis.run(frames))
    results = analysis.results
    undefined = analysis.undefined_scalars()
    for name, reason in undefined.items():    # JSON gets no null, no NaN: the reason instead
        warnings.warn(UndefinedScalarWarning(f"{args.command}: {name} is left out: {reason}"), stacklevel=2)
    results = {k: v for k, v in results.items() if k not in undefined}
    plot = (lambda path: analysis.plot(path, frames.last if frames else None)) if cls.has_plot else None
    _write(args, results, cls.csv_columns, analysis.csv_rows(), plot)
    print(analysis.report())


def _info(args):
    _check_output_folders(args)
    frames = _Frames(Trajectory(args.files), progress=False)
    count = empty = 0
    atoms, steps, times = [], [], []
    columns: list[str] = []
    text_columns: list[str] = []
    for frame in frames:
        count += 1
        empty += frame.natoms == 0
        atoms.append(frame.natoms)
        steps.append(frame.timestep)
        times.append(frame.time)
        if count == 1 or (frame.natoms and empty == count - 1):    # the first frame with atoms decides
            columns, text_columns = list(frame.columns), list(frame.text)
    timed = all(t is not None for t in times)
    summary = {
        "files": [str(p) for p in frames.paths],
        "frames": count,
        "empty_frames": empty,
        "atoms_min": min(atoms),
        "atoms_max": max(atoms),
        "columns": columns,
        "text_columns": text_columns,
        "coordinates": {a: frames.last.coordinate_source(a) for a in ("x", "y", "z")},
        "timestep_first": steps[0],
        "timestep_last": steps[-1],
        "time_first": times[0] if timed else None,
        "time_last": times[-1] if timed else None,
    }
    if args.json:
        output.write_json(args.json, summary)
    span = str(summary["atoms_min"]) if summary["atoms_min"] == summary["atoms_max"] \
        else f"{summary['atoms_min']}..{summary['atoms_max']}"
    print("files:     " + "\n           ".join(summary["files"]))
    print(f"frames:    {count}" + (f" ({empty} with no atoms)" if empty else ""))
    print(f"atoms:     {span}")
    print(f"columns:   {' '.join(columns)}")
    if text_columns:
        print(f"text:      {' '.join(text_columns)}")
    derived = [f"{a} from {c}" for a, c in summary["coordinates"].items() if c not in (None, a)]
    if derived:
        print(f"coords:    {', '.join(derived)}")
    print(f"timesteps: {steps[0]}..{steps[-1]}")
    if timed:
        print(f"time:      {times[0]:g}..{times[-1]:g}")


def _guarded(frames: _Frames, work):
    """Name the file (and, through the analysis, the frame) in errors raised while analysing."""
    try:
        work()
    except (KeyError, ValueError) as exc:
        if isinstance(exc, DumpFormatError):
            raise
        message = exc.args[0] if exc.args else str(exc)
        raise DumpFormatError(f"{frames.where}: {message}") from None


def _check_output_folders(args):
    """Before any file is read: every output's folder exists."""
    for name in ("json", "csv", "plot"):
        path = getattr(args, name, None)
        if path is not None and not path.parent.is_dir():
            raise DumpFormatError(f"{path}: its folder does not exist")


def _write(args, results, header, rows, plot):
    outputs = [(args.json, lambda p: output.write_json(p, results))]
    if getattr(args, "csv", None):
        outputs.append((args.csv, lambda p: output.write_csv(p, header, rows)))
    if getattr(args, "plot", None):
        outputs.append((args.plot, plot))
    for path, writer in outputs:    # their folders were checked before any input was read
        writer(path)


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    _say(f"postprocess: warning: {message}")


def main(argv=None) -> int:
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        warnings.showwarning = _one_line_warning
        return _main(argv)


def _say(text) -> None:
    """One printable line on stderr, whatever the message holds."""
    print(printable(" ".join(str(text).split()), limit=10_000), file=sys.stderr)


def _main(argv) -> int:
    try:
        args = _parser().parse_args(argv)
        (_info if args.command == "info" else _analyse)(args)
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
