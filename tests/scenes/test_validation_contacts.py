"""Stock LAMMPS granular contacts against closed-form answers (decks/validation).

Expected values are computed here, not read from the decks.
"""

import math

import pytest

from workflows.checks import validation as v


@pytest.mark.parametrize("e", [0.2, 0.5, 0.9])
def test_hooke_model_of_pair_granular_gives_the_requested_restitution(e, out):
    check = v.restitution(e, out)
    assert check.measured == pytest.approx(e, rel=0.01)


@pytest.mark.parametrize("gamman", [1000.0, 5000.0, 12000.0])
def test_hooke_history_restitution_follows_damping_formula(gamman, out):
    check = v.hooke_history(gamman, out)
    w_d = math.sqrt(v.KN / (v.MASS / 2) - gamman**2 / 4)
    assert check.measured == pytest.approx(math.exp(-math.pi * gamman / (2 * w_d)), rel=0.01)


def test_frozen_sphere_slides_with_coulomb_acceleration(out):
    check = v.slide(30.0, 0.3, out)
    t = math.radians(30.0)
    assert check.measured == pytest.approx(9.81 * (math.sin(t) - 0.3 * math.cos(t)), rel=0.01)


def test_free_sphere_rolls_with_five_sevenths_acceleration(out):
    check = v.roll(30.0, 0.3, out)
    assert check.measured == pytest.approx(5 / 7 * 9.81 * 0.5, rel=0.01)


def test_rolling_resistance_onset_is_atan_mu_roll(out):
    check = v.rolling_onset(0.2, out)
    assert abs(check.measured - math.degrees(math.atan(0.2))) <= 1.0


def test_rolling_resistance_holds_below_and_releases_above_onset(out):
    onset = math.degrees(math.atan(0.3))
    assert not v.rolls_at(onset - 1.0, 0.3, out / "below")
    assert v.rolls_at(onset + 1.0, 0.3, out / "above")


@pytest.mark.parametrize("case", ["collision", "hooke_history", "slide", "roll", "resist"])
def test_validation_deck_same_answer_serial_and_two_ranks(case, out):
    runs = {
        "collision": lambda o, n: v.restitution(0.5, o, n).measured,
        "hooke_history": lambda o, n: v.hooke_history(5000.0, o, n).measured,
        "slide": lambda o, n: v.slide(30.0, 0.3, o, n).measured,
        "roll": lambda o, n: v.roll(30.0, 0.3, o, n).measured,
        "resist": lambda o, n: v.run_deck("decks/validation/incline.in", o,
                                          {"mode": "resist", "theta": 12.0, "mu": 0.8}, n
                                          ).result()["final_speed"],
    }[case]
    serial, parallel = runs(out / "np1", 1), runs(out / "np2", 2)
    assert parallel == pytest.approx(serial, rel=1e-9, abs=1e-12)
