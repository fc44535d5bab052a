"""postprocess.dump on small synthetic dumps with known contents."""

import gzip

import numpy as np
import pytest

from postprocess.dump import DumpFormatError, iter_frames, read_last


def frame_text(step, rows, columns="id type x y"):
    lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
             "ITEM: BOX BOUNDS pp pp ff", "0 1", "0 2", "-0.5 0.5", f"ITEM: ATOMS {columns}"]
    lines += [" ".join(str(v) for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def test_changing_atom_count_unsorted_ids_float64(tmp_path):
    path = tmp_path / "d.txt"
    path.write_text(frame_text(0, [(2, 1, 0.5, 0.25), (1, 1, 0.1, 0.2)])
                    + frame_text(100, [(3, 1, 0.123456789012345678, 1), (1, 1, 0, 0), (2, 2, 1, 1)]))
    frames = list(iter_frames(path))
    assert [f.timestep for f in frames] == [0, 100]
    assert [f.natoms for f in frames] == [2, 3]
    np.testing.assert_array_equal(frames[0]["id"], [1, 2])
    np.testing.assert_array_equal(frames[0]["x"], [0.1, 0.5])
    assert frames[1]["x"].dtype == np.float64
    assert frames[1]["x"][2] == 0.123456789012345678
    np.testing.assert_array_equal(frames[1].box, [[0, 1], [0, 2], [-0.5, 0.5]])
    assert frames[1].boundary == "pp pp ff"


def test_gzip_matches_plain(tmp_path):
    text = frame_text(5, [(1, 1, 0.3, 0.4)])
    (tmp_path / "d.txt").write_text(text)
    with gzip.open(tmp_path / "d.txt.gz", "wt") as fh:
        fh.write(text)
    assert read_last(tmp_path / "d.txt.gz").columns.keys() == read_last(tmp_path / "d.txt").columns.keys()
    assert read_last(tmp_path / "d.txt.gz")["y"][0] == 0.4


def test_truncated_frame_names_file_and_line(tmp_path):
    path = tmp_path / "cut.txt"
    path.write_text(frame_text(0, [(1, 1, 0.1, 0.2), (2, 1, 0.3, 0.4)]).rsplit("\n", 2)[0] + "\n")
    with pytest.raises(DumpFormatError, match=r"cut.txt:11: frame at step 0 has 4 values, expected 2 x 4"):
        list(iter_frames(path))


def test_not_a_dump(tmp_path):
    path = tmp_path / "log.txt"
    path.write_text("LAMMPS (22 Jul 2025)\n")
    with pytest.raises(DumpFormatError, match="log.txt:1: expected 'ITEM: TIMESTEP'"):
        read_last(path)
