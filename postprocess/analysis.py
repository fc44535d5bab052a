"""Base class of the analyses: configure in __init__, then prepare / per-frame / conclude.

Modelled on MDAnalysis's ``AnalysisBase`` and freud's compute objects:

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
"""

from __future__ import annotations

from typing import Iterable


class NotComputedError(RuntimeError):
    """Results were read before ``run``."""


class FrameError(ValueError):
    """An analysis could not use a frame; the message names its timestep."""


class AtomSetWarning(UserWarning):
    """The frames an analysis compares hold different atoms (insertion, deletion, loss)."""


class Results(dict):
    """A mapping whose entries are also attributes: ``r["gini_small"] == r.gini_small``."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


class Analysis:
    name = "analysis"

    def __init__(self, **params):
        object.__setattr__(self, "_params", dict(params))
        object.__setattr__(self, "_results", None)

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
            raise ValueError(f"{type(self).__name__}: no frames to analyse"
                             + (f" ({empty} {'frame holds' if empty == 1 else 'frames hold'} no atoms)" if empty else ""))
        results = Results(self._conclude())
        results["empty_frames"] = empty
        object.__setattr__(self, "_results", results)
        return self

    # subclasses implement these
    def _prepare(self):
        pass

    def _single_frame(self, frame):
        raise NotImplementedError

    def _conclude(self) -> dict:
        raise NotImplementedError
