"""The scalars a validation deck writes itself (``result.json``, decks/include/result_json.in).

An analysis like the others so that sweep specs name it the same way
(``name = "result"``); its "frames" are the JSON objects of the files given.
Which scalars exist is the deck's to say, so ``scalars`` is open (None).
"""

from __future__ import annotations

import json
from pathlib import Path

from postprocess.analysis import Analysis


class DeckResult(Analysis):
    """The members of a deck's ``result.json``; later files overwrite earlier ones' members."""

    name = "result"
    summary = "the scalars a validation deck wrote to result.json"
    scalars = None    # any member of the file
    on_command_line = False
    default_files = "result.json"

    @classmethod
    def open_inputs(cls, paths, options, params):
        tables = []
        for path in paths:
            try:
                tables.append(json.loads(Path(path).read_text()))
            except json.JSONDecodeError as exc:
                raise ValueError(f"{path}: not JSON ({exc})") from None
        return tables

    def _prepare(self):
        self._members = {}

    def _single_frame(self, members):
        if not isinstance(members, dict):
            raise ValueError("result.json must hold one JSON object")
        self._members.update(members)

    def _conclude(self):
        return {**self._members, "series": []}
