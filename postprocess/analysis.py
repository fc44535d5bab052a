"""Base class of the analyses: declare once, configure in __init__, then prepare / per-frame / conclude.

Modelled on MDAnalysis's ``AnalysisBase`` and freud's compute objects:

* each analysis declares its parameters once, as :class:`Param` entries
  (name, default, type, choices, help); the constructor, the ``postprocess``
  subcommand and the sweep specs' checks are all built from them;
* parameters are checked in ``__init__`` (``ValueError`` naming the allowed
  values) and read-only afterwards;
* ``run(frames)`` feeds frames one at a time and returns ``self``;
* ``results`` raises :class:`NotComputedError` before ``run``;
* ``repr`` shows the parameters so the object can be rebuilt from it;
* frames with no atoms (a pour's first frame, before any insertion) are
  skipped and counted in ``results["empty_frames"]``; frame indices such as
  runout's ``frames`` count the frames that hold atoms;
* a ``KeyError`` or ``ValueError`` raised on a frame becomes a
  :class:`FrameError` naming the frame's timestep.

The shape of every analysis's results:

* its scalars (those named in ``scalars``) at the top level: for analyses
  of single frames, those of the last analysed frame;
* ``series``: one dict per analysed frame, in time order, with the columns
  named in ``series_columns`` (the CSV output);
* ``empty_frames``: how many frames held no atoms;
* fields of its own, documented on the class (curves, fields, per-obstacle
  tables).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, ClassVar, Iterable

REQUIRED = object()    # a Param default: the caller must give a value


class NotComputedError(RuntimeError):
    """Results were read before ``run``."""


class FrameError(ValueError):
    """An analysis could not use a frame; the message names its timestep."""


class AtomSetWarning(UserWarning):
    """The frames an analysis compares hold different atoms (insertion, deletion, loss)."""


@dataclass(frozen=True)
class Param:
    """One parameter of an analysis: its one declaration.

    ``parse`` turns command-line text into a value (default ``float``);
    ``nargs`` > 1 makes the value a tuple; ``choices`` are checked for any
    caller; ``flag`` overrides the option name (default ``--name-with-dashes``).
    """

    name: str
    default: Any
    help: str
    parse: Callable[[str], Any] | None = float
    choices: tuple | None = None
    nargs: int | None = None
    metavar: Any = None
    flag: str | None = None

    @property
    def option(self) -> str:
        return self.flag or "--" + self.name.replace("_", "-")

    @property
    def required(self) -> bool:
        return self.default is REQUIRED


class Results(dict):
    """A mapping whose entries are also attributes: ``r["gini_small"] == r.gini_small``."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


