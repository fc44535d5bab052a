"""The fraying report (workflows/reports/drum_fraying.py) on run folders written here."""

import json
import math

import numpy as np

from workflows.reports import drum_fraying


def _run(folder, omega, levels, protocol="rotate"):
    """A rotate run whose avalanching rows sit on LEVELS distinct energies along one height ramp."""
    folder.mkdir(parents=True)
    (folder / "run.json").write_text(json.dumps({"variables": {"omega": f"{omega!r}", "protocol": protocol,
                                                                  "turns": "5"}}))
    (folder / "stages.txt").write_text("# stage start_time profile\n1 0 settle\n2 1 rotate\n")
    t = np.arange(0, 5, 0.005)
    h = np.where(t < 1, 0.2 * t, 0.1)    # at rest over the whole height, avalanching at one
    e = np.where(t < 1, 0.0, 1.0 + (np.arange(len(t)) % levels))
    rows = np.column_stack([np.arange(len(t)) * 50, t, np.full(len(t), omega), np.zeros(len(t)), h, e,
                            np.zeros(len(t))])
    np.savetxt(folder / "energy.txt", rows, header="TimeStep time drum_omega com_x com_y e_trans e_rot")


def test_cycles_that_fill_more_cells_at_higher_omega_trend_up(tmp_path):
    out = tmp_path / "runs"
    for levels, n in zip((1, 2, 4, 8), (70, 50, 30, 20)):
        _run(out / f"small_convex_omega{n}", math.pi / n, levels)
    readme = tmp_path / "page.md"
    readme.write_text("# page\n")
    assert drum_fraying.main(["--out", str(out), "--results", str(tmp_path / "results"),
                              "--readme", str(readme)]) == 0
    product = json.loads((tmp_path / "results" / "fraying.json").read_text())
    convex = product["sets"]["convex"]
    assert [round(convex["runs"][f"pi/{n}"]["occupied_cells"]) for n in (70, 50, 30, 20)] == [1, 2, 4, 8]
    assert convex["trend_with_omega"]["occupied_cells"] == 1.0
    assert (tmp_path / "results" / "figures" / "cycles_small.png").stat().st_size > 0
    assert "| convex | pi/20 | 8.0 |" in readme.read_text()
    assert "Preset small, seed 1, 5 turns per speed" in readme.read_text()


def test_a_run_at_another_omega_is_refused_by_name(tmp_path, capsys):
    _run(tmp_path / "small_round_omega20", math.pi / 30, 1)
    assert drum_fraying.main(["--out", str(tmp_path), "--results", str(tmp_path / "r"),
                              "--readme", str(tmp_path / "p.md")]) == 2
    assert "small_round_omega20: omega is 0.10471975511965977, not pi/20" in capsys.readouterr().err


def test_a_repose_run_is_refused_by_name(tmp_path, capsys):
    _run(tmp_path / "small_round_omega30", math.pi / 30, 1, protocol="repose")
    assert drum_fraying.main(["--out", str(tmp_path), "--results", str(tmp_path / "r"),
                              "--readme", str(tmp_path / "p.md")]) == 2
    assert "small_round_omega30: protocol repose, not rotate" in capsys.readouterr().err
