"""`make crosscheck`: both engines from the same settled fills, the table and its statistics."""

import json
import math
import subprocess

import pytest

from postprocess.io.dump import iter_frames
from workflows.checks.crosscheck import ENGINES, METRICS, compare, parse_seeds, table_markdown
from workflows.engines.deck_runner import PROJECT_ROOT


def _runs(values):
    return [{key: v for key, _, _ in METRICS} for v in values]


def test_differences_are_measured_against_the_pooled_seed_scatter():
    summary = compare({"lammps": _runs([1.0, 3.0]), "liggghts": _runs([2.0, 4.0]),
                       "lammps_deck": _runs([1.0, 3.0])})
    row = summary["comparisons"]["liggghts-lammps"]["mu_global"]
    assert row["d"] == pytest.approx(1.0) and row["relative"] == pytest.approx(0.5)
    assert row["s"] == pytest.approx(math.sqrt(2))
    assert row["z"] == pytest.approx(1 / math.sqrt(2))
    assert row["beyond_scatter"] is False
    assert summary["comparisons"]["liggghts-lammps"]["speed_ratio"] == pytest.approx(1.5)
    # speed and atom counts are reported, not tested against scatter
    assert summary["comparisons"]["liggghts-lammps"]["wall_s"]["z"] is None
    far = compare({"lammps": _runs([1.0, 1.1]), "liggghts": _runs([2.0, 2.1]), "lammps_deck": _runs([1, 1.1])})
    assert far["comparisons"]["liggghts-lammps"]["mu_global"]["beyond_scatter"] is True
    assert "beyond scatter" in table_markdown(far, "tiny", [1, 2])


def test_one_seed_has_no_scatter_and_says_so():
    summary = compare({e: _runs([1.0]) for e in ENGINES})
    assert summary["engines"]["lammps"]["mu_global"]["sd"] is None
    assert summary["comparisons"]["liggghts-lammps"]["mu_global"]["z"] is None


@pytest.mark.parametrize("text", ["", "1,x", "0,1", "2,2", "-3"])
def test_bad_seed_lists_are_refused(text):
    import argparse
    with pytest.raises(argparse.ArgumentTypeError, match="seeds must be"):
        parse_seeds(text)


def test_make_crosscheck_tiny_writes_its_table_and_conserves_atoms(tmp_path):
    out = tmp_path / "crosscheck"
    proc = subprocess.run(["make", "-s", "crosscheck", "PRESET=tiny", "SEEDS=1,2", "NP=2",
                           f"CROSSCHECK_OUT={out}"], cwd=PROJECT_ROOT, capture_output=True, text=True,
                          timeout=1200)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    table = (out / "table.md").read_text()
    header = next(line for line in table.splitlines() if line.startswith("| quantity"))
    assert header == ("| quantity | lammps | liggghts | lammps_deck | liggghts-lammps: d (z) | "
                      "lammps_deck-lammps: d (z) |")
    labels = [line.split("|")[1].strip() for line in table.splitlines() if line.startswith("| ")][1:]
    assert labels == [label for _, label, _ in METRICS]
    summary = json.loads((out / "table.json").read_text())
    assert summary["preset"] == "tiny" and summary["seeds"] == [1, 2]
    made = json.loads((out / "provenance.json").read_text())
    assert made["command"].startswith("crosscheck.py --preset tiny --seeds 1,2") and made["seeds"] == [1, 2]
    assert {"written_at_commit", "tree_dirty", "machine", "written", "inputs"} <= set(made)
    assert "decks/chute.in" in made["inputs"]
    for engine in ENGINES:
        for seed in ("1", "2"):
            run = summary["runs"][engine][seed]
            assert run["atoms_start"] == run["atoms_end"] == 600, (engine, seed)
            assert run["peak_normal_force_N"] > 0 and run["atom_steps_per_s"] > 0
    # one start per seed, read by every engine: the same balls at t = 0
    for seed in (1, 2):
        first = [_first_positions(out / f"seed_{seed}" / e / "dump.flow") for e in ENGINES]
        assert len(first[0]) == 600 and first[0] == first[1] == first[2]
    records = {e: json.loads((out / "seed_1" / e / "run.json").read_text()) for e in ENGINES}
    assert float(records["liggghts"]["variables"]["dt"]) == pytest.approx(
        float(records["lammps"]["variables"]["dt"].split()[-1]), rel=1e-12)
    assert records["lammps"]["variables"]["retard"] == "0"
    assert records["lammps_deck"]["variables"]["retard"] == "1"
    assert "speed liggghts / lammps" in proc.stdout


def _first_positions(dump):
    """id -> (x, y, z) of a dump's first frame, by the project's reader (either engine's dump)."""
    frame = next(iter_frames(dump))
    return {int(i): (x, y, z) for i, x, y, z in zip(frame["id"], frame["x"], frame["y"], frame["z"])}
