"""The project's styles load in fresh processes without `plugin load` or LD_LIBRARY_PATH, and the
launcher hook refuses what LAMMPS would fail on late."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from workflows.engines.lammps_env import executable

ROOT = Path(__file__).resolve().parents[2]
CLEAN_ENV = {k: v for k, v in os.environ.items()
             if k not in ("LD_LIBRARY_PATH", "LAMMPS_PLUGIN_PATH")}


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, env=CLEAN_ENV, capture_output=True, text=True,
                          timeout=120, **kw)


def test_fresh_lmp_runs_a_deck_using_a_plugin_style_without_plugin_load():
    proc = run([executable("lmp"), "-in", "tests/plugins/plugin_smoke.in", "-log", "none"])
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "fix style plugin rotation/retard" in proc.stdout
    assert "WARNING" not in proc.stdout


def test_plugin_is_built_for_the_running_lammps_version(tmp_path):
    # an explicit load reports "compiled for LAMMPS version X, loaded into Y"
    # when the registration struct's version differs from the executable's
    deck = tmp_path / "in.load"
    deck.write_text("plugin unload fix rotation/retard\n"
                    f"plugin load {ROOT}/lammps_plugins/build/rotationretardplugin.so\n")
    proc = run([executable("lmp"), "-in", str(deck), "-log", "none"])
    assert proc.returncode == 0, proc.stdout[-2000:]
    assert "Loading plugin: contact-count rotation retarder" in proc.stdout
    assert "compiled for LAMMPS version" not in proc.stdout


def test_fresh_lmp_under_venv_mpirun_loads_plugins_on_every_rank():
    proc = run([executable("mpirun"), "-np", "2", executable("lmp"), "-in",
                "tests/plugins/plugin_smoke.in", "-log", "none"])
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert "2 by 1 by 1 MPI processor grid" in proc.stdout or "1 by 2 by 1" in proc.stdout \
        or "1 by 1 by 2" in proc.stdout
    assert "fix style plugin rotation/retard" in proc.stdout


def test_plain_python_imports_lammps_without_ld_library_path():
    code = "from lammps import lammps; l = lammps(cmdargs=['-log','none','-screen','none']); print(l.version())"
    proc = run([sys.executable, "-c", code])
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == "20250722"


def test_project_helper_gives_lammps_with_plugin_styles():
    code = ("from workflows.engines.lammps_env import lammps; "
            "l = lammps(cmdargs=['-log','none','-screen','none']); "
            "print(['fix', 'rotation/retard'] in l.available_plugins())")
    proc = run([sys.executable, "-c", code])
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == "True"


def test_mpi4py_finds_the_wheels_mpich():
    proc = run([sys.executable, "-c", "from mpi4py import MPI; print(MPI.Get_library_version())"])
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "MPICH" in proc.stdout


def test_tools_come_from_the_venv_not_debian():
    assert executable("mpirun").startswith(sys.prefix)
    assert executable("lmp").startswith(sys.prefix)


@pytest.mark.parametrize("folder", ["out/a(b", "out/a b", "out/$HOME", "out/a;rm", "out/'q'"])
def test_an_output_folder_sh_would_split_is_refused_before_lammps_starts(folder, tmp_path):
    # the decks hand ${out} to `shell` commands, which sh would break with a bare "Syntax error"
    proc = run([executable("lmp"), "-in", "decks/fronts.in", "-var", "preset", "tiny", "-var", "out",
                str(tmp_path / folder)])
    assert proc.returncode == 2
    assert proc.stderr.strip() == (f"ERROR: lmp: -var out {str(tmp_path / folder)!r}: the decks pass the output "
                                   "folder to shell commands; use letters, digits and _ . / + , = : @ % - only")
    assert "LAMMPS (" not in proc.stdout and not (tmp_path / "out").exists()


def test_a_plain_output_folder_passes_the_launcher_check():
    from lammps_plugins import unsafe_out_message

    assert unsafe_out_message(["-in", "d.in", "-var", "out", "/tmp/run_1/a-b.c+d,e=f:g@h%i"]) is None
    assert unsafe_out_message(["-in", "d.in", "-v", "out", "x y"]).startswith("ERROR: lmp: -var out 'x y'")
