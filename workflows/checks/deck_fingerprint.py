"""Fingerprints of every scene deck's outputs at the tiny preset, for refactors that must not move physics.

    python -m workflows.checks.deck_fingerprint OUT.json [--work DIR] [--var NAME=VALUE ...]
    python -m workflows.checks.deck_fingerprint --compare BEFORE.json AFTER.json [--record WHY]

Each deck runs serially at ``preset tiny`` with fixed variables; every output
file except the run records (``log.lammps``, ``run.json``: wall times,
revisions) and images is hashed (SHA-256; a zstd file's content, decompressed). Two fingerprints are equal when a
change leaves force files, dumps and result.json bit for bit the same.
``--var`` adds a variable to every deck's, e.g. ``--var accel=off`` for the
stock styles instead of their /opt twins (decks/include/accel.in).

A fingerprint also records the git blob of every input file it ran
(``_inputs``: decks, plugins, analyses; workflows.sweeps.provenance). When
two are equal, ``--record WHY`` adds each input that changed between them to
results/equivalent_inputs.json (before and after blob, the reason, the
fingerprints' files): the scorecard then does not call a product stale for
that change alone (workflows.sweeps.provenance.changed_inputs).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
from pathlib import Path

from postprocess.io.output import write_json
from workflows.engines.deck_runner import run_deck

# (name, deck, variables): each scene deck and validation deck at tiny
DECKS = [
    ("chute", "decks/chute.in", {"t_flow": 0.3}),
    ("chute_dam", "decks/chute.in", {"dam": 1, "t_flow": 0.3}),
    ("channel", "decks/channel.in", {"angle": 50, "cs": "cs4"}),
    ("psm", "decks/psm.in", {"t_flow": 0.3}),
    ("bidisperse", "decks/bidisperse.in", {"ratio": 3, "vs": 0.6}),
    ("fronts", "decks/fronts.in", {}),
    ("collision", "decks/validation/collision.in", {"e": 0.7}),
    ("heap", "decks/validation/heap.in", {}),
    ("hooke_history", "decks/validation/hooke_history.in", {}),
    ("incline", "decks/validation/incline.in", {"theta": 30.0}),
    ("plate_heap", "decks/validation/plate_heap.in", {}),
    ("rp_pair", "decks/validation/rp_pair.in", {}),
    ("drum_polygon", "decks/drum.in", {"model": "polygon"}),
    ("drum_clump", "decks/drum.in", {"model": "clump"}),
]
SKIPPED = {"log.lammps", "run.json"}
EQUIVALENCES = Path(__file__).resolve().parents[2] / "results" / "equivalent_inputs.json"


def _content(path: Path) -> bytes:
    """A file's bytes; a zstd file's decompressed (the same dump may be compressed by another writer)."""
    if path.suffix == ".zst":
        import zstandard

        with open(path, "rb") as fh:
            return zstandard.ZstdDecompressor().stream_reader(fh, read_across_frames=True).read()
    return path.read_bytes()


def fingerprint(work: Path, extra: dict | None = None) -> dict:
    prints = {}
    for name, deck, variables in DECKS:
        out = work / name
        run_deck(deck, out, {**variables, **(extra or {})})
        # (checkpoint/: the restart record, decks/include/checkpoint.in, not an output)
        prints[name] = {str(p.relative_to(out)): hashlib.sha256(_content(p)).hexdigest()
                        for p in sorted(out.rglob("*"))
                        if p.is_file() and p.name not in SKIPPED and p.suffix not in (".jpg", ".png")
                        and p.relative_to(out).parts[0] != "checkpoint"}
        print(f"{name}: {len(prints[name])} files", flush=True)
    from workflows.sweeps.provenance import input_blobs

    prints["_inputs"] = input_blobs()
    return prints


def compare(before: dict, after: dict) -> list[str]:
    """Lines naming each deck output that differs, appeared or vanished."""
    lines = []
    for deck in sorted((set(before) | set(after)) - {"_inputs"}):
        a, b = before.get(deck, {}), after.get(deck, {})
        for name in sorted(set(a) | set(b)):
            if a.get(name) != b.get(name):
                state = "missing after" if name not in b else "new" if name not in a else "differs"
                lines.append(f"{deck}/{name}: {state}")
    return lines


def record_equivalence(before: dict, after: dict, why: str, files: list[Path]) -> list[str]:
    """Append to EQUIVALENCES each input whose blob differs between two equal fingerprints."""
    if "_inputs" not in before or "_inputs" not in after:
        raise ValueError("both fingerprints must record their inputs (_inputs): make them again")
    changed = sorted(p for p in before["_inputs"] if p in after["_inputs"]
                     and before["_inputs"][p] != after["_inputs"][p])
    known = json.loads(EQUIVALENCES.read_text()) if EQUIVALENCES.exists() else []
    known += [{"path": p, "before": before["_inputs"][p], "after": after["_inputs"][p], "why": why,
               "proof": f"python -m workflows.checks.deck_fingerprint --compare {files[0]} {files[1]}: "
                        f"{sum(len(v) for k, v in before.items() if k != '_inputs')} outputs of "
                        f"{len(before) - 1} decks identical"} for p in changed]
    write_json(EQUIVALENCES, known)
    return changed


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", nargs="?", type=Path)
    parser.add_argument("--work", type=Path)
    parser.add_argument("--compare", nargs=2, type=Path, metavar=("BEFORE", "AFTER"))
    parser.add_argument("--record", metavar="WHY",
                        help="with --compare, when equal: record the changed inputs as equivalent, with the reason")
    parser.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                        help="a variable for every deck (repeatable)")
    args = parser.parse_args(argv)
    extra = {}
    for item in args.var:
        name, sep, value = item.partition("=")
        if not sep or not name:
            parser.error(f"--var takes NAME=VALUE, got {item!r}")
        extra[name] = value
    if args.compare:
        before, after = (json.loads(p.read_text()) for p in args.compare)
        lines = compare(before, after)
        decks = {k: v for k, v in before.items() if k != "_inputs"}
        print("\n".join(lines) if lines else f"identical: {sum(len(v) for v in decks.values())} files "
                                              f"of {len(decks)} decks")
        if lines or not args.record:
            return 1 if lines else 0
        try:
            changed = record_equivalence(before, after, args.record, args.compare)
        except ValueError as exc:
            parser.error(str(exc))
        print(f"recorded in {EQUIVALENCES}: {len(changed)} inputs, " + ", ".join(changed))
        return 0
    if args.output is None:
        parser.error("give OUT.json or --compare BEFORE AFTER")
    with tempfile.TemporaryDirectory() as tmp:
        write_json(args.output, fingerprint(args.work or Path(tmp), extra))
    return 0


if __name__ == "__main__":
    sys.exit(main())
