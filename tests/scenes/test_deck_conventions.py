"""The deck conventions of decks/include: preset, out, run.json, time-step guard."""

import json
import math
import re

import pytest

from workflows.engines.deck_runner import DeckError, run_deck

COLLISION = "decks/validation/collision.in"


def test_timestep_guard_refuses_dt_above_contact_time_bound(out):
    with pytest.raises(DeckError) as err:
        run_deck(COLLISION, out, {"dt": "1e-4"})
    assert err.value.returncode == 3
    assert "ERROR: time-step guard: dt = 1e-4 exceeds t_c/nguard" in err.value.output
    # t_c = sqrt(m/2 (pi^2 + ln^2 e) / kn) for the deck's defaults
    mass = 4 / 3 * math.pi * 0.005**3 * 2650
    tc = math.sqrt(mass / 2 * (math.pi**2 + math.log(0.5) ** 2) / 1e5)
    reported = float(re.search(r"\(t_c = ([0-9.eE+-]+),", err.value.output).group(1))
    assert reported == pytest.approx(tc, rel=1e-12)
    assert not (out / "result.json").exists()


def test_timestep_guard_accepts_dt_when_nguard_is_relaxed(out):
    # t_c = 2.68e-4 s: dt = 5e-5 breaks t_c/10 but meets t_c/5
    with pytest.raises(DeckError):
        run_deck(COLLISION, out / "strict", {"dt": 5e-5})
    run = run_deck(COLLISION, out / "relaxed", {"dt": 5e-5, "nguard": 5})
    assert (run.out / "result.json").exists()


def test_unknown_preset_is_refused_with_its_name(out):
    with pytest.raises(DeckError) as err:
        run_deck(COLLISION, out, {"preset": "huge"})
    assert err.value.returncode == 2
    assert "-var preset must be tiny, small or paper, got huge" in err.value.output


def test_run_json_records_deck_variables_versions_and_ranks(out):
    import time

    started = time.monotonic()
    run = run_deck(COLLISION, out, {"e": 0.7}, nprocs=2)
    elapsed = time.monotonic() - started
    record = run.record()
    assert record["deck"] == "validation/collision"
    assert record["preset"] == "tiny"
    assert record["variables"]["e"] == "0.7"
    assert record["lammps_version"] == "2025.7.22.4.0"
    assert record["nprocs"] == 2
    # the deck's own timer: inside the time the whole command took
    assert 0.0 < record["wall_s"] <= elapsed
    assert len(record["git_revision"]) > 0
    assert not (run.out / ".variables.txt").exists()
    assert not list(run.out.glob("*.tmp"))
    assert (run.out / "log.lammps").exists()


def test_out_defaults_to_scene_and_preset_folder(tmp_path):
    import subprocess

    from workflows.engines.deck_runner import PROJECT_ROOT, lmp_command

    cmd = lmp_command(PROJECT_ROOT / COLLISION, {"preset": "tiny"})
    # decks include files relative to the project root; run from a copy of it
    proc = subprocess.run(cmd, cwd=PROJECT_ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:]
    record = json.loads((PROJECT_ROOT / "out/validation/collision/tiny/run.json").read_text())
    assert record["out"] == "out/validation/collision/tiny"
