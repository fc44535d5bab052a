"""The retarding law (retard_law.h) alone, through its C++ unit test."""

import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def test_retard_law_unit_checks_pass():
    proc = subprocess.run(["make", "-s", "-C", "lammps_plugins", "unit"], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.strip().endswith("0 failed")
    assert proc.stdout.count("ok   ") == 28
