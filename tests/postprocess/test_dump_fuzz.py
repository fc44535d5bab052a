"""Property-based: mutated dumps give frames or DumpFormatError, nothing else."""

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from postprocess.io.dump import DumpFormatError, iter_frames

VALID = (
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp ff\n"
    "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z\n"
    "3 1 0.5 0.5 0.5 \n1 1 0.1 0.2 0.3 \n2 2 1e-3 -2.5 7 \n"
).encode() * 2


@st.composite
def mutated(draw):
    data = bytearray(VALID)
    for _ in range(draw(st.integers(1, 6))):
        kind = draw(st.sampled_from(["flip", "delete", "insert", "truncate"]))
        at = draw(st.integers(0, max(len(data) - 1, 0)))
        if kind == "flip" and data:
            data[at] = draw(st.integers(0, 255))
        elif kind == "delete" and data:
            del data[at:at + draw(st.integers(1, 12))]
        elif kind == "insert":
            data[at:at] = draw(st.binary(min_size=1, max_size=12))
        else:
            del data[at:]
    return bytes(data)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(blob=mutated())
def test_mutated_text_dump_gives_frames_or_format_error(tmp_path, blob):
    path = Path(tmp_path) / "fuzz.txt"
    path.write_bytes(blob)
    try:
        for frame in iter_frames(path):
            assert frame.natoms >= 0
    except DumpFormatError:
        pass


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(blob=st.binary(max_size=400))
def test_random_bytes_as_binary_dump_give_frames_or_format_error(tmp_path, blob):
    path = Path(tmp_path) / "fuzz.bin"
    path.write_bytes(b"\xf6\xff\xff\xff\xff\xff\xff\xffDUMPCUSTOM" + blob)
    try:
        list(iter_frames(path))
    except DumpFormatError:
        pass
