"""A benchmark's table as a committed product: results/<study>/<name>.md, with what made it.

A benchmark in bench/ that measures a table quoted by a study page (docs/study_*.md) writes
it here (``write_table``) as well as to stdout; ``make scorecard``
(workflows/publish/readme_tables.py) then copies the file between the README's
markers, so the README's speed-against-error tables are never typed in.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
from pathlib import Path

import lammps_plugins
from postprocess.io.output import write_atomic


def provenance_line(command: str, run_commits: list[str] | None = None) -> str:
    """Where the numbers came from: the command, the commits of the runs (their run.json) and of the
    table, and the machine."""
    runs = f"runs at commit {', '.join(sorted(set(run_commits)))}; " if run_commits else ""
    return (f"(`{command}`; {runs}table written at commit {lammps_plugins._git_revision()}, "
            f"{_dt.date.today().isoformat()}, {platform.machine()} with {os.cpu_count()} cores.)")


def write_table(path: Path, caption: str, table_lines: list[str], command: str,
                run_commits: list[str] | None = None) -> Path:
    """Write caption, the markdown table and the provenance line to ``path`` in one piece."""
    text = "\n".join([caption, "", *table_lines, "", provenance_line(command, run_commits)]) + "\n"
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, text.encode())
    return path
