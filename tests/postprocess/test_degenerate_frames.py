"""Every analysis on an empty frame, a one-atom frame and a frame whose atoms share one position.

Each case has its stated outcome: a result (checked against its closed
form) or exit 2 with one exact line. None may end in a traceback or an
"internal error" (issue 12).
"""

import json

import pytest

from postprocess.cli import main
from postprocess.registry import ANALYSES as ANALYSES_BY_NAME

COLUMNS = "id type radius x y z vx vy vz"


def frame_text(step, rows):
    lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(rows)),
             "ITEM: BOX BOUNDS ff ff ff", "0 10", "0 10", "0 10", f"ITEM: ATOMS {COLUMNS}"]
    return "\n".join(lines + [" ".join(str(v) for v in row) for row in rows]) + "\n"


def write_cases(tmp):
    paths = {"empty": tmp / "empty.txt", "one": tmp / "one.txt", "same": tmp / "same.txt"}
    paths["empty"].write_text(frame_text(0, []))
    # one disc moving (1, 2) -> (2, 1): H_cm = L_cm = 1
    paths["one"].write_text(frame_text(0, [(1, 1, 0.5, 1, 2, 0, 0.1, 0, 0)])
                            + frame_text(10, [(1, 1, 0.5, 2, 1, 0, 0.1, 0, 0)]))
    same = [(i, 1, 0.5 if i % 2 else 1.0, 1, 1, 0, 0, 0, 0) for i in range(1, 9)]
    paths["same"].write_text(frame_text(0, same) + frame_text(10, same))
    return paths


ANALYSES = {
    "runout": [],
    "segregation": [],
    "packing": [],
    "fronts": [],
    "avalanches": ["--drum-radius", "5", "--centre", "5", "5"],
    "impact": ["--dump", "--columns", "vx,vy,vz", "--normal", "1", "0", "0", "--dt", "1"],
}

NO_SPECTRUM = "the last frame's front line has too few strips for a spectrum"
NO_SURFACE = "frame at step 0: fewer than two free-surface particles: no surface angle"

# (analysis, case) -> ("ok", {result key: value, or for a scalar left out of the JSON the reason its
# warning gives}), or ("exit 2", the one line after the file name), or ("exit 2 starting", how that
# line starts)
EXPECTED = {
    ("runout", "empty"): ("exit 2", "Runout: no frames to analyse (1 frame holds no atoms)"),
    ("runout", "one"): ("ok", {"H_cm": 1.0, "L_cm": 1.0, "mu_global": 1.0, "body_count": 1,
                               "runaway_count": 0}),
    ("runout", "same"): ("ok", {"H_cm": 0.0, "L_cm": 0.0,
                                "mu_global": "the centre of mass did not move (H_cm = L_cm = 0)"}),
    ("segregation", "empty"): ("exit 2", "Segregation: no frames to analyse (1 frame holds no atoms)"),
    ("segregation", "one"): ("exit 2", "frame at step 0: all particles have the same radius: "
                                       "no small and large classes"),
    # concentric discs: each species symmetric about the mid-depth, G = 0 exactly
    ("segregation", "same"): ("ok", {"gini_small": 0.0, "gini_large": 0.0}),
    ("packing", "empty"): ("exit 2", "Packing: no frames to analyse (1 frame holds no atoms)"),
    ("packing", "one"): ("ok", {"mean_compactness": "the last frame has no bounded radical-tessellation cell",
                                "bounded_cells": 0}),
    # qhull's own words follow (its first line, which scipy's qhull version may word otherwise)
    ("packing", "same"): ("exit 2 starting", "frame at step 0: the radical tessellation failed; are the "
                                             "positions degenerate (all on a line or plane, or "
                                             "coincident)? qhull says: QH"),
    ("fronts", "empty"): ("exit 2", "Fronts: no frames to analyse (1 frame holds no atoms)"),
    ("fronts", "one"): ("ok", {"head_count": 0, "wavelength": NO_SPECTRUM}),
    ("fronts", "same"): ("ok", {"head_count": 0, "wavelength": NO_SPECTRUM}),
    ("avalanches", "empty"): ("exit 2", "Avalanches: no frames to analyse (1 frame holds no atoms)"),
    ("avalanches", "one"): ("exit 2", NO_SURFACE),
    ("avalanches", "same"): ("exit 2", NO_SURFACE),
    # no atom: no contact force
    ("impact", "empty"): ("ok", {"peak_normal": 0.0, "impulse_normal": 0.0}),
    ("impact", "one"): ("ok", {"peak_normal": 0.1, "impulse_normal": 1.0}),
    ("impact", "same"): ("ok", {"peak_normal": 0.0, "peak_shear": 0.0}),
}


@pytest.mark.parametrize("analysis, case", sorted(EXPECTED))
def test_each_analysis_on_degenerate_frames(tmp_path, capsys, analysis, case):
    path = write_cases(tmp_path)[case]
    out = tmp_path / "out.json"
    code = main([analysis, str(path), "--json", str(out)] + ANALYSES[analysis])
    err = capsys.readouterr().err.strip()
    kind, expected = EXPECTED[analysis, case]
    if kind.startswith("exit 2"):
        assert code == 2 and not out.exists()
        assert "\n" not in err
        if kind == "exit 2":
            assert err == f"postprocess: {path}: {expected}"
        else:
            assert err.startswith(f"postprocess: {path}: {expected}")
        return
    assert code == 0, err
    result = json.loads(out.read_text())
    if analysis == "impact":
        result = result["obstacles"][path.stem]
    for key, value in expected.items():
        if isinstance(value, str):    # undefined here: no null in the JSON, a warning saying why
            assert key not in result
            assert f"postprocess: warning: {analysis}: {key} is left out: {value}" in err.splitlines()
            continue
        assert result[key] == (pytest.approx(value, abs=1e-12) if isinstance(value, float) else value), key
    assert not [k for k in ANALYSES_BY_NAME[analysis].scalars if result.get(k, 0) is None], \
        "a null scalar in the JSON"
