"""Malformed and unusual text dumps: each row checked whatever the thread count, ids, compression.

The property tests write random frames, insert or remove one value in one
random row, and expect refusal naming exactly that row's line, with 1, 2
and 4 parser threads (each thread's share made as small as one line, so
every split point is exercised); unmodified, every thread count gives the
same arrays as the numbers written.
"""

import bz2
import gzip
import lzma

import numpy as np
import pytest
import zstandard
from hypothesis import given, settings
from hypothesis import strategies as st

import postprocess.io.fastparse as fastparse
from postprocess.cli import main
from postprocess.io.dump import DumpFormatError, iter_frames

HEADER_LINES = 9    # TIMESTEP, step, NUMBER OF ATOMS, count, BOX BOUNDS, 3 bounds, ATOMS
THREADS = (1, 2, 4)


@pytest.fixture(autouse=True)
def one_line_per_thread_share(monkeypatch):
    monkeypatch.setattr(fastparse, "MIN_PART_BYTES", 1)


def frame_lines(step, rows, names):
    return ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
            "ITEM: BOX BOUNDS ff ff ff", "0 1", "0 1", "0 1", "ITEM: ATOMS " + " ".join(names)] + \
        [" ".join(row) for row in rows]


@st.composite
def dumps(draw):
    """Frames of random numbers as text rows, with ids 1..n in a random order."""
    ncols = draw(st.integers(2, 6))
    names = ["id"] + [f"c_{k}" for k in range(1, ncols)]
    frames = []
    for step in range(draw(st.integers(1, 3))):
        n = draw(st.integers(1, 40))
        ids = draw(st.permutations(range(1, n + 1)))
        values = draw(st.lists(st.lists(st.floats(allow_nan=False, allow_infinity=False, width=64),
                                        min_size=ncols - 1, max_size=ncols - 1), min_size=n, max_size=n))
        frames.append((step * 10, [[str(i)] + [repr(v) for v in row] for i, row in zip(ids, values)]))
    return names, frames


def write(path, names, frames):
    lines = [line for step, rows in frames for line in frame_lines(step, rows, names)]
    path.write_text("\n".join(lines) + "\n")


def row_line(frames, frame, row):
    """The 1-based line of row ``row`` of frame ``frame``."""
    return sum(HEADER_LINES + len(rows) for _, rows in frames[:frame]) + HEADER_LINES + row + 1


@settings(max_examples=150, deadline=None)
@given(dump=dumps(), data=st.data())
def test_one_value_more_or_less_in_any_row_is_refused_at_its_line(tmp_path_factory, dump, data):
    names, frames = dump
    k = data.draw(st.integers(0, len(frames) - 1))
    row = data.draw(st.integers(0, len(frames[k][1]) - 1))
    bad = list(frames[k][1][row])
    if data.draw(st.booleans()):
        bad.insert(data.draw(st.integers(0, len(bad))), "0.5")
    else:
        del bad[data.draw(st.integers(0, len(bad) - 1))]
    frames = [(s, list(rows)) for s, rows in frames]
    frames[k][1][row] = bad
    path = tmp_path_factory.mktemp("rows") / "bad.txt"
    write(path, names, frames)
    line = row_line(frames, k, row)
    for threads in THREADS:
        with pytest.raises(DumpFormatError) as error:
            list(iter_frames(path, threads=threads))
        assert f"bad.txt:{line}: row has {len(bad)} values, the ATOMS header names {len(names)}" \
            in str(error.value), threads


@settings(max_examples=100, deadline=None)
@given(dump=dumps())
def test_every_thread_count_reads_the_numbers_written(tmp_path_factory, dump):
    names, frames = dump
    path = tmp_path_factory.mktemp("rows") / "good.txt"
    write(path, names, frames)
    for threads in THREADS:
        read = list(iter_frames(path, threads=threads))
        assert [f.timestep for f in read] == [s for s, _ in frames]
        for frame, (_, rows) in zip(read, frames):
            table = np.array([[float(v) for v in row] for row in rows])
            table = table[np.argsort(table[:, 0])]
            for k, name in enumerate(names):
                np.testing.assert_array_equal(frame[name], table[:, k])


def big_frame(n=4000, extra_rows=(), short_rows=()):
    rows = []
    for i in range(1, n + 1):
        row = [str(i), "1", f"{0.25 * (i % 7)}", f"{0.5 + 1e-3 * i}", "0"]
        if i - 1 in extra_rows:
            row.append("0.241936")
        if i - 1 in short_rows:
            row.pop()
        rows.append(row)
    return rows


