"""workflows.sweeps.runner: complete, resume after a kill, record failures, refuse bad specs."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from workflows.sweeps.runner import main, provenance
from workflows.sweeps.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]
DECK = "decks/validation/collision.in"


def write_spec(tmp_path, body, name="spec"):
    path = tmp_path / f"{name}.toml"
    path.write_text(f'name = "{name}"\ndeck = "{DECK}"\npreset = "tiny"\n' + body)
    return path


FOUR = """
[grid]
e = [0.2, 0.4, 0.6, 0.8]

[[analyses]]
name = "result"
keys = ["e_measured"]

[[plots]]
x = "e"
y = "e_measured"
"""


def index(out):
    with open(out / "index.csv") as fh:
        return list(csv.DictReader(fh))


def test_four_point_sweep_completes_with_its_index(tmp_path):
    out = tmp_path / "out"
    assert main([str(write_spec(tmp_path, FOUR)), "--out", str(out), "--jobs", "2"]) == 0
    rows = index(out)
    assert [r["status"] for r in rows] == ["ok"] * 4
    for r in rows:
        assert float(r["e_measured"]) == pytest.approx(float(r["e"]), rel=0.01)
    assert len({r["key"] for r in rows}) == 4
    assert (out / "e_measured_vs_e.png").exists()
    # run.json in each run directory records its state point
    for r in rows:
        record = json.loads((out / "runs" / r["key"] / "run.json").read_text())
        assert record["variables"]["e"] == r["e"] and r["key"] in record["out"]
    # what a committed index records of its making: the spec, preset, and each run's commit and versions
    spec = load_spec(tmp_path / "spec.toml")
    made = provenance(spec, out)
    assert (made["preset"], made["nprocs"], made["name"]) == ("tiny", 1, "spec")
    assert sorted(made["runs"]) == sorted(r["key"] for r in rows)
    revisions = {json.loads((out / "runs" / r["key"] / "run.json").read_text())["git_revision"] for r in rows}
    assert made["commits"] == sorted(revisions) and all(v["wall_s"] > 0 for v in made["runs"].values())


def test_killed_sweep_resumes_without_redoing_or_losing_runs(tmp_path):
    spec = write_spec(tmp_path, FOUR.replace("0.2, 0.4, 0.6, 0.8", "0.2, 0.4, 0.6, 0.8")
                      + "\n[fixed]\ndt = 2e-8\n")
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "workflows.sweeps.runner", str(spec), "--out", str(out)],
                            cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not list(out.glob("runs/*/products.json")):
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done_before = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("runs/*/products.json")}
    assert 1 <= len(done_before) < 4, "the kill must land mid-sweep"
    assert main([str(spec), "--out", str(out)]) == 0
    rows = index(out)
    assert len(rows) == 4 and len({r["key"] for r in rows}) == 4
    assert all(r["status"] == "ok" for r in rows)
    for key, mtime in done_before.items():    # finished runs were not redone
        assert (out / "runs" / key / "products.json").stat().st_mtime_ns == mtime
        assert (out / "runs" / key / "attempts.log").read_text().count("start") == 1


def test_a_failing_point_is_recorded_and_the_rest_finish(tmp_path):
    spec = write_spec(tmp_path, """
[[points]]
e = 0.5

[[points]]
e = 0.5
dt = 1e-4

[[points]]
e = 0.7

