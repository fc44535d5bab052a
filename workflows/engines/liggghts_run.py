"""Run decks/liggghts/chute.liggghts: meshes, start file, LIGGGHTS, run.json.

    python -m workflows.engines.liggghts_run -var start_in START.data -var out DIR
                                     [-var preset tiny|small|paper] [-var dam 1]
                                     [-var angle 40] [-var arc_tolerance 1e-6] [-var max_facet 0.05]
                                     [-var checkpoint_every N] [-var resume 1] [-var max_wall_s S]
                                     [-var NAME VALUE ...]

START.data is a settled fill written by decks/chute.in (``-var settle_only 1
-var start_out START.data``). The runner checks the arguments, writes the
chute's STL meshes into DIR/meshes (``workflows.geometry.chute_mesh``, same angle and
dam; ``arc_tolerance`` [m] the largest sagitta of the transition's chords,
default 1e-6), copies the start file into DIR/start.data with the deck's three atom
types (LIGGGHTS 3.8's read_data cannot add types later), runs ``liggghts``
serially from the project root and writes DIR/run.json: the deck, preset,
variables (the command line's and the deck's derived values.txt), engine
version, git revision, ranks and wall time, in decks/chute.in's layout.

``checkpoint_every N`` (steps), ``resume 1`` and ``max_wall_s S`` run the flow
in segments with a restart between them (workflows/engines/liggghts_segments.py).

Exit 0 on success, 1 when LIGGGHTS fails (its log tail is printed), 2 on bad
arguments, 3 when ``liggghts`` is missing (``make liggghts`` installs it), 75
when max_wall_s stopped the run between segments.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from postprocess.io.output import write_atomic, write_json
from workflows.geometry.chute_mesh import write_meshes

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DECK = "decks/liggghts/chute.liggghts"
PRESETS = ("tiny", "small", "paper")
# mesh types of the deck: 1 balls, 2 bed and dam, 3 side, back and end walls
ATOM_TYPES = 3
# largest sagitta of the transition's chords [m]: a ball crossing a chord vertex
# meets the next facet at the chord angle and loses energy to that small impact
# (the loss per pass falls as 1/chords); at 5e-5 m (26 chords at 40 deg) a
# ball rolling over the transition came out 0.25 % slower than on the LAMMPS
# cylinder, at 1e-6 m (180 chords) 0.02 % (docs/study_001.md, "Second engine")
ARC_TOLERANCE = 1e-6
# largest facet edge on the planes [m] (workflows/geometry/chute_mesh.py)
MAX_FACET = 0.05
_TYPES_LINE = re.compile(rb"^(\s*)(\d+)(\s+atom types\s*)$", re.MULTILINE)


class RunError(RuntimeError):
    """Bad input or a failed run; carries the exit code."""

    def __init__(self, message: str, code: int):
        super().__init__(message)
        self.code = code


def liggghts_executable() -> str:
    found = shutil.which("liggghts")
    if not found:
        raise RunError("liggghts is not installed: run `make liggghts` (apt-get install -y liggghts)", 3)
    return found


def parse_vars(argv: list[str]) -> dict[str, str]:
    """``-var NAME VALUE`` pairs, in order; anything else is an error."""
    variables, i = {}, 0
    while i < len(argv):
        if argv[i] != "-var" or i + 2 >= len(argv):
            raise RunError(f"expected '-var NAME VALUE', got {' '.join(argv[i:i + 3])!r}", 2)
        variables[argv[i + 1]] = argv[i + 2]
        i += 3
    return variables


def _number(variables: dict, name: str, default: float) -> float:
    text = variables.get(name, str(default))
    try:
        return float(text)
    except ValueError:
        raise RunError(f"-var {name} must be a number, got {text!r}", 2) from None


def check(variables: dict) -> dict:
    """The deck's own checks, made before any file is written, with the same messages."""
    for required in ("start_in", "out"):
        if required not in variables:
            raise RunError(f"-var {required} is required", 2)
    preset = variables.setdefault("preset", "paper")
    if preset not in PRESETS:
        raise RunError(f"chute.liggghts: -var preset must be tiny, small or paper, got {preset}", 2)
    angle = _number(variables, "angle", 40)
    if not 0 < angle < 90:
        raise RunError(f"chute.liggghts: -var angle must be between 0 and 90 degrees, got {variables['angle']}", 2)
    dam = variables.get("dam", "0")
    if dam not in ("0", "1"):
        raise RunError(f"chute.liggghts: -var dam must be 0 or 1, got {dam}", 2)
    if _number(variables, "dam_thick", 0.05) <= 0:
        raise RunError(f"chute.liggghts: -var dam_thick must be > 0, got {variables['dam_thick']}", 2)
    for name, default in (("arc_tolerance", ARC_TOLERANCE), ("max_facet", MAX_FACET)):
        if _number(variables, name, default) <= 0:
            raise RunError(f"chute.liggghts: -var {name} must be > 0, got {variables[name]}", 2)
    if not Path(variables["start_in"]).is_file():
        raise RunError(f"chute.liggghts: -var start_in {variables['start_in']}: no such file", 2)
    return variables