@pytest.mark.parametrize("threads", THREADS)
def test_surplus_values_in_the_first_rows_are_refused_on_every_thread_count(tmp_path, threads):
    path = tmp_path / "surplus.txt"
    path.write_text("\n".join(frame_lines(0, big_frame(extra_rows=range(0, 2000)), "id type x y z".split()))
                    + "\n")
    with pytest.raises(DumpFormatError, match=r"surplus.txt:10: row has 6 values, the ATOMS header names 5 "
                                              r"\(id type x y z\); frame at step 0"):
        list(iter_frames(path, threads=threads))


@pytest.mark.parametrize("threads", THREADS)
def test_a_short_row_then_a_long_one_is_refused_at_the_short_one(tmp_path, threads):
    path = tmp_path / "shifted.txt"
    path.write_text("\n".join(frame_lines(0, big_frame(short_rows=[32], extra_rows=[3000]),
                                          "id type x y z".split())) + "\n")
    with pytest.raises(DumpFormatError, match=r"shifted.txt:42: row has 4 values, the ATOMS header names 5"):
        list(iter_frames(path, threads=threads))


def test_the_cli_refuses_a_bad_row_with_exit_2_naming_its_line(tmp_path, capsys):
    path = tmp_path / "surplus.txt"
    path.write_text("\n".join(frame_lines(0, big_frame(extra_rows=[5]), "id type x y z".split())) + "\n")
    assert main(["info", str(path)]) == 2
    assert capsys.readouterr().err.strip() == (
        f"postprocess: {path}:15: row has 6 values, the ATOMS header names 5 (id type x y z); frame at step 0")


def test_fewer_rows_than_the_atom_count_names_the_rows_found(tmp_path):
    path = tmp_path / "few.txt"
    lines = frame_lines(0, big_frame(5), "id type x y z".split())
    lines[3] = "6"
    path.write_text("\n".join(lines + frame_lines(10, big_frame(5), "id type x y z".split())) + "\n")
    with pytest.raises(DumpFormatError, match=r"few.txt:15: the frame at step 0 has 5 rows, its NUMBER OF "
                                              r"ATOMS says 6"):
        list(iter_frames(path))


def test_more_rows_than_the_atom_count_are_named(tmp_path):
    path = tmp_path / "many.txt"
    lines = frame_lines(0, big_frame(5), "id type x y z".split())
    lines[3] = "4"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(DumpFormatError, match=r"many.txt:14: expected 'ITEM: TIMESTEP', found '5 1 1.25 "
                                              r"0.505 0' \(the frame at step 0 has more rows than its "
                                              r"NUMBER OF ATOMS, 4\)"):
        list(iter_frames(path))


# ---- ids ---------------------------------------------------------------------------------

@pytest.mark.parametrize("ids, message", [
    ((3, 1, 1), "id 1 appears 2 times"),
    ((1, 2, 2), "id 2 appears 2 times"),      # sorted: the in-order path
    ((2, 5, 2, 7), "id 2 appears 2 times"),   # not a range
    ((1, 1.5, 3), "id 1.5 is not a whole number"),
])
def test_a_repeated_or_fractional_id_names_the_id_the_frame_and_the_file(tmp_path, capsys, ids, message):
    path = tmp_path / "dup.txt"
    rows = [[str(i), "1", "0.5", "0.5", "0"] for i in ids]
    good = frame_lines(0, [[str(i), "1", "0.5", "0.5", "0"] for i in range(1, 4)], "id type x y z".split())
    path.write_text("\n".join(good + frame_lines(10, rows, "id type x y z".split())) + "\n")
    expected = f"{path}:22: frame at step 10: {message}"
    with pytest.raises(DumpFormatError) as error:
        list(iter_frames(path))
    assert str(error.value) == expected
    assert main(["info", str(path)]) == 2
    assert capsys.readouterr().err.strip() == f"postprocess: {expected}"


# ---- compression and files that are not dumps --------------------------------------------

DUMP = "\n".join(frame_lines(0, big_frame(50), "id type x y z".split()) +
                 frame_lines(5, big_frame(60), "id type x y z".split())) + "\n"
COMPRESSORS = {"gzip": gzip.compress, "bzip2": bz2.compress, "xz": lzma.compress,
               "zstd": lambda data: zstandard.ZstdCompressor().compress(data)}


@pytest.mark.parametrize("kind", sorted(COMPRESSORS))
@pytest.mark.parametrize("name", ["dump.txt", "dump.compressed"])
def test_compressed_dumps_read_by_content_like_plain_text(tmp_path, kind, name):
    plain = tmp_path / "plain.txt"
    plain.write_text(DUMP)
    packed = tmp_path / name
    packed.write_bytes(COMPRESSORS[kind](DUMP.encode()))
    expected = list(iter_frames(plain))
    read = list(iter_frames(packed))
    assert [f.timestep for f in read] == [0, 5]
    for a, b in zip(read, expected):
        for column in b.columns:
            np.testing.assert_array_equal(a[column], b[column])


