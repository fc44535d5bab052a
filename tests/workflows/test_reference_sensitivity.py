"""The summary of results/reference_sensitivity.md: one verdict per scene and change over its references."""

import json

from workflows.checks import reference_sensitivity


def _write(folder, scene, changes, not_felt=None):
    (folder / f"{scene}.json").write_text(json.dumps({"changes": changes, "not_felt": not_felt or {}}))


def _verdict(caught, n=8, untouched=False):
    return {"caught": caught, "n": n, "felt": caught > 0, "untouched": untouched}


def test_a_change_is_caught_by_any_reference_of_its_scene(tmp_path, monkeypatch):
    monkeypatch.setattr(reference_sensitivity, "SENSITIVITY_DIR", tmp_path)
    _write(tmp_path, "chute", {"ball-ball friction x 1.1": _verdict(1),
                               "side-wall friction x 1.1": _verdict(0, untouched=True),
                               "diagnostic: ball-ball friction x 0.5": _verdict(3)})
    _write(tmp_path, "chute_release", {"ball-ball friction x 1.1": _verdict(8),
                                       "side-wall friction x 1.1": _verdict(0, untouched=True)})
    _write(tmp_path, "channel", {"ball-ball friction x 1.1": _verdict(6)},
           {"ball-wall friction": "infinite in CS4"})
    rows = [line for line in reference_sensitivity.summary().splitlines()
            if line.startswith("| ") and "---" not in line]
    assert rows[1:] == [
        "| channel | ball-ball friction x 1.1 | channel 6/8 | not caught |",
        "| channel | ball-wall friction | - | not felt: infinite in CS4 |",
        "| chute | ball-ball friction x 1.1 | chute 1/8, chute_release 8/8 | caught |",
        "| chute | side-wall friction x 1.1 | chute 0/8, chute_release 0/8 | untouched (no ball meets it) |",
    ]


def test_seven_of_eight_draws_is_caught_and_six_is_not(tmp_path, monkeypatch):
    monkeypatch.setattr(reference_sensitivity, "SENSITIVITY_DIR", tmp_path)
    _write(tmp_path, "heap", {"friction x 1.1": _verdict(7), "stiffness x 0.5": _verdict(6)})
    text = reference_sensitivity.summary()
    assert "| heap | friction x 1.1 | heap 7/8 | caught |" in text
    assert "| heap | stiffness x 0.5 | heap 6/8 | not caught |" in text


def test_a_change_the_scene_cannot_feel_shows_its_reason_not_a_miss(tmp_path, monkeypatch):
    monkeypatch.setattr(reference_sensitivity, "SENSITIVITY_DIR", tmp_path)
    _write(tmp_path, "psm", {"side-wall friction x 1.1": _verdict(0)}, {"side-wall friction x 1.1": "few balls"})
    _write(tmp_path, "psm_release", {"side-wall friction x 1.1": _verdict(0, untouched=True)},
           {"side-wall friction x 1.1": "few balls"})
    rows = [line for line in reference_sensitivity.summary().splitlines() if line.startswith("| psm")]
    assert rows == ["| psm | side-wall friction x 1.1 | psm 0/8, psm_release 0/8 | not felt: few balls |"]
