"""The plugins' LAMMPS-free kernels through their native tests (common/native_test.h).

Each test binary prints one "ok" or "FAIL" line per closed-form check and
exits with the count of failures; the expected counts catch a check that
was dropped or never ran.
"""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PLUGINS = ROOT / "lammps_plugins"

CHECKS = {"test_retard_law": 34, "test_walton_braun_law": 17, "test_rpy_blocks": 11, "test_chute_bed_profile": 12,
          "test_contact_law_batch": 8, "test_polygon_overlap": 36,
          "test_polygon_clip_skip": 7}


@pytest.mark.parametrize("name", sorted(CHECKS))
def test_native_kernel_checks_pass(name):
    build = subprocess.run(["make", "-s", "-C", str(PLUGINS), f"build/{name}"], capture_output=True,
                           text=True, timeout=300)
    assert build.returncode == 0, build.stdout + build.stderr
    proc = subprocess.run([str(PLUGINS / "build" / name)], capture_output=True, text=True, timeout=60)
    lines = proc.stdout.strip().splitlines()
    failed = [line for line in lines if line.startswith("FAIL")]
    assert proc.returncode == 0 and not failed, "\n".join(failed)
    assert sum(line.startswith("ok   ") for line in lines) == CHECKS[name]
    assert lines[-1] == f"{CHECKS[name]} passed, 0 failed"
