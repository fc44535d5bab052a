"""LIGGGHTS against LAMMPS and against analytic answers, on the pieces of the chute
cross-check: the contact law, the mesh bed, the dam's mesh force; and bad input to
decks/liggghts/chute.liggghts and its runner. `make test` installs liggghts first
(`make liggghts`)."""

import json
import math
import shutil
import subprocess

import numpy as np
import pytest

from postprocess.io.forcefile import read_force_file
from workflows.engines import liggghts_run
from workflows.geometry.chute_geometry import ChuteGeometry
from workflows.geometry.chute_mesh import write_meshes
from workflows.engines.deck_runner import PROJECT_ROOT, run_deck
from workflows.geometry.heap_meshes import main as heap_meshes

LIGGGHTS = shutil.which("liggghts")
if LIGGGHTS is None:
    raise RuntimeError("liggghts is not installed: `make test` installs it (make liggghts)")


def liggghts(deck, out, variables=None, check=True):
    """Run a LIGGGHTS deck from the project root; returns (exit code, output)."""
    out.mkdir(parents=True, exist_ok=True)
    cmd = [LIGGGHTS, "-in", deck, "-var", "out", str(out)]
    for name, value in (variables or {}).items():
        cmd += ["-var", name, str(value)]
    proc = subprocess.run(cmd, cwd=PROJECT_ROOT, capture_output=True, text=True, errors="replace", timeout=600)
    output = proc.stdout + proc.stderr
    if check:
        assert proc.returncode == 0 and "ERROR" not in output, output[-3000:]
    return proc.returncode, output


def values(path):
    return {k: float(v) for k, v in liggghts_run.read_values(path).items()}


def test_two_ball_collision_has_the_same_restitution_and_contact_time_in_both_engines(tmp_path):
    lammps = run_deck("decks/validation/collision_pair.in", tmp_path / "lammps").result()
    liggghts("decks/liggghts/validation/collision.liggghts", tmp_path / "liggghts")
    other = values(tmp_path / "liggghts" / "values.txt")
    for result in (lammps, other):
        assert result["e_measured"] == pytest.approx(result["e_analytic"], rel=1e-3)
        assert result["t_contact"] == pytest.approx(result["t_c_analytic"], rel=1e-3)
    assert other["e_measured"] == pytest.approx(lammps["e_measured"], rel=1e-3)
    assert other["t_contact"] == pytest.approx(lammps["t_contact"], rel=1e-3)
    # the analytic answer of the mass-proportional law itself (decks/include/mass_damping.in's eta_bb)
    m1, m2 = (4 / 3 * math.pi * r**3 * 3030 for r in (0.0025, 0.003))
    meff = m1 * m2 / (m1 + m2)
    gamma = 200.848855619071 / 2
    tc = math.pi / math.sqrt(100 / meff - gamma**2)
    assert lammps["t_c_analytic"] == pytest.approx(tc, rel=1e-9)
    assert lammps["e_analytic"] == pytest.approx(math.exp(-gamma * tc), rel=1e-9)


def test_balls_rest_at_the_same_height_on_the_mesh_bed_as_on_the_lammps_bed(tmp_path):
    geometry = ChuteGeometry.from_decks(40.0)
    info = write_meshes(tmp_path / "meshes", 40.0, None, 5e-5, 0.05)
    run_deck("decks/validation/bed_rest.in", tmp_path / "lammps")
    liggghts("decks/liggghts/validation/bed_rest.liggghts", tmp_path / "liggghts",
             {"meshes": tmp_path / "meshes"})
    r, mass = 0.0025, 4 / 3 * math.pi * 0.0025**3 * 3030
    rest = r - mass * 9.81 / 400
    heights = {}
    for engine in ("lammps", "liggghts"):
        rows = np.loadtxt(tmp_path / engine / "dump.rest", skiprows=9)
        assert rows[:, 0].tolist() == [1, 2, 3]
        heights[engine] = geometry.bed_distance(rows[:, 1], rows[:, 3])
    # incline (s = 0.8), transition (s = 1.745), run-out (s = 3.0)
    assert heights["lammps"] == pytest.approx(np.full(3, rest), abs=1e-9)
    assert heights["liggghts"][[0, 2]] == pytest.approx(np.full(2, rest), abs=1e-9)
    # on the arc the mesh's chord lies above the cylinder, by at most its sagitta
    assert 0 <= heights["liggghts"][1] - rest <= info["bed_max_deviation"] + 1e-9
    assert np.max(np.abs(heights["liggghts"] - heights["lammps"])) < 1e-4


def _run_out_speed(dump):
    """Speed of the ball in its last frames (on the run-out), from a dump.roll."""
    frames = [block.strip().splitlines() for block in dump.read_text().split("ITEM: TIMESTEP")[1:]]
    rows = np.array([[float(v) for v in frame[-1].split()] for frame in frames])
    assert rows[-1, 1] > ChuteGeometry.from_decks(40.0).x_start_of_runout + 0.5
    return float(np.mean(np.hypot(rows[-10:, 4], rows[-10:, 6])))


