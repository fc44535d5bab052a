"""postprocess.io.compress_dump: a finished text dump becomes one zstd frame of the same bytes."""

import subprocess
import sys

import pytest
import zstandard

from postprocess.io.compress_dump import compress_dump


def test_the_same_bytes_in_one_frame_and_the_text_removed(tmp_path):
    src, dst = tmp_path / "dump.drum", tmp_path / "dump.drum.zst"
    text = b"".join(b"ITEM: TIMESTEP\n%d\n" % k + b"0.5 " * 4000 + b"\n" for k in range(300))
    src.write_bytes(text)
    compress_dump(src, dst)
    assert not src.exists()
    data = dst.read_bytes()
    assert zstandard.ZstdDecompressor().decompress(data) == text    # one frame, its size in the header
    assert zstandard.get_frame_parameters(data).content_size == len(text)
    assert list(tmp_path.iterdir()) == [dst]    # no temporary file left


def test_run_again_after_it_finished_does_nothing(tmp_path):
    src, dst = tmp_path / "d", tmp_path / "d.zst"
    src.write_bytes(b"x\n")
    compress_dump(src, dst)
    before = dst.read_bytes()
    assert compress_dump(src, dst) == f"{dst}: already compressed"
    assert dst.read_bytes() == before


def test_neither_file_is_an_error_naming_both(tmp_path):
    src, dst = tmp_path / "d", tmp_path / "d.zst"
    with pytest.raises(FileNotFoundError, match=f"neither {src} nor {dst} exists"):
        compress_dump(src, dst)
    proc = subprocess.run([sys.executable, "-m", "postprocess.io.compress_dump", str(src), str(dst)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and f"ERROR: compress_dump: neither {src} nor {dst} exists" in proc.stderr
