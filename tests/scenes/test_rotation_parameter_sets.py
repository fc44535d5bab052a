"""decks/include/rotation/cs1..cs8: study 001 Tables 1-2 as deck variables."""

import json
import math

import pytest

from workflows.engines.deck_runner import run_deck

INF = math.inf


def rotation(vstart_bw, vstop_bw, vstart_bb, vstop_bb, kv_bw, lambda_bw, kv_bb, lambda_bb):
    """One column of the rotation rows of study 001's Tables 1-2 (thresholds in m/s, k_v in s^2/m,
    lambda in s); the contact influence chi (zeta) is 0 in every case study."""
    return {"bw": {"vstart": vstart_bw, "vstop": vstop_bw, "kv": kv_bw, "lambda": lambda_bw, "zeta": 0.0},
            "bb": {"vstart": vstart_bb, "vstop": vstop_bb, "kv": kv_bb, "lambda": lambda_bb, "zeta": 0.0}}


# every row of Tables 1 (CS1-CS4) and 2 (CS5-CS8), column by column
ROTATION = {
    "cs1": rotation(0.0, 0.0, INF, INF, INF, INF, 0.0, 0.0),
    "cs2": rotation(0.0, 0.0, 0.0, 0.0, INF, INF, INF, INF),
    "cs3": rotation(0.0, 0.0, 100.0, 100.0, 0.0, INF, 0.0, 0.0),
    "cs4": rotation(INF, INF, 0.0, 0.0, 0.0, 5e-3, 0.0, 8e-2),
    "cs5": rotation(3.0, 0.1, 0.0, 0.0, 0.005, 0.0, 0.0, 0.002),
    "cs6": rotation(3.0, 0.1, 0.0, 0.0, 0.005, 0.0, 0.0, 0.002),
    "cs7": rotation(3.0, 0.1, 0.0, 0.0, 0.015, 0.0, 0.0, 0.002),
    "cs8": rotation(3.0, 0.1, 0.0, 0.0, 0.005, 0.0, 0.0, 0.1),
}
# normal and shear stiffness [N/m], density [kg/m^3], ball-ball and ball-wall friction, radii [m];
# the tables' ball-wall friction "inf" is 1e6 in the decks (LAMMPS's Coulomb cap out of reach)
TABLE1 = (1e8, 1e8, 2650, 0.7, 1e6, 0.007, 0.009)
MATERIAL = {"cs1": TABLE1, "cs2": TABLE1, "cs3": TABLE1, "cs4": TABLE1,
            "cs5": (100, 100, 2970, 0.84, 0.47, 0.002, 0.003),
            "cs6": (100, 100, 3030, 0.84, 0.53, 0.002, 0.003),
            "cs7": (100, 100, 3030, 0.84, 0.53, 0.002, 0.003),
            "cs8": (100, 100, 3030, 0.84, 0.53, 0.002, 0.003)}


def parse_retard(text):
    words = iter(text.split())
    sets, current = {}, None
    for word in words:
        if word in ("bb", "bw"):
            current = sets.setdefault(word, {})
        else:
            current[word] = next(words)
    return sets


@pytest.mark.parametrize("cs", sorted(ROTATION))
def test_parameter_set_builds_the_fix_and_matches_the_table(cs, out):
    run_deck("tests/scenes/cs_params.in", out, {"cs": cs})
    material = json.loads((out / "cs.json").read_text())
    sets = parse_retard((out / "retard.txt").read_text())
    for name, expected in ROTATION[cs].items():
        assert sorted(sets[name]) == sorted(expected), f"{cs} {name}: keys"
        for key, value in expected.items():
            assert float(sets[name][key]) == value, f"{cs} {name} {key}"
    # critical damping ratio 0.1 (normal) -> restitution of the linear spring-dashpot
    assert material["e"] == pytest.approx(math.exp(-math.pi * 0.1 / math.sqrt(1 - 0.01)), rel=1e-10)
    got = tuple(material[k] for k in ("kn", "ks", "density", "mu_bb", "mu_bw", "rmin", "rmax"))
    assert got == MATERIAL[cs]