def test_a_ball_rolls_over_the_mesh_transition_as_over_the_cylinder(tmp_path):
    run_deck("decks/validation/bed_roll.in", tmp_path / "lammps")
    reference = _run_out_speed(tmp_path / "lammps" / "dump.roll")
    speeds = {}
    for tolerance in (1e-6, 5e-5):
        write_meshes(tmp_path / f"meshes_{tolerance}", 40.0, None, tolerance, 0.05)
        liggghts("decks/liggghts/validation/bed_roll.liggghts", tmp_path / f"liggghts_{tolerance}",
                 {"meshes": tmp_path / f"meshes_{tolerance}"})
        speeds[tolerance] = _run_out_speed(tmp_path / f"liggghts_{tolerance}" / "dump.roll")
    # rolling without slip from s = 0.5 m (a 0.805 m drop): v = sqrt(10/7 g h) = 3.359 m/s
    assert reference == pytest.approx(3.358, abs=0.002)
    # the default chords (workflows/engines/liggghts_run.py ARC_TOLERANCE) cost it under 0.05 %; 26 chords over 0.1 %
    assert speeds[1e-6] == pytest.approx(reference, rel=5e-4)
    assert speeds[5e-5] < reference * (1 - 1e-3)


def test_heap_against_the_mesh_dam_loads_it_with_its_downslope_weight(tmp_path):
    assert heap_meshes(["--out", str(tmp_path / "meshes")]) == 0
    liggghts("decks/liggghts/validation/plate_heap.liggghts", tmp_path / "out", {"meshes": tmp_path / "meshes"})
    result = values(tmp_path / "out" / "values.txt")
    mass = 6 * 6 * 4 * 4 / 3 * math.pi * 0.005**3 * 2650
    expected = mass * 9.81 * math.sin(math.radians(30))
    assert result["atoms"] == 144 and result["ke"] < 1e-10
    assert result["weight_component"] == pytest.approx(expected, rel=1e-9)
    assert result["plate_normal"] == pytest.approx(expected, rel=0.02)
    table = read_force_file(tmp_path / "out" / "forces.txt")
    assert table.columns == ["TimeStep", "time", "plate_fx", "plate_fy", "plate_fz"]
    assert table["plate_fx"][-1] == pytest.approx(expected, rel=0.02)


@pytest.mark.parametrize("variables,message", [
    ({"preset": "huge"}, "chute.liggghts: preset huge (must be tiny, small or paper)"),
    ({"angle": -10}, "ERROR: chute.liggghts: -var angle must be between 0 and 90 degrees, got -10"),
    ({"dam": 2}, "ERROR: chute.liggghts: -var dam must be 0 or 1, got 2"),
    ({"dt_factor": 0}, "ERROR: chute.liggghts: t_flow, kn_factor, wall_kn_factor, dt_factor, force_dt and "
                       "frame_dt must be > 0"),
])
def test_bad_input_to_the_liggghts_deck_stops_before_reading_anything(tmp_path, variables, message):
    code, output = liggghts("decks/liggghts/chute.liggghts", tmp_path / "out",
                            {"start_in": "none", **variables}, check=False)
    assert code != 0 and message in output
    assert "Reading data file" not in output
    if "preset" in variables:
        assert "Label wasn't found" in output


@pytest.fixture
def start_file(tmp_path):
    path = tmp_path / "start.data"
    path.write_text("LAMMPS data file\n\n2 atoms\n1 atom types\n\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\n"
                    "Atoms # sphere\n\n1 1 0.005 3030 0.5 0.5 0.5 0 0 0\n2 1 0.005 3030 0.6 0.5 0.5 0 0 0\n")
    return path


@pytest.mark.parametrize("variables,message", [
    ({"preset": "huge"}, "chute.liggghts: -var preset must be tiny, small or paper, got huge"),
    ({"angle": "-5"}, "chute.liggghts: -var angle must be between 0 and 90 degrees, got -5"),
    ({"angle": "steep"}, "-var angle must be a number, got 'steep'"),
    ({"dam": "2"}, "chute.liggghts: -var dam must be 0 or 1, got 2"),
    ({"start_in": "/nonexistent.data"}, "chute.liggghts: -var start_in /nonexistent.data: no such file"),
])
def test_runner_refuses_bad_input_before_writing(tmp_path, start_file, capsys, variables, message):
    argv = []
    for name, value in {"start_in": start_file, "out": tmp_path / "run", **variables}.items():
        argv += ["-var", name, str(value)]
    assert liggghts_run.main(argv) == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_runner_raises_the_start_file_to_the_deck_types(tmp_path, start_file):
    assert liggghts_run.start_with_types(start_file, tmp_path / "three.data") == 2
    text = (tmp_path / "three.data").read_text()
    assert "\n3 atom types\n" in text and text.replace("3 atom types", "1 atom types") == start_file.read_text()
    (tmp_path / "bad.data").write_text("2 atoms\n")
    with pytest.raises(liggghts_run.RunError, match="no 'atom types' line: not a LAMMPS data file"):
        liggghts_run.start_with_types(tmp_path / "bad.data", tmp_path / "x.data")


def test_runner_says_how_to_install_a_missing_liggghts(monkeypatch):
    monkeypatch.setattr(liggghts_run.shutil, "which", lambda name: None)
    with pytest.raises(liggghts_run.RunError, match=r"run `make liggghts`") as err:
        liggghts_run.liggghts_executable()
    assert err.value.code == 3


def test_runner_reads_the_deck_values_into_run_json_layout(tmp_path):
    (tmp_path / "values.txt").write_text("dt 1.5e-4\ncs_density 3030\n\n")
    assert liggghts_run.read_values(tmp_path / "values.txt") == {"dt": "1.5e-4", "cs_density": "3030"}
    assert json.loads(json.dumps(liggghts_run.read_values(tmp_path / "missing.txt"))) == {}
