"""Checkpoints and resume of the scene decks (decks/include/checkpoint.in).

Each scene at tiny runs once uninterrupted and once killed by SIGKILL after its
second checkpoint in the named stage, then resumed with -var resume 1. The
outputs of both hold the same rows and frames, none missing or repeated; up
to the checkpoint they are the same bytes; after it they are the same bytes
where EXACT says so (docs/checkpoints.md gives the reasons where not).
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import zstandard

from workflows.engines.deck_runner import PROJECT_ROOT, lmp_command

# scene -> (deck, variables, the stage the kill lands in)
SCENES = {
    "chute": ("decks/chute.in", {"checkpoint_every": 200, "t_flow": 0.3}, 3),
    "psm": ("decks/psm.in", {"checkpoint_every": 200, "t_flow": 0.3}, 3),
    "channel": ("decks/channel.in", {"checkpoint_every": 200}, 2),
    "fronts": ("decks/fronts.in", {"checkpoint_every": 50}, 1),
    "bidisperse": ("decks/bidisperse.in", {"checkpoint_every": 2000}, 3),
    # a split fill: stopped in the lower layer's settle, before the upper fill's discs exist
    "bidisperse_layers": ("decks/bidisperse.in", {"checkpoint_every": 2000, "init": "small_bottom"}, 2),
    # stopped halfway up the first ramp (stage 4), whose wall spin is set every spin_dt
    "drum_polygon": ("decks/drum.in", {"model": "polygon", "checkpoint_every": 1000}, 4),
    "drum_clump": ("decks/drum.in", {"model": "clump", "checkpoint_every": 1000}, 4),
}
# the checkpoint of its stage after which a scene is killed (default the second)
KILL_AFTER = {"drum_polygon": 1, "drum_clump": 1}
# (scene, ranks before, ranks after) whose outputs after the checkpoint are the uninterrupted run's bytes
EXACT = {("channel", 1, 1), ("fronts", 1, 1), ("fronts", 2, 2), ("bidisperse", 1, 1), ("bidisperse", 2, 2),
         ("bidisperse_layers", 1, 1), ("bidisperse_layers", 2, 2), ("drum_polygon", 1, 1), ("drum_polygon", 2, 2)}


def run(deck, out, variables, nprocs=1, check=True, env=None):
    proc = subprocess.run(lmp_command(deck, {"preset": "tiny", **variables, "out": out}, nprocs), cwd=PROJECT_ROOT,
                          capture_output=True, text=True, timeout=600, env=env,
                          # (a stopping_env kill takes the run's process group: not this one)
                          start_new_session=env is not None)
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def run_killed(deck, out, variables, nprocs, stage, nth=2):
    """Run the deck and SIGKILL it (all its ranks) once its nth checkpoint in `stage` is sealed
    (the index keeps the last two: nth <= 2)."""
    cmd = lmp_command(deck, {"preset": "tiny", **variables, "out": out}, nprocs)
    proc = subprocess.Popen(cmd, cwd=PROJECT_ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    index = Path(out) / "checkpoint" / "index.json"
    try:
        while proc.poll() is None:
            try:
                sealed = [c for c in json.loads(index.read_text())["checkpoints"] if c["stage"] == stage]
            except (OSError, ValueError, KeyError):
                sealed = []
            if len(sealed) >= nth:
                os.killpg(proc.pid, signal.SIGKILL)
                break
            time.sleep(0.002)
    finally:
        proc.wait()
    assert proc.returncode == -signal.SIGKILL, "the run ended before the kill: give it more checkpoints"
    return json.loads(index.read_text())["checkpoints"][-1]


def outputs(out: Path) -> dict[str, bytes]:
    """Each output's bytes; a zstd dump's decompressed, under the name of the text dump that the run
    wrote until its end (decks/drum.in), which is the name a checkpoint records."""
    found = {}
    for p in sorted(out.rglob("*")):
        if not p.is_file() or p.relative_to(out).parts[0] == "checkpoint" or p.name in ("log.lammps", "run.json"):
            continue
        if p.suffix == ".zst":
            found[str(p.relative_to(out).with_suffix(""))] = zstandard.ZstdDecompressor().stream_reader(
                p.read_bytes(), read_across_frames=True).read()
        else:
            found[str(p.relative_to(out))] = p.read_bytes()
    return found


def steps_of(name: str, data: bytes) -> list[int]:
    """The steps of a file's rows (fix ave/time) or frames (dumps), in order."""
    text = data.decode(errors="replace")
    if "ITEM: TIMESTEP" in text:
        return [int(m) for m in re.findall(r"ITEM: TIMESTEP\n(\d+)", text)]
    if text.startswith("#"):
        return [int(line.split()[0]) for line in text.splitlines() if line and not line.startswith("#")]
    return []


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    made = {}

    def get(scene, nprocs):
        if (scene, nprocs) not in made:
            deck, variables, _ = SCENES[scene]
            out = tmp_path_factory.mktemp(f"{scene}_np{nprocs}")
            run(deck, out, variables, nprocs)
            made[scene, nprocs] = out
        return made[scene, nprocs]
    return get


