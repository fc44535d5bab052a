"""The postprocess command line: results, exit codes, one-line errors, no partial outputs."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from postprocess.cli import main

ROOT = Path(__file__).resolve().parents[2]


def dump_text(frames, columns="id type x y z vx vy radius"):
    out = []
    for step, rows in frames:
        out += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
                "ITEM: BOX BOUNDS ff ff ff", "0 10", "0 10", "-0.5 0.5", f"ITEM: ATOMS {columns}"]
        out += [" ".join(str(v) for v in row) for row in rows]
    return "\n".join(out) + "\n"


@pytest.fixture
def runout_dump(tmp_path):
    path = tmp_path / "flow.txt"
    path.write_text(dump_text([(0, [(1, 1, 0, 2, 0, 0, 0, 0.5), (2, 1, 1, 2, 0, 0, 0, 0.5)]),
                               (100, [(1, 1, 4, 1, 0, 0, 0, 0.5), (2, 1, 5, 1, 0, 0, 0, 0.5)])]))
    return path


def test_info_prints_frames_atoms_columns_and_steps(runout_dump, capsys):
    assert main(["info", str(runout_dump)]) == 0
    text = capsys.readouterr().out
    assert "frames:    2" in text and "atoms:     2" in text
    assert "columns:   id type x y z vx vy radius" in text
    assert "timesteps: 0..100" in text


def test_runout_writes_json_csv_and_plot(runout_dump, tmp_path):
    out = tmp_path / "r.json"
    assert main(["runout", str(runout_dump), "--json", str(out), "--csv", str(tmp_path / "r.csv"),
                 "--plot", str(tmp_path / "r.png")]) == 0
    res = json.loads(out.read_text())
    assert res["mu_global"] == pytest.approx(1 / 4)  # H_cm = 1, L_cm = 4
    assert (tmp_path / "r.csv").read_text().startswith("timestep,time,front,ek_over_ep_initial")
    assert (tmp_path / "r.png").read_bytes()[:4] == b"\x89PNG"
    assert not list(tmp_path.glob(".*.tmp"))


def test_impact_cli_on_an_ave_time_file(tmp_path):
    path = tmp_path / "dam.txt"
    path.write_text("# Time-averaged data for fix dam\n# TimeStep v_fx v_fy v_fz\n"
                    "0 0 0 0\n100 -3 4 0\n200 -1 1 0\n")
    out = tmp_path / "impact.json"
    assert main(["impact", str(path), "--normal", "-1", "0", "0", "--dt", "1e-4", "--json", str(out),
                 "--plot", str(tmp_path / "f.png")]) == 0
    dam = json.loads(out.read_text())["obstacles"]["dam"]
    assert dam["peak_normal"] == 3.0 and dam["peak_shear"] == 4.0
    assert dam["time_of_peak"] == pytest.approx(0.01)
    assert dam["impulse_normal"] == pytest.approx(0.5 * 0.01 * 3 + 0.5 * 0.01 * 4)


def test_segregation_cli(tmp_path):
    rows = [(k + 1, 1, k % 10, 0.5 + (k // 10), 0, 0, 0, 0.25) for k in range(40)]
    rows += [(41 + k, 2, 2 * (k % 5), 5 + 2 * (k // 5), 0, 0, 0, 1.0) for k in range(20)]
    path = tmp_path / "deposit.txt"
    path.write_text(dump_text([(0, rows)]))
    out = tmp_path / "s.json"
    assert main(["segregation", str(path), "--json", str(out), "--plot", str(tmp_path / "l.png")]) == 0
    res = json.loads(out.read_text())
    assert res["gini_small"] > 0.5 > res["gini_large"]


def test_module_entry_point_runs(runout_dump):
    proc = subprocess.run([sys.executable, "-m", "postprocess", "info", str(runout_dump)],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and "frames:    2" in proc.stdout


GOOD_FORCE = "# TimeStep v_fx v_fy v_fz\n0 1 0 0\n10 2 0 0\n"


def bad_cases(tmp):
    truncated = tmp / "truncated.txt"
    truncated.write_text(dump_text([(0, [(1, 1, 0, 0, 0, 0, 0, 1), (2, 1, 1, 1, 0, 0, 0, 1)])])[:-12])
    nonnum = tmp / "nonnum.txt"
    nonnum.write_text(dump_text([(0, [(1, 1, "x1", 0, 0, 0, 0, 1)])]))
    empty = tmp / "empty.txt"
    empty.write_text("")
    noradius = tmp / "noradius.txt"
    noradius.write_text(dump_text([(0, [(1, 1, 0, 0, 0)])], columns="id type x y z"))
    later = tmp / "later_noradius.txt"
    later.write_text(dump_text([(10, [(1, 1, 0, 0, 0)])], columns="id type x y z"))
    good = tmp / "good.txt"
    good.write_text(dump_text([(0, [(1, 1, 0, 0, 0, 0, 0, 0.5), (2, 1, 1, 1, 0, 0, 0, 1)])]))
    mono = tmp / "mono.txt"
    mono.write_text(dump_text([(0, [(1, 1, 0, 0, 0, 0, 0, 1), (2, 1, 1, 1, 0, 0, 0, 1)])]))
    force = tmp / "force.txt"
    force.write_text(GOOD_FORCE)
    ragged = tmp / "ragged.txt"
    ragged.write_text("# TimeStep v_fx v_fy v_fz\n0 1 0\n")
    noheader = tmp / "noheader.txt"
    noheader.write_text("0 1 0 0\n")
    out = ["--json", str(tmp / "out.json")]
    n = ["--normal", "1", "0", "0"]
    return [
        ("missing file", ["runout", str(tmp / "nothere.txt")] + out, "nothere.txt: no such file"),
        ("truncated frame", ["runout", str(truncated)] + out, "truncated.txt:11: row has 2 values, the ATOMS header names 8"),
        ("non-numeric field", ["runout", str(nonnum)] + out, "nonnum.txt:10: 'x1' is not a number"),
        ("empty file", ["info", str(empty)], "empty.txt: empty file, no frames"),
        ("missing column", ["segregation", str(noradius)] + out,
         "noradius.txt: frame at step 0: no column 'radius'; columns are id, type, x, y, z"),
        ("mismatched files", ["runout", str(later), str(good)] + out,
         "later_noradius.txt: frame at step 10: neither a mass nor a radius column; "
         "columns are id, type, x, y, z"),
        ("same timestep in two files", ["runout", str(good), str(noradius)] + out,
         "good.txt and " + str(noradius) + ": two frames at step 0"),
        ("unknown option", ["runout", str(good), "--frobnicate"] + out, "unrecognized arguments: --frobnicate"),
        ("unknown analysis", ["fronts2", str(good)], "invalid choice: 'fronts2'"),
        ("one size only", ["segregation", str(mono)] + out, "all particles have the same radius"),
        ("zero normal", ["impact", str(force), "--normal", "0", "0", "0", "--dt", "1"] + out,
         "the plate normal must be a non-zero 3-vector"),
        ("no dt", ["impact", str(force)] + n + out, "force.txt: has TimeStep but no time column; give --dt"),
        ("two columns", ["impact", str(force), "--columns", "v_fx,v_fy", "--dt", "1"] + n + out,
         "columns must name three force components"),
        ("unknown column", ["impact", str(force), "--columns", "v_fx,v_fy,v_q", "--dt", "1"] + n + out,
         "force.txt: no column 'v_q'; columns are TimeStep, v_fx, v_fy, v_fz"),
        ("ragged force file", ["impact", str(ragged), "--dt", "1"] + n + out,
         "ragged.txt:2: 3 values, the header names 4 columns"),
        ("force file without header", ["impact", str(noheader), "--dt", "1"] + n + out,
         "noheader.txt:1: data before a '#' header naming the columns"),
        ("missing output folder", ["runout", str(good), "--json", str(tmp / "no" / "out.json")],
         "out.json: its folder does not exist"),
        ("bad parameter", ["runout", str(good), "--g", "-1"] + out, "g, dt, stop_ratio and density must be > 0"),
        ("bad body gap", ["runout", str(good), "--body-gap", "-0.1"] + out,
         "--body-gap: must be a number >= 0 or 'none', got '-0.1'"),
    ]




@pytest.mark.parametrize("index", range(19))
def test_bad_input_exits_2_with_one_line_and_no_output(tmp_path, capsys, index):
    name, argv, message = bad_cases(tmp_path)[index]
    assert main(argv) == 2, name
    err = capsys.readouterr().err.strip()
    assert message in err, f"{name}: {err}"
    assert len(err.splitlines()) == 1, f"{name}: {err}"
    assert "Traceback" not in err
    assert not (tmp_path / "out.json").exists()
    assert not list(tmp_path.glob(".*.tmp"))


def test_packing_cli_on_a_hexagonal_packing(tmp_path):
    import math

    rows, k = [], 0
    for j in range(12):
        for i in range(12):
            k += 1
            rows.append((k, 1, 2 * (i + 0.5 * (j % 2)), math.sqrt(3) * j, 0, 0, 0, 1.0))
    path = tmp_path / "hex.txt"
    path.write_text(dump_text([(0, rows)]))
    out = tmp_path / "p.json"
    assert main(["packing", str(path), "--json", str(out)]) == 0
    res = json.loads(out.read_text())
    inner = [c for c in res["compactness"] if c is not None]
    assert max(inner) == pytest.approx(math.pi / (2 * math.sqrt(3)), abs=1e-6)


def test_packing_cli_refuses_a_word_for_compactness(tmp_path, capsys):
    path = tmp_path / "d.txt"
    path.write_text(dump_text([(0, [(1, 1, 0, 0, 0, 0, 0, 1)])]))
    assert main(["packing", str(path), "--basal-compactness", "dense", "--json", str(tmp_path / "o.json")]) == 2
    assert "argument --basal-compactness: must be a number or 'measured', got 'dense'" in capsys.readouterr().err
    assert not (tmp_path / "o.json").exists()


def test_runout_frames_out_of_range(runout_dump, tmp_path, capsys):
    assert main(["runout", str(runout_dump), "--frames", "0", "5", "--json", str(tmp_path / "o.json")]) == 2
    assert "frame index 5 is out of range for 2 frames" in capsys.readouterr().err
    assert not (tmp_path / "o.json").exists()


def test_impact_from_per_atom_contact_columns_of_a_dump(tmp_path):
    frames = []
    for step, f in ((0, 0.0), (10, 2.0), (20, 1.0)):
        frames.append((step, [(1, 1, 0, 0, 0, -f, 0.5 * f, 0), (2, 1, 1, 0, 0, -f, 0, 0)]))
    path = tmp_path / "wall.txt"
    path.write_text(dump_text(frames, columns="id type x y z f_w[2] f_w[3] f_w[4]"))
    out = tmp_path / "i.json"
    assert main(["impact", str(path), "--dump", "--columns", "f_w[2],f_w[3],f_w[4]",
                 "--normal", "-1", "0", "0", "--dt", "0.1", "--json", str(out)]) == 0
    wall = json.loads(out.read_text())["obstacles"]["wall"]
    assert wall["peak_normal"] == 4.0 and wall["peak_shear"] == 1.0
    assert wall["time_of_peak"] == pytest.approx(1.0)
    assert wall["impulse_normal"] == pytest.approx(0.5 * 1 * 4 + 0.5 * 1 * 6)
