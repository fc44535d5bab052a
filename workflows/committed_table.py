"""A benchmark's table as a committed product: results/<study>/<name>.md, with what made it.

A benchmark in bench/ that measures a table quoted by decks/README.md writes
it here (``write_table``) as well as to stdout; ``make scorecard``
(workflows/readme_tables.py) then copies the file between the README's
markers, so the README's speed-against-error tables are never typed in.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
from pathlib import Path

import lammps_plugins
from postprocess.io.output import write_atomic


def provenance_line(command: str) -> str:
    """Where the numbers came from: the command, the commit and the machine, measured today."""
    return (f"(`{command}`; commit {lammps_plugins._git_revision()}, {_dt.date.today().isoformat()}, "
            f"{platform.machine()} with {os.cpu_count()} cores.)")


def write_table(path: Path, caption: str, table_lines: list[str], command: str) -> Path:
    """Write caption, the markdown table and the provenance line to ``path`` in one piece."""
    text = "\n".join([caption, "", *table_lines, "", provenance_line(command)]) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, text.encode())
    return path