@pytest.mark.parametrize("before, after", [(1, 1), (2, 2)])
@pytest.mark.parametrize("scene", sorted(SCENES))
def test_killed_run_resumes_to_the_same_rows(scene, before, after, uninterrupted, tmp_path):
    deck, variables, stage = SCENES[scene]
    whole = uninterrupted(scene, before)
    out = tmp_path / "resumed"
    checkpoint = run_killed(deck, out, variables, before, stage, KILL_AFTER.get(scene, 2))
    # a stop during a write leaves a partial restart under the temporary name, which a resume never reads
    (out / "checkpoint" / "next.restart").write_bytes(b"LammpS RestartT partial")
    run(deck, out, {**variables, "resume": 1}, after)
    assert_resumed_like(whole, out, checkpoint, (scene, before, after) in EXACT)
    restarts = sorted(p.name for p in (out / "checkpoint").glob("ckpt.*.restart"))
    assert len(restarts) == 2
    # the files fixes write beside a restart (fix rigid/small's bodies) go and come with it
    companions = sorted(p.name for p in (out / "checkpoint").glob("ckpt.*.restart.*"))
    assert companions == ([f"{r}.rigid" for r in restarts] if scene == "drum_clump" else [])


def assert_resumed_like(whole: Path, out: Path, checkpoint: dict, exact: bool) -> None:
    """OUT, stopped at `checkpoint` and resumed, holds the rows and frames of the uninterrupted WHOLE:
    the same bytes up to the checkpoint, and after it too where `exact`; two segments in run.json."""
    a, b = outputs(whole), outputs(out)
    assert sorted(a) == sorted(b)
    for name in a:
        assert steps_of(name, b[name]) == steps_of(name, a[name]), f"{name}: rows missing or repeated"
        size = checkpoint["outputs"].get(name, 0)
        assert b[name][:size] == a[name][:size], f"{name}: differs before the checkpoint"
    if exact:
        assert [n for n in a if a[n] != b[n]] == [], "outputs after the checkpoint differ"
    record = json.loads((out / "run.json").read_text())
    first, second = record["segments"]
    assert (first["first_step"], first["last_step"]) == (0, checkpoint["step"])
    assert (second["first_stage"], second["first_step"]) == (checkpoint["stage"], checkpoint["step"])
    assert second["last_step"] == json.loads((whole / "run.json").read_text())["segments"][0]["last_step"]
    assert record["wall_s"] == pytest.approx(first["wall_s"] + second["wall_s"], abs=2e-3)


def stopping_env(**stops) -> dict:
    """The environment under which the deck's checkpoint calls stop the run where `stops` say
    (tests/scenes/stopping_python.py)."""
    stub = Path(__file__).with_name("stopping_python.py")
    return {**os.environ, "GA_PYTHON": f"{sys.executable} {stub}", **{k: str(v) for k, v in stops.items()}}


# (scene, the stage killed at its first checkpoint: the newest is the previous stage's end)
AFTER_A_STAGE_END = [("bidisperse", 3), ("chute", 3), ("drum_polygon", 4)]


@pytest.mark.parametrize("scene, stage", AFTER_A_STAGE_END)
def test_kill_after_a_stage_end_checkpoint_resumes_to_the_same_rows(scene, stage, uninterrupted, tmp_path):
    # the deck's commands between the stages run again, after the stage's run 0; the killed segment's
    # rows after the checkpoint are cut off, not kept below the resumed run's
    deck, variables, _ = SCENES[scene]
    whole = uninterrupted(scene, 1)
    proc = run(deck, tmp_path, variables, check=False, env=stopping_env(KILL_AT_SEAL_STAGE=stage))
    assert proc.returncode == -signal.SIGKILL, proc.stdout[-2000:]
    checkpoint = json.loads((tmp_path / "checkpoint" / "index.json").read_text())["checkpoints"][-1]
    assert (checkpoint["stage"], checkpoint["done"]) == (stage - 1, 1)
    assert any(size > checkpoint["outputs"].get(name, 0) for name, size in
               ((n, len(d)) for n, d in outputs(tmp_path).items())), "nothing written after the checkpoint"
    run(deck, tmp_path, {**variables, "resume": 1})
    assert_resumed_like(whole, tmp_path, checkpoint, (scene, 1, 1) in EXACT)


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("stage", [2, 3])
def test_max_wall_s_stop_before_a_stage_runs_resumes_to_the_same_rows(stage, nprocs, uninterrupted, tmp_path):
    # stopped after the commands that open the stage's outputs (bidisperse's flow: dump.flow, energy.txt),
    # before its first run writes their rows at this step: the checkpoint must hold those rows
    deck, variables, _ = SCENES["bidisperse"]
    whole = uninterrupted("bidisperse", nprocs)
    limited = {**variables, "max_wall_s": 1000}
    # the chunks starting at step 0: stage 1's, stage 2's (after the settle's reset_timestep), stage 3's
    proc = run(deck, tmp_path, limited, nprocs, check=False, env=stopping_env(STOP_AT_STEP0=stage))
    assert proc.returncode == 75, proc.stdout[-2000:]
    assert f"-var max_wall_s 1000 reached at step 0 of stage {stage}; continue with -var resume 1" in proc.stdout
    checkpoint = json.loads((tmp_path / "checkpoint" / "index.json").read_text())["checkpoints"][-1]
    assert (checkpoint["stage"], checkpoint["step"], checkpoint["done"]) == (stage, 0, 0)
    run(deck, tmp_path, {**variables, "resume": 1}, nprocs)
    assert_resumed_like(whole, tmp_path, checkpoint, ("bidisperse", nprocs, nprocs) in EXACT)