@pytest.mark.parametrize("blob, shown", [
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "89 50 4e 47 0d 0a 1a 0a"),
    (bz2.compress(b"\x00\x01\x02\x03binary inside" * 10), "00 01 02 03 62 69 6e 61"),
    (b"\x7fELF\x02\x01\x01\x00" + bytes(64), "7f 45 4c 46 02 01 01 00"),
])
def test_a_binary_file_is_named_by_its_first_bytes_in_one_printable_line(tmp_path, capsys, blob, shown):
    path = tmp_path / "thing.txt"
    path.write_bytes(blob)
    with pytest.raises(DumpFormatError) as error:
        list(iter_frames(path))
    message = str(error.value)
    assert message.startswith(f"{path}: not a LAMMPS text dump") and message.endswith(f"starts with bytes {shown}")
    assert message.isprintable()
    assert main(["runout", str(path), "--json", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.strip().isprintable() and shown in err


def test_a_corrupt_compressed_stream_is_one_printable_line(tmp_path):
    path = tmp_path / "cut.txt.bz2"
    path.write_bytes(bz2.compress(DUMP.encode())[:200])
    with pytest.raises(DumpFormatError) as error:
        list(iter_frames(path))
    assert str(error.value).isprintable()
    assert f"{path}:" in str(error.value) or "cannot decompress its bzip2 data" in str(error.value)


def test_a_force_file_error_is_one_printable_line(tmp_path):
    from postprocess.io.forcefile import ForceFileError, read_force_file

    path = tmp_path / "forces.txt"
    path.write_text("# TimeStep v_fx\n1 \x1b[31m\n")
    with pytest.raises(ForceFileError) as error:
        read_force_file(path)
    assert str(error.value) == f"{path}:2: '\\x1b[31m' is not a number"


def test_control_characters_in_a_bad_line_are_escaped(tmp_path):
    path = tmp_path / "ctl.txt"
    lines = frame_lines(0, big_frame(3), "id type x y z".split())
    lines[1] = "1\x1b[31m2"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(DumpFormatError) as error:
        list(iter_frames(path))
    assert str(error.value) == f"{path}:2: expected a timestep, found '1\\x1b[31m2'"


# ---- text columns ------------------------------------------------------------------------

def test_text_columns_are_kept_as_strings_and_numbers_are_unaffected(tmp_path, capsys):
    path = tmp_path / "element.txt"
    rows = [[str(i), "1", el, f"{0.1 * i}", "0.5", "0"] for i, el in zip((3, 1, 2), ("C", "O", "Fe"))]
    path.write_text("\n".join(frame_lines(0, rows, "id type element x y z".split())) + "\n")
    (frame,) = iter_frames(path)
    assert list(frame.columns) == ["id", "type", "x", "y", "z"] and list(frame.text) == ["element"]
    assert frame["element"].tolist() == ["O", "Fe", "C"]    # sorted by id with the rest
    np.testing.assert_array_equal(frame["x"], [0.1, 0.2, 0.30000000000000004])
    assert main(["info", str(path)]) == 0
    assert "text:      element" in capsys.readouterr().out.splitlines()


def test_a_column_numeric_in_one_frame_and_text_in_another_is_named(tmp_path):
    rows = [[str(i), "1", "0.5", "0.5"] for i in range(1, 4)]
    labelled = [[str(i), "big" if i == 2 else "1", "0.5", "0.5"] for i in range(1, 4)]
    names = "id type x y".split()
    path = tmp_path / "mixed.txt"
    path.write_text("\n".join(frame_lines(0, rows, names) + frame_lines(5, labelled, names)) + "\n")
    with pytest.raises(DumpFormatError, match=r"mixed.txt:23: column 'type' holds numbers in the frames before "
                                              r"and text \('big'\) in the frame at step 5"):
        list(iter_frames(path))
    path.write_text("\n".join(frame_lines(0, labelled, names) + frame_lines(5, rows, names)) + "\n")
    with pytest.raises(DumpFormatError, match=r"mixed.txt:22: column 'type' holds text in the frames before "
                                              r"and numbers in the frame at step 5"):
        list(iter_frames(path))


def test_a_non_number_in_a_coordinate_is_a_bad_row_not_a_text_column(tmp_path):
    rows = [[str(i), "1", "0.5x" if i == 2 else "0.5", "0.5"] for i in range(1, 4)]
    path = tmp_path / "typo.txt"
    path.write_text("\n".join(frame_lines(0, rows, "id type x y".split())) + "\n")
    with pytest.raises(DumpFormatError, match=r"typo.txt:11: '0.5x' is not a number \(column 'x'\); "
                                              r"frame at step 0"):
        list(iter_frames(path))