[[analyses]]
name = "result"
keys = ["e_measured"]
""")
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out)]) == 1
    rows = index(out)
    assert [r["status"] for r in rows] == ["ok", "failed", "ok"]
    failed = json.loads((out / "runs" / rows[1]["key"] / "failed.json").read_text())
    assert "time-step guard" in failed["log_tail"]


def test_runs_read_the_decks_snapshot_taken_when_the_sweep_starts(tmp_path, monkeypatch):
    """The runs run from OUT/deck_snapshot, so edits to decks/ during a sweep cannot reach them:
    a snapshot whose deck stops at once makes every run fail with its message."""
    import workflows.sweeps.runner as sweep

    real = sweep.snapshot_decks

    def edited_snapshot(out):
        root = real(out)
        deck = root / DECK
        deck.write_text('print "read from the snapshot"\nquit 7\n' + deck.read_text())
        return root

    monkeypatch.setattr(sweep, "snapshot_decks", edited_snapshot)
    out = tmp_path / "out"
    assert main([str(write_spec(tmp_path, FOUR)), "--out", str(out)]) == 1
    rows = index(out)
    assert [r["status"] for r in rows] == ["failed"] * 4
    failed = json.loads((out / "runs" / rows[0]["key"] / "failed.json").read_text())
    assert "read from the snapshot" in failed["log_tail"]
    assert (ROOT / DECK).read_text() in (out / "deck_snapshot" / DECK).read_text()


def test_a_failed_analysis_keeps_its_run_and_is_redone_without_the_deck(tmp_path):
    """Two stages: run.json marks "ran", products.json "analysed"; a run folder is never deleted."""
    bad = FOUR.replace('name = "result"\nkeys = ["e_measured"]',
                       'name = "runout"\nfiles = ["result.json"]\nkeys = ["mu_global"]')
    spec = write_spec(tmp_path, bad.replace("0.2, 0.4, 0.6, 0.8", "0.5"))
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out)]) == 1
    (row,) = index(out)
    run = out / "runs" / row["key"]
    failed = json.loads((run / "failed.json").read_text())
    assert row["status"] == "failed" and failed["stage"] == "analyse"
    assert failed["log_tail"].startswith("DumpFormatError: ") and "result.json" in failed["log_tail"]
    assert (run / "run.json").exists() and (run / "result.json").exists()
    write_spec(tmp_path, FOUR.replace("0.2, 0.4, 0.6, 0.8", "0.5"))    # the analysis fixed
    assert main([str(spec), "--out", str(out)]) == 0
    (row,) = index(out)
    assert row["status"] == "ok" and float(row["e_measured"]) == pytest.approx(0.5, rel=0.01)
    assert (run / "attempts.log").read_text().count(" start") == 1    # the deck ran once
    assert not (run / "failed.json").exists()


@pytest.mark.parametrize("body,message", [
    ("[grid]\nfrobnicate = [1, 2]\n", "'frobnicate' is not a variable of decks/validation/collision.in"),
    ("[grid]\ne = []\n", "grid variable 'e' needs a non-empty list of values"),
    ("[grid\ne = [0.5]\n", "malformed TOML"),
    ("[grid]\ne = [0.5]\n[[points]]\ne = 0.3\n", "give exactly one of [grid] or [[points]]"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"fourier\"\nkeys = [\"x\"]\n", "unknown analysis 'fourier'"),
    ("repeat = 3\n[grid]\ne = [0.5]\n", "unknown key 'repeat' (allowed: analyses, deck, fixed, grid, "
     "name, nprocs, plots, points, preset, repeats, results, seed_variable)"),
    ("nprocs = 0\n[grid]\ne = [0.5]\n", "nprocs must be an integer >= 1, got 0"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"runout\"\nkey = [\"mu_global\"]\n",
     "analysis 'runout': unknown key 'key' (allowed: files, keys, name, params, prefix)"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"result\"\nkeys = [\"e_measured\"]\n"
     "[[analyses]]\nname = \"result\"\nkeys = [\"e_measured\"]\n",
     "index column 'e_measured' comes from two analyses (give one of them a 'prefix')"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"result\"\nprefix = \"a b\"\nkeys = [\"e_measured\"]\n",
     "analysis 'result': prefix must be letters, digits and '_', got 'a b'"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"runout\"\nparams = { nonsense = 1 }\nkeys = [\"mu_global\"]\n",
     "analysis 'runout': Runout: unknown parameter 'nonsense'; parameters are flow_axis, vertical_axis"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"runout\"\nparams = { g = -1 }\nkeys = [\"mu_global\"]\n",
     "analysis 'runout': g, dt, stop_ratio and density must be > 0"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"runout\"\nkeys = [\"mu_glob\"]\n",
     "analysis 'runout': 'mu_glob' is not one of its scalars (mu_global, H_cm, L_cm"),
    ("[grid]\ne = [0.5]\n[[analyses]]\nname = \"impact\"\nkeys = [\"peak_normal\"]\n",
     "analysis 'impact': Impact: parameter 'normal' is required"),
    ("[grid]\ne = [0.5]\n[[plots]]\nx = \"e\"\n", "[[plots]] needs 'x' and 'y'"),
    ("results = \"/tmp/elsewhere\"\n[grid]\ne = [0.5]\n", "results must be a folder under results/, got '/tmp/elsewhere'"),
])
def test_bad_spec_exits_2_before_any_run(tmp_path, capsys, body, message):
    out = tmp_path / "out"
    assert main([str(write_spec(tmp_path, body)), "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_missing_deck_is_a_bad_spec(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text('deck = "decks/nothere.in"\n[grid]\ne = [1]\n')
    assert main([str(path)]) == 2
    assert "deck 'decks/nothere.in' does not exist" in capsys.readouterr().err


def plate_sweep(tmp_path, analyses: str) -> dict:
    """One run of the plate heap (decks/validation/plate_heap.in) with the given [[analyses]]; its index row."""
    spec = tmp_path / "plates.toml"
    spec.write_text('name = "plates"\ndeck = "decks/validation/plate_heap.in"\npreset = "tiny"\n'
                    '[grid]\ntheta = [30]\n' + analyses)
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out)]) == 0
    return index(out)[0]


def test_impact_analysis_of_force_files_in_a_sweep(tmp_path):
    row = plate_sweep(tmp_path, '[[analyses]]\nname = "impact"\nfiles = "forces.txt"\n'
                                'params = { normal = [1.0, 0.0, 0.0] }\nkeys = ["peak_normal"]\n'
                                '[[analyses]]\nname = "result"\nkeys = ["weight_component"]\n')
    # the heap settles against the plate: the largest 1-ms mean is at least its weight component
    assert float(row["peak_normal"]) >= 0.98 * float(row["weight_component"])


def test_nprocs_runs_each_point_on_that_many_ranks(tmp_path):
    spec = write_spec(tmp_path, "nprocs = 2\n" + FOUR.replace("0.2, 0.4, 0.6, 0.8", "0.5"))
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out)]) == 0
    (row,) = index(out)
    assert json.loads((out / "runs" / row["key"] / "run.json").read_text())["nprocs"] == 2
    assert float(row["e_measured"]) == pytest.approx(0.5, rel=0.01)


def test_one_analysis_twice_with_prefixes_keeps_both_columns(tmp_path):
    row = plate_sweep(tmp_path, '[[analyses]]\nname = "impact"\nprefix = "plate_"\nfiles = "forces.txt"\n'
                                'params = { normal = [1.0, 0.0, 0.0] }\nkeys = ["impulse_normal"]\n'
                                '[[analyses]]\nname = "impact"\nprefix = "flipped_"\nfiles = "forces.txt"\n'
                                'params = { normal = [-1.0, 0.0, 0.0] }\nkeys = ["impulse_normal"]\n')
    assert "impulse_normal" not in row
    # the same force seen along the opposite normal: the impulse changes sign, nothing else
    assert float(row["plate_impulse_normal"]) > 0
    assert float(row["flipped_impulse_normal"]) == -float(row["plate_impulse_normal"])


def test_four_point_bidisperse_sweep_indexes_mu_and_gini(tmp_path):
    """Study 003's scene through the sweep: mu = H_cm/L_cm and the Gini of each deposit."""
    spec = tmp_path / "bd.toml"
    spec.write_text('name = "bd"\ndeck = "decks/bidisperse.in"\npreset = "tiny"\n'
                    '[fixed]\nt_end = 30\n[grid]\nratio = [2, 3]\nvs = [0.0, 0.5]\n'
                    '[[analyses]]\nname = "runout"\nfiles = ["dump.initial", "dump.final"]\n'
                    'params = { vertical_axis = "y" }\nkeys = ["mu_global", "L_cm"]\n'
                    '[[analyses]]\nname = "segregation"\nfiles = ["dump.final"]\nkeys = ["gini_small"]\n'
                    '[[plots]]\nx = "vs"\ny = "mu_global"\ngroup = "ratio"\nfile = "mu.png"\n')
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out), "--jobs", "2"]) == 0
    rows = index(out)
    assert [r["status"] for r in rows] == ["ok"] * 4
    # the index holds what the analyses give on each run's own files
    from postprocess.io.dump import read_last
    from postprocess.runout import Runout
    for r in rows:
        run = out / "runs" / r["key"]
        direct = Runout(vertical_axis="y").run([read_last(run / "dump.initial"), read_last(run / "dump.final")])
        assert float(r["mu_global"]) == pytest.approx(direct.results.mu_global, rel=1e-12)
        assert float(r["L_cm"]) == pytest.approx(direct.results.L_cm, rel=1e-12) and float(r["L_cm"]) > 50
    mixed = [r for r in rows if float(r["vs"]) == 0.5]
    assert len(mixed) == 2 and all(-1 < float(r["gini_small"]) < 1 for r in mixed)
    assert (out / "mu.png").exists()
    # --reanalyse: a key added to the analysis is filled in from the runs' files, no deck run
    spec.write_text(spec.read_text().replace('keys = ["mu_global", "L_cm"]',
                                             'keys = ["mu_global", "L_cm", "mu_body", "runaway_count"]'))
    assert main([str(spec), "--out", str(out), "--reanalyse"]) == 0
    again = index(out)
    assert [r["mu_global"] for r in again] == [r["mu_global"] for r in rows]
    for r in again:
        run = out / "runs" / r["key"]
        direct = Runout(vertical_axis="y").run([read_last(run / "dump.initial"), read_last(run / "dump.final")])
        assert float(r["mu_body"]) == pytest.approx(direct.results.mu_body, rel=1e-12)
        assert int(r["runaway_count"]) == direct.results.runaway_count
        starts = (out / "runs" / r["key"] / "attempts.log").read_text().count(" start")
        assert starts == 1, r["key"]


