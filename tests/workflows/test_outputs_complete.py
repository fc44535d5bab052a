"""workflows.checks.outputs_complete: a run folder's rows and frames, each once, to the run's end."""

import json
import subprocess
import sys

import pytest
import zstandard

from workflows.checks.outputs_complete import check

TITLE = "# Time-averaged data for fix energy\n# TimeStep time e\n"


def frame(step):
    return (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n0 1\n"
            f"ITEM: ATOMS id x y z\n1 0.5 0.5 0.5\n")


def make_run(tmp_path, steps, frames, segments=((0, 400), (400, 1000))):
    (tmp_path / "run.json").write_text(json.dumps(
        {"segments": [{"first_step": a, "last_step": b} for a, b in segments]}))
    (tmp_path / "energy.txt").write_text(TITLE + "".join(f"{s} {s * 0.1} 1.0\n" for s in steps))
    (tmp_path / "dump.drum.zst").write_bytes(zstandard.ZstdCompressor().compress(
        "".join(frame(s) for s in frames).encode()))
    (tmp_path / "stages.txt").write_text("# stage start_time profile\n1 0 settle\n")    # not a step table
    return tmp_path


def test_a_whole_run(tmp_path):
    report = check(make_run(tmp_path, range(0, 1001, 50), range(0, 1001, 100)))
    assert report["whole"] and report["contiguous"]
    assert report["files"]["energy.txt"] == {"rows": 21, "first": 0, "last": 1000, "stride": 50, "verdict": "whole"}
    assert report["files"]["dump.drum.zst"]["rows"] == 11
    assert "stages.txt" not in report["files"]


@pytest.mark.parametrize("steps, verdict", [
    ([0, 50, 100, 100, 150], "step 100 repeated or out of order"),
    ([0, 50, 150, 200], "rows missing after step 50"),
    ([0, 50, 100], "ends at step 100, 900 steps before the run's end"),
])
def test_a_broken_table_is_named(tmp_path, steps, verdict):
    report = check(make_run(tmp_path, steps, range(0, 1001, 100)))
    assert report["files"]["energy.txt"]["verdict"] == verdict and not report["whole"]


def test_a_title_block_written_again_is_named(tmp_path):
    run = make_run(tmp_path, range(0, 1001, 50), range(0, 1001, 100))
    text = (run / "energy.txt").read_text().splitlines(keepends=True)
    (run / "energy.txt").write_text("".join(text[:10] + [TITLE] + text[10:]))
    assert check(run)["files"]["energy.txt"]["verdict"] == "2 title blocks"


def test_segments_that_do_not_meet_and_a_folder_without_run_json(tmp_path):
    (tmp_path / "a").mkdir()
    run = make_run(tmp_path / "a", range(0, 1001, 50), range(0, 1001, 100), segments=((0, 400), (500, 1000)))
    proc = subprocess.run([sys.executable, "-m", "workflows.checks.outputs_complete", str(run)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and "segments [[0, 400], [500, 1000]]: NOT contiguous; NOT whole" in proc.stdout
    proc = subprocess.run([sys.executable, "-m", "workflows.checks.outputs_complete", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and f"ERROR: {tmp_path}: no run.json" in proc.stderr
