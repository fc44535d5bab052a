"""decks/include/rotation/cs1..cs8: study 001 Tables 1-2 as deck variables."""

import json
import math

import pytest

from workflows.deck_runner import run_deck

# spot values read off Tables 1-2 of study 001 (set, keyword) -> value
TABLE = {
    "cs1": {"bb": {"vstart": "inf", "lambda": "0"}, "bw": {"kv": "inf", "lambda": "inf"}},
    "cs2": {"bb": {"kv": "inf", "lambda": "inf"}, "bw": {"vstart": "0"}},
    "cs3": {"bb": {"vstart": "100", "vstop": "100", "lambda": "0"}, "bw": {"kv": "0"}},
    "cs4": {"bb": {"lambda": "8e-2"}, "bw": {"vstart": "inf", "lambda": "5e-3"}},
    "cs5": {"bb": {"lambda": "0.002"}, "bw": {"vstart": "3.0", "vstop": "0.1", "kv": "0.005"}},
    "cs6": {"bb": {"lambda": "0.002"}, "bw": {"kv": "0.005", "lambda": "0"}},
    "cs7": {"bb": {"lambda": "0.002"}, "bw": {"kv": "0.015"}},
    "cs8": {"bb": {"lambda": "0.1"}, "bw": {"kv": "0.005"}},
}
MATERIAL = {"cs1": (1e8, 2650, 0.7), "cs4": (1e8, 2650, 0.7), "cs5": (100, 2970, 0.84),
            "cs6": (100, 3030, 0.84), "cs8": (100, 3030, 0.84)}


def parse_retard(text):
    words = iter(text.split())
    sets, current = {}, None
    for word in words:
        if word in ("bb", "bw"):
            current = sets.setdefault(word, {})
        else:
            current[word] = next(words)
    return sets


@pytest.mark.parametrize("cs", sorted(TABLE))
def test_parameter_set_builds_the_fix_and_matches_the_table(cs, out):
    run_deck("tests/decks/cs_params.in", out, {"cs": cs})
    material = json.loads((out / "cs.json").read_text())
    sets = parse_retard((out / "retard.txt").read_text())
    for name, expected in TABLE[cs].items():
        for key, value in expected.items():
            assert sets[name][key] == value, f"{cs} {name} {key}"
        assert sets[name]["zeta"] == "0"  # contact influence chi = 0 in every case study
    # critical damping ratio 0.1 -> restitution of the linear spring-dashpot
    assert material["e"] == pytest.approx(math.exp(-math.pi * 0.1 / math.sqrt(1 - 0.01)), rel=1e-10)
    if cs in MATERIAL:
        kn, density, mu_bb = MATERIAL[cs]
        assert (material["kn"], material["density"], material["mu_bb"]) == (kn, density, mu_bb)
    table1 = cs in ("cs1", "cs2", "cs3", "cs4")
    assert (material["rmin"], material["rmax"]) == ((0.007, 0.009) if table1 else (0.002, 0.003))