@pytest.mark.parametrize("spec", sorted((ROOT / "workflows" / "sweeps").glob("*.toml")))
def test_shipped_specs_parse(spec):
    from workflows.sweeps.runner import load_spec
    assert len(load_spec(spec).points) > 0


def processes_naming(text):
    """Processes whose command line contains ``text``."""
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            if text in cmdline.read_bytes().replace(b"\0", b" ").decode(errors="replace"):
                found.append(int(cmdline.parent.name))
        except OSError:
            pass
    return found


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_stopped_sweep_leaves_no_run_behind(tmp_path, sig):
    # slow points (dt 2e-9) on 2 workers, each under mpirun on 2 ranks
    spec = write_spec(tmp_path, "nprocs = 2\n" + FOUR + "\n[fixed]\ndt = 2e-9\n")
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "workflows.sweeps.runner", str(spec), "--out", str(out), "--jobs", "2"],
                            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 60
    while time.time() < deadline and len([p for p in processes_naming(str(out / "runs")) if p != proc.pid]) < 4:
        time.sleep(0.05)
    assert len(processes_naming(str(out / "runs"))) >= 4, "two runs, each with mpirun and its ranks, must be running"
    proc.send_signal(sig)
    assert proc.wait(timeout=60) == 128 + sig
    deadline = time.time() + 10
    while time.time() < deadline and processes_naming(str(out / "runs")):
        time.sleep(0.1)
    assert processes_naming(str(out / "runs")) == []
    assert not list(out.glob("runs/*/products.json"))