def data_file_atoms(source: Path, data: bytes | None = None) -> int:
    """The atom count in a LAMMPS data file's header."""
    data = Path(source).read_bytes() if data is None else data
    atoms = re.search(rb"^\s*(\d+)\s+atoms\s*$", data, re.MULTILINE)
    if atoms is None:
        raise RunError(f"{source}: no 'atoms' line: not a LAMMPS data file", 2)
    return int(atoms.group(1))


def start_with_types(source: Path, target: Path, types: int = ATOM_TYPES) -> int:
    """Copy a LAMMPS data file with its "N atom types" header raised to ``types``; returns its atom count."""
    data = Path(source).read_bytes()
    match = _TYPES_LINE.search(data)
    if match is None:
        raise RunError(f"{source}: no 'atom types' line: not a LAMMPS data file", 2)
    if int(match.group(2)) > types:
        raise RunError(f"{source}: {match.group(2)} atom types; the deck's balls are type 1 of {types}", 2)
    atoms = data_file_atoms(source, data)
    data = data[:match.start(2)] + str(types).encode() + data[match.end(2):]
    write_atomic(target, data)
    return atoms


def engine_version(output: str) -> str:
    m = re.search(r"LIGGGHTS \(Version ([^,)]+)", output)
    return m.group(1).strip() if m else "unknown"


def read_values(path: Path) -> dict[str, str]:
    """values.txt of the deck: one "name value" line each."""
    if not path.is_file():
        return {}
    pairs = (line.split(None, 1) for line in path.read_text().splitlines() if line.strip())
    return {p[0]: p[1].strip() for p in pairs if len(p) == 2}


def git_revision() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=PROJECT_ROOT, text=True,
                              capture_output=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def _runner_options(variables: dict) -> tuple[int, bool, float]:
    """checkpoint_every (steps, 0 off), resume (0|1), max_wall_s (0 off): the runner's, not the deck's."""
    every_text = variables.pop("checkpoint_every", "0")
    resume_text = variables.pop("resume", "0")
    wall_text = variables.pop("max_wall_s", "0")
    try:
        every = int(every_text)
    except ValueError:
        every = -1
    if every < 0:
        raise RunError(f"-var checkpoint_every must be a whole number of steps >= 0, got {every_text}", 2)
    if resume_text not in ("0", "1"):
        raise RunError(f"-var resume must be 0 or 1, got {resume_text}", 2)
    wall = _number({"max_wall_s": wall_text}, "max_wall_s", 0)
    if wall < 0:
        raise RunError(f"-var max_wall_s must be >= 0, got {wall_text}", 2)
    return every, resume_text == "1", wall


