"""The one list of analyses: the command line and the sweep specs are built from it."""

from __future__ import annotations

from postprocess.analysis import Analysis
from postprocess.avalanches import Avalanches
from postprocess.deck_result import DeckResult
from postprocess.fronts import Fronts
from postprocess.headtail import HeadTail
from postprocess.impact import Impact
from postprocess.packing import Packing
from postprocess.runout import Runout
from postprocess.segregation import Segregation
from postprocess.spread import Spread

ANALYSES: dict[str, type[Analysis]] = {cls.name: cls for cls in
                                       (Runout, Impact, Segregation, Packing, Spread, Fronts, HeadTail,
                                        Avalanches, DeckResult)}


def analysis_class(name: str) -> type[Analysis]:
    try:
        return ANALYSES[name]
    except KeyError:
        raise ValueError(f"unknown analysis '{name}' (use {', '.join(ANALYSES)})") from None
