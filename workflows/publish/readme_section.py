"""Rewrite one generated section of a Markdown file in place, between its two marker lines.

The study reports (workflows/reports/fronts_report.py, workflows/reports/drum_report.py) own a
study page each (docs/study_000.md, docs/study_002.md); the text between ``begin`` and ``end`` is
replaced, or the section is appended when the markers are not there yet.
"""

from __future__ import annotations

from pathlib import Path


def replace_section(path: Path, text: str, begin: str, end: str) -> None:
    """``text`` must start with ``begin`` and end with ``end``."""
    if not (text.startswith(begin) and text.endswith(end)):
        raise ValueError("a generated section must start and end with its markers")
    body = path.read_text()
    if begin in body and end in body:
        body = body[:body.index(begin)] + text + body[body.index(end) + len(end):]
    else:
        body = body.rstrip("\n") + "\n\n" + text + "\n"
    path.write_text(body)
