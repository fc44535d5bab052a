"""Release references (workflows/checks/release_references.py): one start, draws told apart by a nudge.

tests/scenes/test_reference_values.py runs every reference at its test seed
serially. Here: the same draw on 2 ranks passes too (a change of summation
order is no change of physics), a 10 % friction change fails each release
reference (a test that cannot fail protects nothing), a changed start file
is refused, and the decks' new variables refuse bad values by name.
"""

import shutil

import pytest

from workflows.checks import release_references
from workflows.checks.reference import compare, load, measure
from workflows.checks.reference_sensitivity import SENSITIVITY
from workflows.checks.release_references import RELEASES
from workflows.engines.deck_runner import DeckError, run_deck

RELEASE_SCENES = sorted(RELEASES)


@pytest.mark.parametrize("scene", RELEASE_SCENES)
def test_the_test_draw_on_two_ranks_is_within_the_reference(scene, tmp_path):
    reference = load(scene)
    faults = compare(reference, measure(scene, reference["seed"], tmp_path, nprocs=2))
    assert not faults, f"{scene} on 2 ranks: " + "; ".join(faults)


@pytest.mark.parametrize("scene", RELEASE_SCENES)
def test_a_ten_percent_friction_change_fails_the_release_reference(scene, tmp_path):
    reference = load(scene)
    what, change = SENSITIVITY[scene][0][0]    # the particles' own friction x 1.1
    assert "friction x 1.1" in what
    faults = compare(reference, measure(scene, reference["seed"], tmp_path, change))
    assert faults, f"{scene}: {what} passed its release reference"


def test_a_release_reference_refuses_a_changed_start(tmp_path, monkeypatch):
    scene = "chute_release"
    moved = tmp_path / "starts"
    moved.mkdir()
    original = release_references.start_file(scene)
    shutil.copy(original, moved / original.name)
    with open(moved / original.name, "a") as handle:
        handle.write("\n")
    monkeypatch.setattr(release_references, "START_DIR", moved)
    with pytest.raises(ValueError, match=r"chute_release: .*chute_release\.data is not the start this reference "
                                         r"was made from \(sha256 [0-9a-f]{12}, reference [0-9a-f]{12}\); remake"):
        load(scene)


def test_a_release_reference_names_a_missing_start(tmp_path, monkeypatch):
    monkeypatch.setattr(release_references, "START_DIR", tmp_path)
    with pytest.raises(FileNotFoundError, match="psm_release: the start file .* is missing; `python -m "
                                                "workflows.checks.reference make psm_release` writes it"):
        load("psm_release")


def test_every_release_reference_records_its_start():
    for scene in RELEASES:
        reference = load(scene)
        assert reference["seed_variable"] == "nudge"
        if release_references.has_start_file(scene):
            assert reference["start_sha256"] == release_references.start_digest(scene)


@pytest.mark.parametrize("variables, message", [
    ({"nudge": -1}, "ERROR: channel: -var nudge must be >= 0 and nudge_size > 0, got -1 and 1e-9"),
    ({"nudge": 1, "nudge_size": 0}, "ERROR: channel: -var nudge must be >= 0 and nudge_size > 0, got 1 and 0"),
    ({"nudge": 1.5}, "ERROR: channel: -var nudge must be a whole number, got 1.5"),
    ({"mass_centre_log": 2}, "ERROR: channel: -var mass_centre_log must be 0 or 1, got 2"),
    ({"settle_only": 3}, "ERROR: channel: -var settle_only must be 0 or 1, got 3"),
    ({"start_in": "no/such/fill.data"}, "ERROR: channel: -var start_in no/such/fill.data: no such file"),
])
def test_the_release_variables_refuse_bad_values_by_name(variables, message, tmp_path):
    with pytest.raises(DeckError) as err:
        run_deck("decks/channel.in", tmp_path, {"t_flow": 0.01, "settle": 0.01, **variables})
    assert err.value.returncode == 2
    assert message in err.value.output


@pytest.mark.parametrize("deck, scene", [("decks/bidisperse.in", "bidisperse"), ("decks/psm.in", "psm"),
                                         ("decks/validation/heap.in", "validation/heap")])
def test_the_other_decks_name_a_missing_start(deck, scene, tmp_path):
    with pytest.raises(DeckError) as err:
        run_deck(deck, tmp_path, {"start_in": "no/such/fill.data"})
    assert err.value.returncode == 2
    assert f"ERROR: {scene}: -var start_in no/such/fill.data: no such file" in err.value.output