def test_resume_on_another_rank_count_keeps_the_rows(uninterrupted, tmp_path):
    deck, variables, stage = SCENES["bidisperse"]
    whole = uninterrupted("bidisperse", 2)
    out = tmp_path / "resumed"
    checkpoint = run_killed(deck, out, variables, 2, stage)
    run(deck, out, {**variables, "resume": 1}, 1)
    a, b = outputs(whole), outputs(out)
    for name in a:
        assert steps_of(name, b[name]) == steps_of(name, a[name]), name
        size = checkpoint["outputs"].get(name, 0)
        assert b[name][:size] == a[name][:size], name
    assert [s["first_step"] for s in json.loads((out / "run.json").read_text())["segments"]] == [0, checkpoint["step"]]


def test_a_finished_run_is_not_run_again(tmp_path):
    deck, variables, _ = SCENES["fronts"]
    run(deck, tmp_path, variables)
    before = outputs(tmp_path)
    proc = run(deck, tmp_path, {**variables, "resume": 1})
    assert f"resume: the run in {tmp_path} is finished (run.json); nothing to do" in proc.stdout
    assert outputs(tmp_path) == before


def test_resume_with_other_physics_is_refused_naming_it(tmp_path):
    deck, variables, stage = SCENES["bidisperse"]
    run_killed(deck, tmp_path, variables, 1, stage)
    proc = run(deck, tmp_path, {**variables, "resume": 1, "mu": 0.55, "ratio": 3}, check=False)
    assert proc.returncode == 2
    assert (f"ERROR: resume: the physics variables differ from the run in {tmp_path}: "
            "mu 0.5 -> 0.55") in proc.stdout
    other = run("decks/fronts.in", tmp_path, {"resume": 1}, check=False)
    assert other.returncode == 2
    assert f"ERROR: resume: {tmp_path} holds a run of the bidisperse deck, not of fronts" in other.stdout


def test_resume_with_no_checkpoint_starts_over(tmp_path):
    deck, variables, _ = SCENES["fronts"]
    proc = run(deck, tmp_path, {"resume": 1})
    assert f"resume: no checkpoint in {tmp_path}; starting at step 0" in proc.stdout
    assert [s["first_step"] for s in json.loads((tmp_path / "run.json").read_text())["segments"]] == [0]


def test_max_wall_s_stops_with_status_75_and_resume_finishes(tmp_path):
    deck = "decks/bidisperse.in"
    # 3 s of run a segment (5 s are kept for the checkpoint) in a run of several seconds
    limited = {"max_wall_s": 8, "t_end": 400}
    first = run(deck, tmp_path, limited, check=False)
    assert first.returncode == 75, first.stdout[-2000:]
    assert "reached at step" in first.stdout and "continue with -var resume 1" in first.stdout
    for _ in range(40):
        proc = run(deck, tmp_path, {**limited, "resume": 1}, check=False)
        if proc.returncode != 75:
            break
    assert proc.returncode == 0, proc.stdout[-2000:]
    segments = json.loads((tmp_path / "run.json").read_text())["segments"]
    assert len(segments) >= 2
    assert [s["first_step"] for s in segments[1:]] == [s["last_step"] for s in segments[:-1]]
    run(deck, tmp_path / "whole", {"t_end": 400})
    a, b = outputs(tmp_path / "whole"), outputs(tmp_path)
    for name in a:
        assert steps_of(name, b[name]) == steps_of(name, a[name]), name


@pytest.mark.parametrize("name, value, message", [
    ("checkpoint_every", "-5", "ERROR: bidisperse: -var checkpoint_every must be auto or a number of steps >= 0, got -5"),
    ("checkpoint_every", "1e3", "ERROR: bidisperse: -var checkpoint_every must be auto or a number of steps >= 0, got 1e3"),
    ("resume", "2", "ERROR: bidisperse: -var resume must be 0 or 1, got 2"),
    ("max_wall_s", "-1", "ERROR: bidisperse: -var max_wall_s must be >= 0, got -1"),
])
def test_bad_checkpoint_variables_are_refused(tmp_path, name, value, message):
    proc = run("decks/bidisperse.in", tmp_path, {name: value}, check=False)
    assert proc.returncode == 2 and message in proc.stdout
