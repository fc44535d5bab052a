"""A finished text dump compressed to zstd: the last step of decks/drum.in.

    python -m postprocess.io.compress_dump SRC DST.zst

A checkpointed deck writes its dump as text, which a resumed run can cut back
to the checkpoint and append to (workflows/engines/checkpoint.py); a zstd
stream that LAMMPS pipes through ``zstd`` cannot be, since the frame ends
only when the pipe closes. Once the run is whole, SRC becomes DST, one zstd
frame of the same bytes, written under a temporary name and renamed, and
SRC is removed. Run again after a stop between the two, it finds SRC gone
and DST in place, and does nothing.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import zstandard

LEVEL = 3    # the zstd tool's default
CHUNK = 1 << 22


def compress_dump(src: Path, dst: Path) -> str:
    if not src.is_file():
        if dst.is_file():
            return f"{dst}: already compressed"
        raise FileNotFoundError(f"compress_dump: neither {src} nor {dst} exists")
    tmp = dst.with_name(f".{dst.name}.tmp")
    with open(src, "rb") as fin, open(tmp, "wb") as fout:
        with zstandard.ZstdCompressor(level=LEVEL).stream_writer(fout, size=src.stat().st_size,
                                                                   closefd=False) as writer:
            while chunk := fin.read(CHUNK):
                writer.write(chunk)
        fout.flush()
        os.fsync(fout.fileno())
    os.replace(tmp, dst)
    src.unlink()
    return f"{src} -> {dst}"


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: python -m postprocess.io.compress_dump SRC DST.zst", file=sys.stderr)
        return 2
    try:
        print(compress_dump(Path(argv[0]), Path(argv[1])))
    except OSError as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
