"""Dumps of a periodic box that atoms cross, with and without image flags, and a run split by a restart.

tests/postprocess/periodic_crossing.in moves every atom at one velocity
(1, 0.25, 0) with no force for 1000 steps of 0.01: the centre of mass moves
exactly 10 along x and 2.5 along y, through a box 4 wide that is periodic
in x and y, so every atom crosses the x boundary more than once.
"""

import json

import numpy as np
import pytest

from postprocess.analysis import FrameError
from postprocess.cli import main
from postprocess.io.dump import DumpFormatError, RepeatedFrameWarning, Trajectory, iter_frames
from postprocess.io.dump_frame import WrappedCoordinatesError
from postprocess.runout import Runout
from workflows.engines.deck_runner import run_deck

TRAVEL_X = 10.0    # speed 1 for 1000 steps of 0.01


@pytest.fixture(scope="module")
def crossing(tmp_path_factory):
    out = tmp_path_factory.mktemp("crossing")
    run_deck("tests/postprocess/periodic_crossing.in", out)
    return out


def runout_cli(args, tmp_path, capsys):
    out = tmp_path / "r.json"
    code = main(["runout", *map(str, args), "--json", str(out)])
    err = capsys.readouterr().err
    return code, (json.loads(out.read_text()) if code == 0 else None), err


@pytest.mark.parametrize("name", ["dump.imaged", "dump.unwrapped", "dump.element"])
def test_runout_across_a_periodic_boundary_is_the_true_travel(crossing, tmp_path, capsys, name):
    code, result, err = runout_cli([crossing / name], tmp_path, capsys)
    assert code == 0, err
    assert result["L_cm"] == pytest.approx(TRAVEL_X, rel=1e-12)
    assert result["H_cm"] == 0.0 and result["mu_global"] == 0.0


def test_image_flags_give_the_unwrapped_positions_lammps_writes(crossing):
    for imaged, unwrapped in zip(iter_frames(crossing / "dump.imaged"), iter_frames(crossing / "dump.unwrapped")):
        for axis in "xyz":
            np.testing.assert_allclose(imaged.unwrapped(axis), unwrapped[axis], rtol=0, atol=1e-12)
    assert np.any(imaged["ix"] != 0)


def test_a_periodic_axis_with_nothing_to_unwrap_by_is_refused_naming_it(crossing, tmp_path, capsys):
    path = crossing / "dump.wrapped"
    code, _, err = runout_cli([path], tmp_path, capsys)
    assert code == 2 and not (tmp_path / "r.json").exists()
    assert err.strip() == (
        f"postprocess: {path}: frame at step 0: the box is periodic in x and the dump has neither 'xu', 'xsu' "
        f"nor the image flag 'ix': positions compared between frames would jump where atoms cross the "
        f"boundary (dump xu or ix; --allow-wrapped, allow_wrapped=True, uses 'x' as it is)")
    with pytest.raises(FrameError, match="frame at step 0: the box is periodic in x"):
        Runout().run(iter_frames(path))
    with pytest.raises(WrappedCoordinatesError, match="the box is periodic in x"):
        next(iter(iter_frames(path))).unwrapped("x")


def test_allow_wrapped_compares_wrapped_positions_with_one_warning(crossing, tmp_path, capsys):
    code, result, err = runout_cli([crossing / "dump.wrapped", "--allow-wrapped"], tmp_path, capsys)
    assert code == 0
    first, last = (f for k, f in enumerate(iter_frames(crossing / "dump.wrapped")) if k in (0, 10))
    assert result["L_cm"] == pytest.approx(abs(last["x"].mean() - first["x"].mean()), rel=1e-12)
    assert result["L_cm"] < 4.0    # the wrapped answer: not the true travel
    warnings = [line for line in err.splitlines() if "comparing wrapped positions as asked" in line]
    assert len(warnings) == 1 and "periodic in x" in warnings[0]


def test_triclinic_image_flags_unwrap_like_lammps(tmp_path):
    run_deck("tests/postprocess/triclinic_dumps.in", tmp_path)
    (imaged,), (unwrapped,) = iter_frames(tmp_path / "imaged.txt"), iter_frames(tmp_path / "unwrapped.txt")
    (scaled,) = iter_frames(tmp_path / "scaled_unwrapped.txt")
    assert np.any(imaged["iy"] != 0) and np.any(imaged["iz"] != 0)
    for axis in "xyz":
        np.testing.assert_allclose(imaged.unwrapped(axis), unwrapped[axis], rtol=0, atol=1e-9)
        np.testing.assert_allclose(scaled.unwrapped(axis), unwrapped[axis], rtol=0, atol=1e-9)


def test_one_frame_is_refused_with_the_reason(crossing, tmp_path, capsys):
    one = tmp_path / "one.txt"
    text = (crossing / "dump.imaged").read_text()
    one.write_text(text[:text.index("ITEM: TIMESTEP", 1)])
    code, _, err = runout_cli([one], tmp_path, capsys)
    assert code == 2
    assert err.strip() == f"postprocess: {one}: runout compares two frames; the input has 1 frame with atoms"


def test_the_text_column_is_kept(crossing):
    frame = next(iter(iter_frames(crossing / "dump.element")))
    assert list(frame.text) == ["element"] and set(frame["element"]) == {"C"}
    assert "element" not in frame.columns


def test_a_run_continued_from_a_restart_reads_its_repeated_step_once(crossing, tmp_path, capsys):
    # LAMMPS maps atoms that left the box back in at read_restart: the repeated step's y and iy
    # differ for those atoms, its unwrapped positions do not
    first = list(iter_frames(crossing / "dump.first"))[-1]
    second = next(iter(iter_frames(crossing / "dump.second")))
    assert first.timestep == second.timestep == 500
    assert not np.array_equal(first["iy"], second["iy"])
    with pytest.warns(RepeatedFrameWarning, match=r"dump.first and .*dump.second: the frame at step 500 is "
                                                  r"written twice with the same content"):
        steps = [f.timestep for f in Trajectory([crossing / "dump.second", crossing / "dump.first"])]
    assert steps == list(range(0, 1001, 100))
    split = runout_cli([crossing / "dump.first", crossing / "dump.second"], tmp_path, capsys)
    whole = runout_cli([crossing / "dump.imaged"], tmp_path, capsys)
    assert split[0] == whole[0] == 0
    assert split[1]["L_cm"] == pytest.approx(whole[1]["L_cm"], rel=1e-12)
    assert [r["timestep"] for r in split[1]["series"]] == [r["timestep"] for r in whole[1]["series"]]


def test_a_repeated_step_with_other_content_names_both_files(crossing, tmp_path):
    changed = tmp_path / "dump.second"
    lines = (crossing / "dump.second").read_text().splitlines()
    row = lines[9].split()
    row[5] = repr(float(row[5]) + 1e-6)    # one atom's y at the repeated step
    lines[9] = " ".join(row)
    changed.write_text("\n".join(lines) + "\n")
    with pytest.raises(DumpFormatError, match=r"dump.first and .*dump.second: two frames at step 500 with "
                                              r"different content"):
        list(Trajectory([crossing / "dump.first", changed]))