def _launch(exe: str, deck_vars: dict, timeout: float, root: Path, log_dir: Path) -> tuple[float, str]:
    """One LIGGGHTS run of the deck; its wall time and output, or RunError."""
    # (not -screen none: LIGGGHTS 3.8's mesh reader writes to the screen unchecked and crashes)
    cmd = [exe, "-in", DECK, "-log", "none"]    # the deck logs to ${out}; no log.liggghts in the cwd
    for name, value in deck_vars.items():
        cmd += ["-var", name, str(value)]
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, cwd=root, capture_output=True, text=True, errors="replace", timeout=timeout,
                              env=dict(os.environ, OMP_NUM_THREADS="1"))
    except subprocess.TimeoutExpired:
        raise RunError(f"liggghts ran past {timeout:.0f} s", 1) from None
    wall = time.perf_counter() - start
    log = log_dir / "log.liggghts"
    text = proc.stdout + proc.stderr + (log.read_text(errors="replace") if log.is_file() else "")
    # LIGGGHTS can exit 0 after an error on a rank; an ERROR line is a failure either way
    if proc.returncode != 0 or re.search(r"^ERROR", text, re.MULTILINE):
        tail = "\n".join(line for line in text.splitlines()[-15:])
        raise RunError(f"{DECK} failed (exit {proc.returncode}):\n{tail}", 1)
    return wall, text


def run(variables: dict, timeout: float = 7200, root: Path = PROJECT_ROOT) -> Path:
    """Check, prepare and run the deck from ``root`` (the project, or a copy of its decks/);
    returns the output folder. With checkpoint_every N or resume 1, in segments (liggghts_segments)."""
    from workflows.engines import liggghts_segments

    variables = dict(variables)
    every, resume, max_wall_s = _runner_options(variables)
    variables = check(variables)
    exe = liggghts_executable()
    out = Path(variables["out"]).resolve()
    out.mkdir(parents=True, exist_ok=True)
    dam_thick = _number(variables, "dam_thick", 0.05) if variables.get("dam", "0") == "1" else None
    deck_vars = {**variables, "out": str(out), "meshes": str(out / "meshes"), "start_in": str(out / "start.data")}
    atoms = 0

    def prepare():
        nonlocal atoms
        write_meshes(out / "meshes", _number(variables, "angle", 40), dam_thick,
                     _number(variables, "arc_tolerance", ARC_TOLERANCE), _number(variables, "max_facet", MAX_FACET))
        atoms = start_with_types(Path(variables["start_in"]), out / "start.data")

    texts = []
    if every or resume:
        def launch(segment_vars):
            wall, text = _launch(exe, segment_vars, timeout, root, Path(segment_vars["out"]))
            texts.append(text)
            return wall
        try:
            made = liggghts_segments.run_segments(out, deck_vars, launch, every, resume, max_wall_s, prepare)
        except liggghts_segments.Stopped as stop:
            raise RunError(str(stop), liggghts_segments.STOPPED_FOR_TIME) from None
        except ValueError as error:
            raise RunError(str(error), 2) from None
        if not made:    # finished before: nothing done
            return out
        atoms = data_file_atoms(out / "start.data")
        wall, segments = made["wall_s"], made["segments"]
    else:
        for stale in ("run.json", "values.txt", "forces.txt", "dump.flow", "dump.deposit"):
            (out / stale).unlink(missing_ok=True)
        prepare()
        wall, text = _launch(exe, deck_vars, timeout, root, out)
        texts.append(text)
        segments = None
    values = read_values(out / "values.txt")
    record = {
        "deck": "chute_liggghts",
        "engine": "liggghts",
        "preset": variables["preset"],
        "out": str(out),
        "variables": {**deck_vars, **values, "start_source": str(Path(variables["start_in"]).resolve()),
                      "start_atoms": str(atoms)},
        "liggghts_version": engine_version(texts[-1]),
        "git_revision": git_revision(),
        "nprocs": 1,
        "wall_s": wall,
        "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    if segments is not None:
        record["segments"] = segments
    write_json(out / "run.json", record, sort_keys=True)
    return out


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    try:
        out = run(parse_vars(argv))
    except RunError as error:
        print(f"liggghts_run: {error}", file=sys.stderr)
        return error.code
    except ValueError as error:
        print(f"liggghts_run: {error}", file=sys.stderr)
        return 2
    print(f"liggghts_run: {DECK} finished; outputs in {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
