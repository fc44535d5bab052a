"""The project's one way to write a file: under a temporary name, then renamed.

A failure (bad input, a full disk, a killed process) never leaves a
half-written file under the final name. Used by the CLI's outputs, the
decks' run records (workflows/engines/runinfo.py) and the sweeps' products and index.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from pathlib import Path


def _clean(value):
    """JSON has no inf/nan: write them as null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def write_atomic(path: str | Path, data: bytes) -> None:
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def write_json(path, results: dict, sort_keys: bool = False) -> None:
    """JSON with inf and NaN written as null (JSON has neither)."""
    write_atomic(path, (json.dumps(_clean(results), indent=2, sort_keys=sort_keys) + "\n").encode())


def write_csv(path, header: list[str], rows) -> None:
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(header)
    writer.writerows(rows)
    write_atomic(path, buffer.getvalue().encode())


def save_figure(fig, path) -> None:
    path = Path(path)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120, bbox_inches="tight")
    write_atomic(path, buffer.getvalue())
