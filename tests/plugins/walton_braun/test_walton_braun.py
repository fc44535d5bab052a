"""pair_style gran/walton-braun and fix wall/walton-braun (study 003's contact; Walton & Braun 1986).

Against the law's closed forms (tests/plugins/walton_braun/walton_braun_probe.in):
* a head-on binary collision rebounds with e = sqrt(k_L / k_U), the e requested;
* a contact driven in and out at constant speed loads along k_L and unloads
  along k_U = k_L / e^2 (pair and wall);
* a 2-D pile on two ranks is bit-identical to one rank (IDs sorted in space);
* a run continued from a restart is bit-identical to one without a break: the
  per-contact history (largest overlap, tangential spring) comes back;
* bad input stops with a clear message.
"""

import json

import numpy as np
import pytest

from workflows.engines.deck_runner import DeckError, run_deck

DECK = "tests/plugins/walton_braun/walton_braun_probe.in"
KL = 1e5


@pytest.mark.parametrize("e", [0.2, 0.5, 0.9])
def test_binary_collision_restitution(out, e):
    run_deck(DECK, out, {"mode": "collision", "e": e})
    measured = json.loads((out / "result.json").read_text())["e"]
    assert measured == pytest.approx(e, rel=0.01)


@pytest.mark.parametrize("mode", ["pair", "wall"])
def test_loading_and_unloading_follow_the_two_slopes(out, mode):
    e = 0.2
    run_deck(DECK, out, {"mode": mode, "e": e})
    time, overlap, force = np.loadtxt(out / "trace.txt", unpack=True)
    deepest = int(np.argmax(overlap))
    assert overlap[deepest] == pytest.approx(1e-4, rel=1e-3)     # u t_in
    loading = slice(2, deepest - 2)
    unloading = np.arange(deepest + 2, len(time))
    unloading = unloading[force[unloading] > 0]
    assert len(unloading) > 10
    k_load = np.polyfit(overlap[loading], force[loading], 1)[0]
    k_unload = np.polyfit(overlap[unloading], force[unloading], 1)[0]
    assert k_load == pytest.approx(KL, rel=1e-6)
    assert k_unload == pytest.approx(KL / e**2, rel=1e-6)
    # the force is never tensile, and vanishes at the permanent overlap delta_max (1 - e^2)
    assert force.min() >= 0
    released = unloading[-1] + 1
    assert overlap[released] <= overlap[deepest] * (1 - e**2) + 1e-9


def test_pile_two_ranks_equal_one(tmp_path):
    runs = {}
    for nprocs in (1, 2):
        out = tmp_path / f"np{nprocs}"
        run_deck(DECK, out, {"mode": "pile", "steps": 100000, "dt": 5e-6}, nprocs=nprocs)
        runs[nprocs] = np.loadtxt(out / "dump.final", skiprows=9)
    assert runs[1].shape == (200, 8)
    assert np.sum(runs[1][:, 2] < 0.02) > 20, "the pile must have settled into contact"
    np.testing.assert_array_equal(runs[1], runs[2])


def test_restart_keeps_the_contact_history(tmp_path):
    whole, first, second = tmp_path / "whole", tmp_path / "first", tmp_path / "second"
    run_deck(DECK, whole, {"mode": "pile", "steps": 100000, "dt": 5e-6})
    run_deck(DECK, first, {"mode": "pile", "steps": 100000, "restart_at": 50000, "dt": 5e-6})
    run_deck(DECK, second, {"mode": "pile", "steps": 50000, "dt": 5e-6, "resume": 1,
                            "from_restart": first / "pile.restart"})
    a = np.loadtxt(whole / "dump.final", skiprows=9)
    b = np.loadtxt(second / "dump.final", skiprows=9)
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("variables,message", [
    ({"kL": 0}, "pair_style gran/walton-braun: k_L must be > 0, got 0"),
    ({"kL": -5}, "pair_style gran/walton-braun: k_L must be > 0, got -5"),
    ({"kL": "soft"}, "pair_style gran/walton-braun: k_L expects a number, got 'soft'"),
    ({"contacts": 2.5}, "pair_style gran/walton-braun: contacts expects an integer, got '2.5'"),
    ({"e": 0}, "pair_style gran/walton-braun: e must be in (0, 1], got 0"),
    ({"e": 1.5}, "pair_style gran/walton-braun: e must be in (0, 1], got 1.5"),
    ({"mu": -0.1}, "pair_style gran/walton-braun: mu must be >= 0, got -0.1"),
    ({"pair_extra": "kt"}, "pair_style gran/walton-braun: keyword kt needs a value"),
    ({"kt": 0}, "pair_style gran/walton-braun: kt must be > 0, got 0"),
    ({"pair_extra": "stiff"}, "pair_style gran/walton-braun: unknown keyword stiff (use kt or contacts)"),
    ({"contacts": 0}, "pair_style gran/walton-braun: contacts must be in 1..1000, got 0"),
])
def test_bad_pair_input(refused, variables, message):
    _, output = refused(DECK, variables)
    assert message in output


def test_contacts_overflow_names_the_atom_and_the_keyword(out):
    with pytest.raises(DeckError) as err:
        run_deck(DECK, out, {"mode": "pile", "steps": 100000, "dt": 5e-6, "contacts": 1})
    assert "Pair gran/walton-braun: atom" in err.value.output
    assert "has more than 1 contacts; raise pair_style ... contacts N" in err.value.output
