"""Dump-reading speed: postprocess.io.dump against MDAnalysis, np.loadtxt and OVITO.

Writes 32,000 atoms x 50 frames as text and binary with LAMMPS
(bench/in.dump_frames), then times a full pass over every frame with each
reader in the same run and prints MB/s and the ratio to our text reader.
OVITO is timed when ``import ovito`` works (``pip install ovito``).
``--baseline REV`` also times the text reader of git revision REV (its
``postprocess/`` extracted and its parser built in a temporary folder, run
in a subprocess), alternating with ours, so a change to the reader is
measured against its parent in the same run.

    python bench/bench_dump_reader.py [--repeats R] [--baseline REV]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from postprocess.io.dump import iter_frames  # noqa: E402
from workflows.engines.deck_runner import run_deck  # noqa: E402


def ours(path):
    total = 0.0
    for frame in iter_frames(path):
        total += frame["x"][0]
    return total


def loadtxt(path):
    total = 0.0
    with open(path) as fh:
        while fh.readline():
            for _ in range(2):
                fh.readline()
            natoms = int(fh.readline())
            for _ in range(5):
                fh.readline()
            block = [fh.readline() for _ in range(natoms)]
            table = np.loadtxt(block)
            total += table[np.argsort(table[:, 0])][0, 2]
    return total


def mdanalysis(path):
    import MDAnalysis as mda

    universe = mda.Universe(str(path), format="LAMMPSDUMP", lammps_coordinate_convention="unscaled")
    total = 0.0
    for ts in universe.trajectory:
        total += ts.positions[0, 0]
    return total


def ovito_reader(path):
    from ovito.io import import_file

    pipeline = import_file(str(path))
    total = 0.0
    for k in range(pipeline.source.num_frames):
        data = pipeline.compute(k)
        total += data.particles.positions[0, 0]
    return total


BASELINE_TIMER = """
import sys, time
sys.path.insert(0, sys.argv[1])
from postprocess.io.dump import iter_frames
start = time.perf_counter()
total = sum(frame["x"][0] for frame in iter_frames(sys.argv[2]))
print(time.perf_counter() - start)
"""


def build_baseline(rev: str, folder: Path) -> Path:
    """``postprocess/`` of git revision ``rev`` in ``folder``, with its native parser built."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "postprocess"], check=True,
                             capture_output=True).stdout
    folder.mkdir(parents=True, exist_ok=True)
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    native = folder / "postprocess" / "io" / "_native"
    subprocess.run(["g++", "-std=c++17", "-O3", "-fPIC", "-shared", "-pthread", "-o",
                    str(native / "libgafastparse.so"), str(native / "fastparse.cpp")], check=True)
    return folder


def baseline_time(folder: Path, path: Path) -> float:
    run = subprocess.run([sys.executable, "-c", BASELINE_TIMER, str(folder), str(path)], check=True,
                         capture_output=True, text=True)
    return float(run.stdout.split()[-1])


def ours_in_subprocess(path: Path) -> float:
    return baseline_time(ROOT, path)


def best_time(fn, path, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn(path)
        times.append(time.perf_counter() - start)
    return min(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--baseline", metavar="REV", help="also time the text reader of git revision REV")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        run_deck("bench/in.dump_frames", out, {})
        text, binary = out / "dump.txt", out / "dump.bin"
        cases = [("postprocess.io.dump text", ours, text), ("postprocess.io.dump binary", ours, binary),
                 ("np.loadtxt per frame", loadtxt, text), ("MDAnalysis LAMMPSDUMP", mdanalysis, text)]
        try:
            import ovito.io  # noqa: F401

            cases.append(("OVITO import_file", ovito_reader, text))
        except ImportError:
            print("OVITO: not installed (pip install ovito), not timed")
        rows = []
        for name, fn, path in cases:
            repeats = args.repeats if fn in (ours, ovito_reader) else 1
            rows.append((name, path.stat().st_size, best_time(fn, path, repeats)))
        if args.baseline:
            folder = build_baseline(args.baseline, out / "baseline")
            # the two in turn, each in a fresh process, best of the repeats
            pairs = [(ours_in_subprocess(text), baseline_time(folder, text)) for _ in range(args.repeats)]
            now, then = min(p[0] for p in pairs), min(p[1] for p in pairs)
            rows.append(("text, subprocess, this tree", text.stat().st_size, now))
            rows.append((f"text, subprocess, {args.baseline}", text.stat().st_size, then))
    ref = rows[0][2]
    print(f"\n32,000 atoms x 50 frames; text {rows[0][1] / 1e6:.0f} MB, binary {rows[1][1] / 1e6:.0f} MB")
    print(f"{'reader':<26} {'time [s]':>9} {'MB/s':>8} {'vs ours (text)':>15}")
    for name, size, t in rows:
        print(f"{name:<26} {t:>9.3f} {size / t / 1e6:>8.0f} {t / ref:>14.2f}x")
    if args.baseline:
        print(f"this tree / {args.baseline} (text, same run): {now / then:.3f} of its time")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