class Analysis:
    name: ClassVar[str] = "analysis"
    summary: ClassVar[str] = ""             # one line: the subcommand's help
    params: ClassVar[tuple[Param, ...]] = ()
    scalars: ClassVar[tuple[str, ...]] = ()  # top-level numbers a sweep may index
    series_columns: ClassVar[tuple[str, ...]] = ()
    csv_columns: ClassVar[tuple[str, ...] | None] = None   # default: series_columns
    has_plot: ClassVar[bool] = False
    input_params: ClassVar[tuple[Param, ...]] = ()   # options of how files are read, not of the analysis
    on_command_line: ClassVar[bool] = True
    default_files: ClassVar[str] = "dump*"           # a sweep's files when its spec names none

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        if cls.__dict__.get("csv_columns") is None:
            cls.csv_columns = cls.series_columns

    def __init__(self, *args, **kwargs):
        names = [p.name for p in self.params]
        if len(args) > len(names):
            raise TypeError(f"{type(self).__name__} takes at most {len(names)} parameters, got {len(args)}")
        given = dict(zip(names, args))
        for key, value in kwargs.items():
            if key in given:
                raise TypeError(f"{type(self).__name__}: parameter '{key}' given twice")
            given[key] = value
        unknown = sorted(set(given) - set(names))
        if unknown:
            raise TypeError(f"{type(self).__name__}: unknown parameter '{unknown[0]}'; "
                            f"parameters are {', '.join(names)}")
        values = {}
        for p in self.params:
            value = given.get(p.name, p.default)
            if value is REQUIRED:
                raise TypeError(f"{type(self).__name__}: parameter '{p.name}' is required")
            if p.choices is not None and value not in p.choices:
                raise ValueError(f"{p.name} must be one of {', '.join(map(str, p.choices))}, got {value!r}")
            values[p.name] = tuple(value) if p.nargs and value is not None else value
        values = self._check(values)
        object.__setattr__(self, "_params", values)
        object.__setattr__(self, "_results", None)

    def _check(self, values: dict) -> dict:
        """Checks across parameters; returns the values, normalised where needed."""
        return values

    def __setattr__(self, name, value):
        if name in self._params:
            raise AttributeError(f"{type(self).__name__}.{name} is read-only; make a new analysis")
        object.__setattr__(self, name, value)

    def __getattr__(self, name):
        params = object.__getattribute__(self, "_params")
        if name in params:
            return params[name]
        raise AttributeError(name)

    def __repr__(self):
        args = ", ".join(f"{k}={v!r}" for k, v in self._params.items())
        return f"{type(self).__name__}({args})"

    @property
    def results(self) -> Results:
        if self._results is None:
            raise NotComputedError(f"{type(self).__name__}: call run() before reading results")
        return self._results

    def run(self, frames: Iterable):
        self._prepare()
        count = empty = 0
        for frame in frames:
            if getattr(frame, "natoms", None) == 0:
                empty += 1
                continue
            try:
                self._single_frame(frame)
            except (KeyError, ValueError) as exc:
                step = getattr(frame, "timestep", None)
                if step is None or isinstance(exc, FrameError):    # a force table names its file
                    raise
                message = exc.args[0] if exc.args else type(exc).__name__
                raise FrameError(f"frame at step {step}: {message}") from None
            count += 1
        if count == 0:
            held = f" ({empty} {'frame holds' if empty == 1 else 'frames hold'} no atoms)" if empty else ""
            raise ValueError(f"{type(self).__name__}: no frames to analyse{held}")
        results = Results(self._conclude())
        results["empty_frames"] = empty
        object.__setattr__(self, "_results", results)
        return self

    @classmethod
    def open_inputs(cls, paths, options: dict, params: dict):
        """The frames of ``paths``: dumps read in time order (postprocess.io.dump.Trajectory),
        or in the order given with ``options["given_order"]``."""
        from postprocess.io.dump import Trajectory

        return Trajectory(paths, sort=not options.get("given_order", False))

    # what the command line prints and draws; results are read, never changed
    def report(self) -> str:
        """The lines the command line prints after a run."""
        return ", ".join(f"{k} = {_number(self.results.get(k))}" for k in self.scalars[:2])

    def why_undefined(self, name: str) -> str:
        """Why scalar ``name`` is None or not finite for this input (the CLI leaves it out of its JSON)."""
        return "undefined for this input"

    def undefined_scalars(self) -> dict[str, str]:
        """The scalars that are None, NaN or infinite, each with the reason."""
        bad = {}
        for name in self.scalars or ():    # None: an open set (DeckResult), taken as written
            value = self.results.get(name)
            if value is None or (isinstance(value, float) and not math.isfinite(value)):
                bad[name] = self.why_undefined(name)
        return bad

    def csv_rows(self):
        """The rows of the CSV output: by default the series."""
        return [[row.get(c) for c in self.csv_columns] for row in self.results["series"]]

    def plot(self, path, last_frame) -> None:
        raise NotImplementedError(f"{type(self).__name__} draws no figure")

    # subclasses implement these
    def _prepare(self):
        pass

    def _single_frame(self, frame):
        raise NotImplementedError

    def _conclude(self) -> dict:
        raise NotImplementedError


def _number(value) -> str:
    return "none" if value is None else f"{value:.6g}" if isinstance(value, float) else str(value)
