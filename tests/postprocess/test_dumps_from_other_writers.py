"""postprocess on dumps written by LAMMPS decks we did not write and by LIGGGHTS (issue 12).

The LAMMPS dumps are written in the test by tests/postprocess/pour_dumps.in (a
pour: an empty first frame, atoms inserted in waves) and
tests/postprocess/triclinic_dumps.in (every coordinate kind in a tilted box).
Each reading is compared with the same data read from one sorted text dump.
"""

import json
import random
import shutil

import numpy as np
import pytest
import zstandard

from postprocess.cli import main
from postprocess.io.dump import DumpFormatError, Trajectory, iter_frames
from workflows.engines.deck_runner import run_deck


@pytest.fixture(scope="module")
def pour(tmp_path_factory):
    out = tmp_path_factory.mktemp("pour")
    run_deck("tests/postprocess/pour_dumps.in", out)
    (out / "dump.txt.zst").write_bytes(zstandard.ZstdCompressor().compress((out / "dump.txt").read_bytes()))
    return out


@pytest.fixture(scope="module")
def triclinic(tmp_path_factory):
    out = tmp_path_factory.mktemp("triclinic")
    run_deck("tests/postprocess/triclinic_dumps.in", out)
    return out


def frames_of(paths):
    return list(Trajectory(paths))


def per_frame_files(pour):
    return sorted(pour.glob("dump*.frame"))    # name order: dump1000 before dump250


