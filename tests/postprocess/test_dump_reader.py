"""postprocess.io.dump against dumps with known contents, LAMMPS's own output and binary2txt."""

import gzip
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import zstandard

import postprocess.io.dump as dump
import postprocess.io.dump_text as dump_text
from postprocess.io.dump import DumpFormatError, iter_frames, read_last

ROOT = Path(__file__).resolve().parents[2]


def frame_text(step, rows, columns="id type x y", box="pp pp ff"):
    lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
             f"ITEM: BOX BOUNDS {box}", "0 1", "0 2", "-0.5 0.5", f"ITEM: ATOMS {columns}"]
    lines += [" ".join(repr(float(v)) if isinstance(v, (float, np.floating)) else str(v) for v in row)
              + " " for row in rows]
    return "\n".join(lines) + "\n"


def random_frames(rng, nframes=4):
    frames = []
    for step in range(nframes):
        n = int(rng.integers(1, 300))
        ids = rng.permutation(np.arange(1, n + 1))
        data = rng.normal(size=(n, 3)) * 10.0 ** rng.integers(-8, 8, size=(n, 3))
        frames.append((step * 100, ids, data))
    return frames


def write_text(path, frames):
    text = "".join(frame_text(step, [(i, 1, *row) for i, row in zip(ids, data)],
                              columns="id type x y z")
                   for step, ids, data in frames)
    if path.suffix == ".gz":
        with gzip.open(path, "wt") as fh:
            fh.write(text)
    elif path.suffix == ".zst":
        path.write_bytes(zstandard.ZstdCompressor().compress(text.encode()))
    else:
        path.write_text(text)


@pytest.mark.parametrize("suffix", [".txt", ".gz", ".zst"])
def test_round_trip_of_written_frames(tmp_path, suffix, monkeypatch):
    # a tiny refill size makes numbers straddle chunk boundaries
    monkeypatch.setattr(dump_text, "CHUNK", 97)
    rng = np.random.default_rng(7)
    frames = random_frames(rng)
    path = tmp_path / f"d{suffix}"
    write_text(path, frames)
    read = list(iter_frames(path))
    assert [f.timestep for f in read] == [s for s, _, _ in frames]
    for frame, (_, ids, data) in zip(read, frames):
        order = np.argsort(ids)
        np.testing.assert_array_equal(frame["id"], ids[order])
        for k, c in enumerate("xyz"):
            np.testing.assert_array_equal(frame[c], data[order, k])  # float64, bit-exact
            assert frame[c].dtype == np.float64


def test_changing_atom_count_and_box(tmp_path):
    path = tmp_path / "d.txt"
    path.write_text(frame_text(0, [(2, 1, 0.5, 0.25), (1, 1, 0.1, 0.2)])
                    + frame_text(100, [(3, 1, 0.123456789012345678, 1), (1, 1, 0, 0), (2, 2, 1, 1)]))
    frames = list(iter_frames(path))
    assert [f.natoms for f in frames] == [2, 3]
    np.testing.assert_array_equal(frames[0]["x"], [0.1, 0.5])
    assert frames[1]["x"][2] == 0.123456789012345678
    np.testing.assert_array_equal(frames[1].box, [[0, 1], [0, 2], [-0.5, 0.5]])
    assert frames[1].boundary == "pp pp ff"


def lammps_dumps(tmp_path):
    """A text and a binary dump of the same frames, written by LAMMPS itself."""
    deck = tmp_path / "in.dumps"
    deck.write_text(f"""
units si
atom_style sphere
boundary p p f
region box block 0 0.1 0 0.1 0 0.1
create_box 1 box
create_atoms 1 random 300 9187 NULL overlap 0.004 maxtry 50
set type 1 diameter 0.004 density 2650
velocity all create 1e-3 4928 loop geom
pair_style granular
pair_coeff * * hooke 1e4 0.5 tangential linear_history 2e3 0 0.5
comm_modify vel yes
fix grav all gravity 9.81 vector 0 0 -1
fix wall all wall/gran granular hooke 1e4 0.5 tangential linear_history 2e3 0 0.5 zplane 0 NULL
fix integrate all nve/sphere
timestep 1e-5
dump t all custom 50 {tmp_path}/d.txt id type x y z vx vy vz radius
dump_modify t format float %.17g
dump b all custom 50 {tmp_path}/d.bin id type x y z vx vy vz radius
run 200
""")
    from workflows.engines.lammps_env import executable

    proc = subprocess.run([executable("lmp"), "-in", str(deck), "-log", "none"], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-2000:]
    return tmp_path / "d.txt", tmp_path / "d.bin"