def test_a_deck_past_its_timeout_leaves_no_process_behind(tmp_path):
    from workflows.engines.deck_runner import run_deck

    out = tmp_path / "slow"
    # (dt 2e-10: 4 million steps, some 20 s on 2 ranks here, past the 3 s however fast the machine)
    with pytest.raises(subprocess.TimeoutExpired):
        run_deck(DECK, out, {"dt": 2e-10}, nprocs=2, timeout=3)
    assert processes_naming(str(out)) == []


BIDISPERSE_TWO = ('name = "bd2"\ndeck = "decks/bidisperse.in"\npreset = "tiny"\n'
                  '[fixed]\ncheckpoint_every = 2000\n[grid]\nvs = [0.3, 0.6]\n'
                  '[[analyses]]\nname = "runout"\nfiles = ["dump.initial", "dump.final"]\n'
                  'params = { vertical_axis = "y" }\nkeys = ["mu_global", "L_cm"]\n')


def test_a_sweep_killed_mid_run_resumes_that_run_from_its_checkpoint(tmp_path):
    spec = tmp_path / "bd2.toml"
    spec.write_text(BIDISPERSE_TWO)
    assert main([str(spec), "--out", str(tmp_path / "whole")]) == 0
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "workflows.sweeps.runner", str(spec), "--out", str(out)],
                            cwd=ROOT, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    killed_at = None
    while time.time() < deadline and proc.poll() is None:
        for index_file in out.glob("runs/*/checkpoint/index.json"):
            try:
                sealed = json.loads(index_file.read_text())["checkpoints"]
            except (OSError, ValueError):
                continue
            if sealed and sealed[-1]["stage"] >= 3:    # in the flow, the release's stage
                os.killpg(proc.pid, signal.SIGKILL)
                killed_at = (index_file.parents[1].name, sealed[-1]["step"])
                break
        if killed_at:
            break
        time.sleep(0.005)
    proc.wait()
    assert killed_at is not None, "the kill must land in a run's flow"
    key, step = killed_at
    assert main([str(spec), "--out", str(out)]) == 0
    log = (out / "runs" / key / "attempts.log").read_text().split()
    assert log[1::2] == ["start", "resume"]
    segments = json.loads((out / "runs" / key / "run.json").read_text())["segments"]
    assert [s["first_step"] for s in segments] == [0, step]
    resumed, whole = index(out), index(tmp_path / "whole")
    for row in resumed:
        assert row["segments"] == ("2" if row["key"] == key else "1")
    # serial bidisperse resumes to the same bytes: the same mu and L_cm to the last digit
    drop = ("wall_s", "segments")
    assert [{k: v for k, v in r.items() if k not in drop} for r in resumed] == \
        [{k: v for k, v in r.items() if k not in drop} for r in whole]


