"""The LIGGGHTS chute in segments (workflows/engines/liggghts_segments.py): checkpoints, resume, max_wall_s.

At tiny, from one settled start (decks/chute.in -var settle_only 1):
* in segments the run writes the uninterrupted run's rows and frames, each
  once, and the same bytes up to the first restart;
* a run killed (SIGKILL) in its third segment and resumed, and one stopped by
  max_wall_s (status 75) and resumed, give the bytes of the run that was
  never stopped (the same segments: the same restarts);
* a finished run resumed does nothing; changed variables and bad values are
  refused by name.
After the first restart the segments and the uninterrupted run part at
round-off and then chaotically: LIGGGHTS 3.8's restart is not exact (the
closing note of issue 35 gives the numbers).
"""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from workflows.engines import liggghts_run
from workflows.engines.deck_runner import PROJECT_ROOT, run_deck

EVERY = 2000          # rounded up by the deck to whole frame periods: 2240 steps at tiny
BASE = {"preset": "tiny", "dam": "1"}


@pytest.fixture(scope="module")
def start(tmp_path_factory):
    folder = tmp_path_factory.mktemp("settle")
    run_deck("decks/chute.in", folder / "settle", {"preset": "tiny", "dam": 1, "settle_only": 1,
                                                  "start_out": folder / "start.data"})
    return folder / "start.data"


@pytest.fixture(scope="module")
def runs(start, tmp_path_factory):
    """The uninterrupted run and the run in segments."""
    root = tmp_path_factory.mktemp("liggghts")
    whole = liggghts_run.run({**BASE, "start_in": str(start), "out": str(root / "whole")})
    segmented = liggghts_run.run({**BASE, "start_in": str(start), "out": str(root / "segmented"),
                                  "checkpoint_every": str(EVERY)})
    return whole, segmented


def runner(start, out, *extra):
    cmd = [sys.executable, "-m", "workflows.engines.liggghts_run", "-var", "start_in", str(start), "-var", "out",
           str(out), "-var", "preset", "tiny", "-var", "dam", "1", "-var", "checkpoint_every", str(EVERY), *extra]
    return cmd


def frame_steps(path):
    return [int(b.split(b"\n", 2)[1]) for b in path.read_bytes().split(b"ITEM: TIMESTEP")[1:]]


def outputs(folder):
    return {name: (folder / name).read_bytes() for name in ("forces.txt", "dump.flow", "dump.deposit")}


def test_segments_write_every_row_and_frame_once(runs):
    whole, segmented = runs
    a, b = np.loadtxt(whole / "forces.txt"), np.loadtxt(segmented / "forces.txt")
    assert np.array_equal(a[:, 0], b[:, 0]) and len(set(b[:, 0])) == len(b)
    assert np.array_equal(a[:, 1], b[:, 1])              # time = step dt, through the restarts
    assert frame_steps(whole / "dump.flow") == frame_steps(segmented / "dump.flow")
    record = json.loads((segmented / "run.json").read_text())
    assert [(s["first_step"], s["last_step"]) for s in record["segments"]] == [
        (0, 2240), (2240, 4480), (4480, 6720), (6720, 7544)]
    assert record["wall_s"] == pytest.approx(sum(s["wall_s"] for s in record["segments"]))
    # up to the first restart the same bytes
    first = 2240
    assert (a[a[:, 0] <= first] == b[b[:, 0] <= first]).all()
    cut = (whole / "dump.flow").read_bytes().split(b"ITEM: TIMESTEP")[1:first // 320 + 2]
    assert (segmented / "dump.flow").read_bytes().split(b"ITEM: TIMESTEP")[1:first // 320 + 2] == cut
    index = json.loads((segmented / "checkpoint" / "index.json").read_text())
    assert [c["step"] for c in index["checkpoints"]] == [4480, 6720]      # the last two kept
    assert sorted(p.name for p in (segmented / "checkpoint").glob("*.restart")) == [
        "ckpt_4480.restart", "ckpt_6720.restart"]


def test_a_killed_run_resumes_to_the_bytes_of_one_never_stopped(runs, start, tmp_path):
    _, segmented = runs
    out = tmp_path / "killed"
    proc = subprocess.Popen(runner(start, out), cwd=PROJECT_ROOT, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    index = out / "checkpoint" / "index.json"
    deadline = time.time() + 600
    # kill it in its third segment, after the second checkpoint
    while time.time() < deadline and proc.poll() is None:
        if index.is_file() and len(json.loads(index.read_text())["checkpoints"]) == 2:
            time.sleep(2.0)
            break
        time.sleep(0.2)
    assert proc.poll() is None, "the run ended before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (out / "run.json").exists()
    done = subprocess.run(runner(start, out, "-var", "resume", "1"), cwd=PROJECT_ROOT, capture_output=True,
                          text=True, timeout=900)
    assert done.returncode == 0, done.stderr[-2000:]
    assert outputs(out) == outputs(segmented)
    record = json.loads((out / "run.json").read_text())
    assert [s["first_step"] for s in record["segments"]][-2:] == [4480, 6720]


def test_max_wall_s_stops_with_75_and_resume_finishes(runs, start, tmp_path):
    _, segmented = runs
    out = tmp_path / "stopped"
    first = subprocess.run(runner(start, out, "-var", "max_wall_s", "1"), cwd=PROJECT_ROOT, capture_output=True,
                           text=True, timeout=900)
    assert first.returncode == 75, first.stderr[-2000:]
    assert "max_wall_s 1 reached at step 2240; continue with -var resume 1" in first.stderr
    again = subprocess.run(runner(start, out, "-var", "resume", "1"), cwd=PROJECT_ROOT, capture_output=True,
                           text=True, timeout=900)
    assert again.returncode == 0, again.stderr[-2000:]
    assert outputs(out) == outputs(segmented)
    finished = subprocess.run(runner(start, out, "-var", "resume", "1"), cwd=PROJECT_ROOT, capture_output=True,
                              text=True, timeout=900)
    assert finished.returncode == 0 and "finished already; nothing to do" in finished.stdout
    assert outputs(out) == outputs(segmented)


def test_resuming_with_other_variables_is_refused_by_name(start, tmp_path):
    out = tmp_path / "changed"
    first = subprocess.run(runner(start, out, "-var", "max_wall_s", "1"), cwd=PROJECT_ROOT, capture_output=True,
                           text=True, timeout=900)
    assert first.returncode == 75
    again = subprocess.run(runner(start, out, "-var", "resume", "1", "-var", "mu_side", "0.2"), cwd=PROJECT_ROOT,
                           capture_output=True, text=True, timeout=900)
    assert again.returncode == 2 and "resume with other variables: mu_side (the deck's default) -> 0.2" in again.stderr


@pytest.mark.parametrize("variables, message", [
    ({"checkpoint_every": "-5"}, "-var checkpoint_every must be a whole number of steps >= 0, got -5"),
    ({"checkpoint_every": "1e3"}, "-var checkpoint_every must be a whole number of steps >= 0, got 1e3"),
    ({"resume": "2"}, "-var resume must be 0 or 1, got 2"),
    ({"max_wall_s": "-1"}, "-var max_wall_s must be >= 0, got -1"),
])
def test_bad_checkpoint_values_are_refused(start, tmp_path, variables, message):
    with pytest.raises(liggghts_run.RunError) as caught:
        liggghts_run.run({**BASE, "start_in": str(start), "out": str(tmp_path / "bad"), **variables})
    assert caught.value.code == 2 and message in str(caught.value)