def test_binary_equals_lammps_text_and_binary2txt(tmp_path):
    text, binary = lammps_dumps(tmp_path)
    tool = Path(sys.prefix) / "lib" / "python3.11" / "site-packages" / "lammps" / "binary2txt"
    env = {"LD_LIBRARY_PATH": str(Path(sys.prefix) / "lib")}
    proc = subprocess.run([str(tool), str(binary)], capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    oracle = list(iter_frames(Path(str(binary) + ".txt")))
    from_binary = list(iter_frames(binary))
    from_text = list(iter_frames(text))
    assert [f.timestep for f in from_binary] == [0, 50, 100, 150, 200]
    assert len(from_binary) == len(oracle) == len(from_text)
    for b, o, t in zip(from_binary, oracle, from_text):
        assert b.timestep == o.timestep == t.timestep
        assert list(b.columns) == list(t.columns) == ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius"]
        np.testing.assert_array_equal(b.box, t.box)
        assert b.boundary == t.boundary == "pp pp ff"
        for c in b.columns:
            np.testing.assert_array_equal(b[c], t[c])          # %.17g text is exact
            np.testing.assert_allclose(b[c], o[c], rtol=5e-6)  # binary2txt prints %g: 6 digits


def test_lammps_default_format_text_dump(tmp_path):
    text, _ = lammps_dumps(tmp_path)
    last = read_last(text)
    assert last.natoms == 300 and last.timestep == 200
    assert np.all(np.diff(last["id"]) > 0)


def test_universe_adapter_holds_every_frame(tmp_path):
    text, _ = lammps_dumps(tmp_path)
    universe = dump.to_universe(text)
    assert len(universe.trajectory) == 5 and universe.atoms.n_atoms == 300
    universe.trajectory[-1]
    np.testing.assert_allclose(universe.atoms.positions[:, 0], read_last(text)["x"], rtol=1e-6)


def test_universe_adapter_refuses_changing_counts(tmp_path):
    path = tmp_path / "d.txt"
    path.write_text(frame_text(0, [(1, 1, 0.5, 0.25)], columns="id type x y")
                    .replace("id type x y", "id type x y z").replace("0.25 ", "0.25 0 ")
                    + frame_text(1, [(1, 1, 0.5, 0.25, 0), (2, 1, 0, 0, 0)], columns="id type x y z"))
    with pytest.raises(DumpFormatError, match=r"atom count changes between frames \(\[1, 2\]\)"):
        dump.to_universe(path)


BAD_TEXT = [
    ("truncated frame", frame_text(0, [(1, 1, 0.1, 0.2), (2, 1, 0.3, 0.4)]).rsplit("\n", 2)[0] + "\n",
     r"cut.txt:11: file ends inside the frame at step 0, after 1 of its 2 rows"),
    ("non-numeric field", frame_text(0, [(1, 1, "abc", 0.2)]), r"cut.txt:10: 'abc' is not a number \(column 'x'\)"),
    ("ends in header", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n", r"cut.txt:4: file ends inside a frame"),
    ("not a dump", "LAMMPS (22 Jul 2025)\n", r"cut.txt:1: expected 'ITEM: TIMESTEP'"),
    ("empty file", "", r"cut.txt: empty file, no frames"),
    ("bad atom count", frame_text(0, [(1, 1, 0.1, 0.2)]).replace("\n1\nITEM: BOX", "\nmany\nITEM: BOX"),
     r"cut.txt:4: expected the number of atoms, found 'many'"),
    ("extra values", frame_text(0, [(1, 1, 0.1, 0.2, 7)]),
     r"cut.txt:10: row has 5 values, the ATOMS header names 4 \(id type x y\); frame at step 0"),
    ("bad box", frame_text(0, [(1, 1, 0.1, 0.2)]).replace("0 2\n", "0 two\n"),
     r"cut.txt:7: bad box bounds line '0 two'"),
]


@pytest.mark.parametrize("case,text,message", BAD_TEXT, ids=[c[0] for c in BAD_TEXT])
def test_bad_text_dump_names_file_and_line(tmp_path, case, text, message):
    path = tmp_path / "cut.txt"
    path.write_text(text)
    with pytest.raises(DumpFormatError, match=message):
        list(iter_frames(path))


def test_truncated_binary_names_the_byte(tmp_path):
    _, binary = lammps_dumps(tmp_path)
    cut = tmp_path / "cut.bin"
    cut.write_bytes(binary.read_bytes()[:-100])
    with pytest.raises(DumpFormatError, match=r"cut.bin: byte \d+: chunk of \d+ values runs past the end"):
        list(iter_frames(cut))


def test_missing_file(tmp_path):
    with pytest.raises(DumpFormatError, match="nothere.txt: no such file"):
        list(iter_frames(tmp_path / "nothere.txt"))


def test_missing_column_names_the_columns(tmp_path):
    path = tmp_path / "d.txt"
    path.write_text(frame_text(3, [(1, 1, 0.1, 0.2)]))
    with pytest.raises(KeyError, match="no column 'vx'; columns are id, type, x, y"):
        read_last(path)["vx"]


def test_lammps_dumps_with_time_and_units_items(out):
    """LAMMPS writes ITEM: UNITS and ITEM: TIME ahead of ITEM: TIMESTEP (dump_modify time/units yes)."""
    from workflows.engines.deck_runner import run_deck
    run_deck("tests/postprocess/dump_time.in", out)
    assert (out / "dump.txt").read_text().startswith("ITEM: UNITS\nsi\nITEM: TIME\n")
    for name in ("dump.txt", "dump.bin"):
        frames = list(iter_frames(out / name))
        assert [f.timestep for f in frames] == [0, 10, 20, 30]
        assert [f.time for f in frames] == pytest.approx([0.0, 1e-3, 2e-3, 3e-3], abs=1e-15)
        assert frames[-1].natoms == 20


@pytest.mark.parametrize("suffix", [".txt", ".zst"])
def test_a_chunk_that_ends_inside_a_frames_last_number(tmp_path, suffix, monkeypatch):
    # LAMMPS ends a row with its last number: a refill that stops inside the last
    # number of a frame must not end the frame there (it did, in the small drum run:
    # "frame at step 458240 has more values than its atom count and columns allow")
    rows = [(k, 1, 0.123456789 * k, -98765.4321 / k) for k in range(1, 40)]
    first = frame_text(0, rows).replace(" \n", "\n")
    text = first + frame_text(100, rows).replace(" \n", "\n")
    path = tmp_path / f"d{suffix}"
    path.write_bytes(zstandard.ZstdCompressor().compress(text.encode()) if suffix == ".zst" else text.encode())
    last_number_end = len(first) - 1            # the newline after frame 0's last number
    for cut in range(last_number_end - 8, last_number_end + 2):
        monkeypatch.setattr(dump_text, "CHUNK", cut)
        frames = list(iter_frames(path))
        assert [f.timestep for f in frames] == [0, 100]
        np.testing.assert_array_equal(frames[0]["y"], [r[3] for r in rows])


def test_a_zstd_file_of_several_frames_is_read_to_its_end(tmp_path):
    """Concatenated zstd frames are one stream (the zstd tool reads them so): every frame is read."""
    rng = np.random.default_rng(3)
    frames = random_frames(rng, nframes=5)
    texts = [frame_text(step, [(i, 1, *row) for i, row in zip(ids, data)], columns="id type x y z")
             for step, ids, data in frames]
    path = tmp_path / "d.zst"
    path.write_bytes(b"".join(zstandard.ZstdCompressor().compress(t.encode()) for t in texts))
    assert [f.timestep for f in iter_frames(path)] == [s for s, _, _ in frames]