def test_max_wall_s_sweeps_stop_and_the_next_one_carries_on(tmp_path, monkeypatch):
    import workflows.sweeps.runner as runner

    # a run starts with at least 7 s left and gets what is left of 9 s: at most 4 s of run (the
    # deck keeps 5 s for its checkpoint), in runs of several seconds
    monkeypatch.setattr(runner, "MIN_WALL_S", 7.0)
    spec = tmp_path / "bd2.toml"
    spec.write_text(BIDISPERSE_TWO.replace("checkpoint_every = 2000", "checkpoint_every = 2000\nt_end = 300"))
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out), "--max-wall-s", "9"]) == 1
    assert {r["status"] for r in index(out)} == {"missing"}
    # (a loaded machine needs more sweeps than the 3-6 of an idle one)
    for _ in range(120):
        if main([str(spec), "--out", str(out), "--max-wall-s", "9"]) == 0:
            break
    rows = index(out)
    assert [r["status"] for r in rows] == ["ok", "ok"] and all(int(r["segments"]) >= 2 for r in rows)


def test_job_array_tasks_share_the_points_and_fill_one_index(tmp_path, capsys):
    spec = write_spec(tmp_path, FOUR)
    out = tmp_path / "out"
    assert main([str(spec), "--out", str(out), "--task", "1/2"]) == 0
    assert [r["status"] for r in index(out)] == ["missing", "ok", "missing", "ok"]
    assert main([str(spec), "--out", str(out), "--task", "0/2"]) == 0
    assert [r["status"] for r in index(out)] == ["ok"] * 4
    for bad in ("2/2", "1", "a/b"):
        with pytest.raises(SystemExit) as stop:
            main([str(spec), "--out", str(out), "--task", bad])
        assert stop.value.code == 2
        assert f"--task must be I/N with 0 <= I < N, got '{bad}'" in capsys.readouterr().err