def run_cli(argv, capsys):
    code = main([str(a) for a in argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def runout_json(files, tmp_path, capsys, name="r.json"):
    out = tmp_path / name
    code, _, err = run_cli(["runout", *files, "--json", out], capsys)
    assert code == 0, err
    return json.loads(out.read_text()), err


# ---- case 1: frames in time order, whatever order the files come in ------------------

def test_per_frame_files_are_read_in_timestep_order(pour):
    names = [p.name for p in per_frame_files(pour)]
    assert names.index("dump1000.frame") < names.index("dump250.frame")    # what a glob gives
    steps = [f.timestep for f in frames_of(per_frame_files(pour))]
    assert steps == sorted(steps) and steps == [f.timestep for f in iter_frames(pour / "dump.txt")]


def test_shuffled_per_frame_files_give_the_one_file_numbers(pour, tmp_path, capsys):
    reference, _ = runout_json([pour / "dump.txt"], tmp_path, capsys, "one.json")
    files = per_frame_files(pour)
    for seed in range(3):
        random.Random(seed).shuffle(files)
        shuffled, _ = runout_json(files, tmp_path, capsys)
        assert shuffled == reference


def test_info_lists_files_in_the_order_read(pour, tmp_path, capsys):
    out = tmp_path / "info.json"
    code, text, err = run_cli(["info", *per_frame_files(pour), "--json", out], capsys)
    assert code == 0, err
    info = json.loads(out.read_text())
    assert info["files"] == [str(pour / f"dump{step}.frame") for step in range(0, 2501, 250)]
    assert text.index("dump250.frame") < text.index("dump1000.frame")
    assert info["frames"] == 11 and info["empty_frames"] == 1 and info["atoms_min"] == 0


def test_two_frames_at_one_timestep_name_both_files(pour, tmp_path, capsys):
    copy = tmp_path / "again500.frame"
    shutil.copy(pour / "dump500.frame", copy)
    code, _, err = run_cli(["info", pour / "dump500.frame", copy], capsys)
    assert code == 2
    assert err.strip() == f"postprocess: {pour / 'dump500.frame'} and {copy}: two frames at step 500"


def test_files_that_overlap_in_time_are_refused(pour):
    with pytest.raises(DumpFormatError) as error:
        frames_of([pour / "dump500.frame", pour / "dump.txt"])
    assert str(error.value) == (f"{pour / 'dump500.frame'} overlaps {pour / 'dump.txt'} in time: frame "
                                f"at step 500 comes after step 2500 (frames out of time order)")


def test_a_file_whose_frames_go_back_in_time_is_refused(tmp_path):
    path = tmp_path / "d.txt"
    path.write_text(frame_text(100, [(1, 0.5)], "id x") + frame_text(50, [(1, 0.5)], "id x"))
    with pytest.raises(DumpFormatError, match="d.txt: frame at step 50 comes after step 100"):
        frames_of([path])


# ---- case 2: empty frames in every format --------------------------------------------

@pytest.mark.parametrize("name", ["dump.txt", "dump.txt.gz", "dump.txt.zst", "dump.bin", "dump.atom"])
def test_the_empty_first_frame_is_read_in_every_format(pour, name):
    frames = list(iter_frames(pour / name))
    assert frames[0].timestep == 0 and frames[0].natoms == 0
    assert [f.natoms for f in frames] == [f.natoms for f in iter_frames(pour / "dump.txt")]
    assert frames[-1].natoms > frames[1].natoms > 0    # inserted in waves


@pytest.mark.parametrize("name", ["dump.txt.gz", "dump.txt.zst", "dump.bin"])
def test_every_format_equals_the_sorted_text_dump(pour, name):
    for frame, reference in zip(iter_frames(pour / name), iter_frames(pour / "dump.txt"), strict=True):
        assert frame.timestep == reference.timestep
        assert list(frame.columns) == list(reference.columns)
        for column, values in reference.columns.items():
            np.testing.assert_array_equal(frame[column], values)


# ---- case 3: no traceback ------------------------------------------------------------

@pytest.mark.parametrize("name", ["dump.bin", "dump.txt.gz", "dump.txt.zst"])
def test_runout_on_each_format_equals_the_text_result(pour, tmp_path, capsys, name):
    reference, _ = runout_json([pour / "dump.txt"], tmp_path, capsys, "one.json")
    result, _ = runout_json([pour / name], tmp_path, capsys)
    assert result == reference
    assert result["empty_frames"] == 1 and result["series"][0]["time"] == 250.0    # first frame with atoms


# ---- case 4: changing atom sets ------------------------------------------------------

def test_runout_on_a_pour_compares_the_atoms_present_in_both_frames(pour, tmp_path, capsys):
    frames = [f for f in iter_frames(pour / "dump.txt") if f.natoms]
    first, last = frames[0], frames[-1]
    common = np.intersect1d(first["id"], last["id"])
    result, err = runout_json([pour / "dump.txt"], tmp_path, capsys)
    assert (result["atoms_first"], result["atoms_last"], result["atoms_compared"]) \
        == (first.natoms, last.natoms, len(common)) and len(common) < last.natoms
    # the centres of mass of the same atoms, by hand
    def centre(frame, axis):
        keep = np.isin(frame["id"], common)
        return np.dot(frame["mass"][keep], frame[axis][keep]) / frame["mass"][keep].sum()
    assert result["L_cm"] == pytest.approx(abs(centre(last, "x") - centre(first, "x")), rel=1e-12)
    assert result["H_cm"] == pytest.approx(abs(centre(last, "z") - centre(first, "z")), rel=1e-12)
    assert result["body_count"] + result["runaway_count"] == len(common)
    assert err.strip().splitlines() == [
        f"postprocess: warning: runout: the atoms changed between the frames at steps "
        f"250 ({first.natoms} atoms) and 2500 ({last.natoms}); H_cm and L_cm use the "
        f"{len(common)} present in both, matched by id",
        "postprocess: warning: runout: stop_time is left out: E_k/E_p,i never fell below stop_ratio = "
        "0.0001 after its peak"]


def test_frames_with_no_atom_in_common_exit_2(tmp_path, capsys):
    text = "".join(frame_text(step, [(i, 1, float(i), 1.0, 0.0, 0.5)], "id type x y z radius")
                   for step, i in ((0, 1), (10, 2)))
    (tmp_path / "d.txt").write_text(text)
    code, _, err = run_cli(["runout", tmp_path / "d.txt", "--json", tmp_path / "o.json"], capsys)
    assert code == 2 and not (tmp_path / "o.json").exists()
    assert err.strip() == (f"postprocess: {tmp_path / 'd.txt'}: the compared frames at steps 0 and 10 "
                           f"have no atom in common")


# ---- case 5: duplicate column names (LIGGGHTS's layout) --------------------------------

LIGGGHTS_COLUMNS = "id type type x y z ix iy iz vx vy vz fx fy fz omegax omegay omegaz radius"


def frame_text(step, rows, columns, box="ff ff ff"):
    lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
             f"ITEM: BOX BOUNDS {box}", "0 10", "0 4", "0 6", f"ITEM: ATOMS {columns}"]
    return "\n".join(lines + [" ".join(str(v) for v in row) for row in rows]) + "\n"


def test_liggghts_layout_keeps_both_type_columns(tmp_path):
    rows = [(k, 1, 2, 0.1 * k, 1.0, 2.0, 0, 0, 0, 1.0, 0, -1.0) + (0,) * 6 + (0.002,) for k in (2, 1)]
    path = tmp_path / "dump1000.liggghts"
    path.write_text(frame_text(1000, rows, LIGGGHTS_COLUMNS))
    frame = next(iter_frames(path))
    assert list(frame.columns) == LIGGGHTS_COLUMNS.split()[:2] + ["type#2"] + LIGGGHTS_COLUMNS.split()[3:]
    np.testing.assert_array_equal(frame["type"], [1, 1])
    np.testing.assert_array_equal(frame["type#2"], [2, 2])
    np.testing.assert_array_equal(frame["x"], [0.1, 0.2])    # sorted by id
    assert frame.boundary == "ff ff ff"


def test_liggghts_per_frame_files_run_through_runout(tmp_path, capsys):
    files = []
    for step, x in ((25000, 0.0), (5000, 1.0), (10000, 2.0)):    # written as LIGGGHTS names them
        rows = [(k, 1, 1, x, 1.0, k - 0.1 * x, 0, 0, 0, 0, 0, 0) + (0,) * 6 + (0.5,) for k in (1, 2)]
        files.append(tmp_path / f"dump{step}.chute")
        files[-1].write_text(frame_text(step, rows, LIGGGHTS_COLUMNS))
    result, _ = runout_json(files, tmp_path, capsys)
    assert [row["time"] for row in result["series"]] == [5000.0, 10000.0, 25000.0]
    assert result["L_cm"] == pytest.approx(1.0) and result["H_cm"] == pytest.approx(0.1)


# ---- case 6: scaled and unwrapped coordinates --------------------------------------------

def test_dump_atom_scaled_coordinates_equal_the_real_ones(pour):
    for frame, reference in zip(iter_frames(pour / "dump.atom"), iter_frames(pour / "dump.txt"), strict=True):
        assert "xs" in frame.columns and "x" not in frame.columns
        assert frame.coordinate_source("x") == "xs"
        for axis, length in (("x", 10.0), ("y", 4.0), ("z", 12.0)):
            # dump atom writes %g: six significant digits of the fraction
            np.testing.assert_allclose(frame[axis], reference[axis], rtol=0, atol=1e-5 * length)


@pytest.mark.parametrize("name, source", [("scaled.txt", "xs"), ("unwrapped.txt", "xu"),
                                          ("scaled_unwrapped.txt", "xsu"), ("atom.txt", "xs")])
def test_triclinic_coordinates_from_every_kind(triclinic, name, source):
    real = next(iter_frames(triclinic / "real.txt"))
    unwrapped = next(iter_frames(triclinic / "unwrapped.txt"))
    frame = next(iter_frames(triclinic / name))
    assert frame.tilt is not None and frame.coordinate_source("x") == source
    reference = unwrapped if source.endswith("u") else real
    assert not np.allclose(unwrapped["x"], real["x"])    # some atoms crossed a face
    atol = 1e-5 * 16 if name == "atom.txt" else 1e-12 * 16
    for axis in ("x", "y", "z"):
        np.testing.assert_allclose(frame[axis], reference[axis], rtol=0, atol=atol)


def test_scaled_x_in_a_tilted_box_needs_the_other_scaled_columns(tmp_path):
    path = tmp_path / "d.txt"
    path.write_text(frame_text(0, [(1, 0.5)], "id xs", box="xy xz yz pp pp pp")
                    .replace("0 10\n0 4\n0 6", "0 12 2\n0 4 0\n0 6 0"))
    frame = next(iter_frames(path))
    with pytest.raises(KeyError, match="scaled 'xs' in a triclinic box needs the scaled 'ys' column too"):
        frame["x"]


def test_runout_on_dump_atom_names_the_missing_columns_once(pour, tmp_path, capsys):
    code, _, err = run_cli(["runout", pour / "dump.atom", "--json", tmp_path / "o.json"], capsys)
    assert code == 2
    assert err.strip() == (f"postprocess: {pour / 'dump.atom'}: frame at step 250: neither a mass nor a "
                           f"radius column; columns are id, type, xs, ys, zs")
