"""Scene physics against reference values with tolerances from seed scatter (tests/reference/*.yaml).

Each file was made by ``python -m workflows.checks.reference make SCENE`` from at
least eight seeds, the test seed not among them; here the deck runs at the
file's test seed and every quantity must lie within its tolerance (the 99 %
prediction bound on one draw) of the reference. A deliberate change of
physics regenerates the file, and its commit says why. What each reference
catches: results/reference_sensitivity.md.
"""

import pytest

from workflows.checks.reference import REFERENCE_DIR, SCENES, compare, load, measure

SCENE_FILES = sorted(p.stem for p in REFERENCE_DIR.glob("*.yaml"))


def test_every_scene_has_a_reference():
    assert SCENE_FILES == sorted(SCENES)


@pytest.mark.parametrize("scene", SCENE_FILES)
def test_scene_quantities_match_their_reference(scene, tmp_path):
    reference = load(scene)
    assert len(reference["seeds_measured"]) >= 8 and reference["seed"] not in reference["seeds_measured"]
    measured = measure(scene, reference["seed"], tmp_path)
    faults = compare(reference, measured)
    assert not faults, f"{scene}: " + "; ".join(faults)


def test_compare_names_the_quantity_outside_its_tolerance():
    reference = {"quantities": {"mu": {"reference": 0.40, "tolerance": 0.02, "scatter": 0.01}}}
    assert compare(reference, {"mu": 0.41}) == []
    assert compare(reference, {"mu": 0.45}) == [
        "mu = 0.45, reference 0.4 +- 0.02 (prediction bound; seeds' sd 0.01): off by +0.05"]
    assert compare(reference, {}) == ["mu: not measured"]


def test_the_prediction_bound_is_students_for_one_new_draw():
    from scipy import stats

    from workflows.checks.reference import prediction_bound

    values = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]    # sd sqrt(6), n 8
    expected = stats.t.ppf(0.995, 7) * 6 ** 0.5 * (1 + 1 / 8) ** 0.5
    assert prediction_bound(values) == pytest.approx(expected, rel=1e-12)
