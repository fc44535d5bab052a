"""fix rotation/retard: every bad input stops LAMMPS with a message naming it."""

import pytest

from workflows.engines.deck_runner import run_deck

DECK = "tests/plugins/rotation_retard/retard_bad_input.in"
BB = "bb zeta 0 kv 0 lambda 0.1 vstart 0 vstop 0"
BW = "bw zeta 0 kv 0 lambda 0.1 vstart 0 vstop 0"

CASES = [
    ("", {}, "Fix rotation/retard: missing ball-ball parameter set 'bb'"),
    (BB, {}, "Fix rotation/retard: missing ball-wall parameter set 'bw'"),
    (BW, {}, "Fix rotation/retard: missing ball-ball parameter set 'bb'"),
    (f"bb zeta 0 kv 0 vstart 0 vstop 0 {BW}", {},
     "Fix rotation/retard: bb set is missing lambda (needs zeta, kv, lambda, vstart and vstop)"),
    (f"{BW} bb zeta 0 kv 0 lambda 0.1 vstart 0 vstop", {},
     "Fix rotation/retard: bb vstop is missing its value"),
    (f"bb zeta 0 kv -1 lambda 0.1 vstart 0 vstop 0 {BW}", {},
     "Fix rotation/retard: bb kv must be >= 0 or inf, got -1"),
    (f"{BB} bw zeta 0 kv 0 lambda 0.1 vstart -0.5 vstop 0", {},
     "Fix rotation/retard: bw vstart must be >= 0 or inf, got -0.5"),
    (f"bb zeta 0 kv 0 lambda fast vstart 0 vstop 0 {BW}", {},
     "Fix rotation/retard: bb lambda expects a number or inf, got 'fast'"),
    (f"bb zeta 0 kv 0 lambda 0.1 vstart 0 vstop 0 omega 1 {BW}", {},
     "Fix rotation/retard: unknown keyword 'omega' (expected bb, bw, walls or pair_contacts)"),
    (f"{BB} {BW} damping 0.3", {},
     "Fix rotation/retard: unknown keyword 'damping' (expected bb, bw, walls or pair_contacts)"),
    (f"bb zeta 0 zeta 1 kv 0 lambda 0.1 vstart 0 vstop 0 {BW}", {},
     "Fix rotation/retard: bb zeta given twice"),
    (f"{BB} {BW} {BB}", {}, "Fix rotation/retard: parameter set 'bb' given twice"),
    (f"{BB} bw zeta 0 kv 0 lambda 0.1 vstart 1 vstop 2", {},
     "Fix rotation/retard: bw vstop (2) must not exceed vstart (1)"),
    (f"{BB} {BW} walls two wall_with_contacts", {},
     "Fix rotation/retard: walls count must be an integer >= 1, got 'two'"),
    (f"{BB} {BW} walls 0", {}, "Fix rotation/retard: walls count must be an integer >= 1, got '0'"),
    (f"{BB} {BW} walls 3 wall_with_contacts", {},
     "Fix rotation/retard: walls 3 needs 3 fix IDs, found 1"),
    (f"{BB} {BW} walls 1 wall_with_contacts walls 1 wall_with_contacts", {},
     "Fix rotation/retard: keyword 'walls' given twice"),
    (f"{BB} {BW} walls 1 nowall", {},
     "Fix rotation/retard: walls names fix ID 'nowall', which does not exist"),
    (f"{BB} {BW} walls 1 gravity", {},
     "Fix rotation/retard: walls fix 'gravity' has style gravity, expected wall/gran or "
     "wall/gran/region (or their /opt)"),
    (f"{BB} {BW} walls 1 wall_plain", {},
     "Fix rotation/retard: wall fix 'wall_plain' has no per-atom contact data; add the "
     "'contacts' keyword to it"),
    (f"{BB} {BW} pair_contacts", {},
     "Fix rotation/retard: keyword 'pair_contacts' needs auto, list, touch or sweep"),
    (f"{BB} {BW} pair_contacts fast", {},
     "Fix rotation/retard: pair_contacts must be auto, list, touch or sweep, got 'fast'"),
    (f"{BB} {BW} pair_contacts list", {},
     "Fix rotation/retard: pair_contacts list cannot read the pair style's contact list: pair "
     "style granular keeps no contact list (granular/opt does, in atomic systems)"),
    (f"{BB} {BW} pair_contacts touch", {"pair": "zero"},
     "Fix rotation/retard: pair_contacts touch cannot read the pair style's touch flags: pair "
     "style zero is not granular, granular/opt, gran/hooke/history or gran/hertz/history"),
    (f"{BB} {BW} pair_contacts touch", {"pair": "jkr"},
     "Fix rotation/retard: pair_contacts touch cannot read the pair style's touch flags: pair "
     "style granular keeps contacts beyond overlap"),
    (f"{BB} {BW}", {"style": "atomic"},
     "Fix rotation/retard requires per-atom radius, rmass and omega (atom_style sphere)"),
    (f"{BB} {BW}", {"comm": "no", "pair": "zero"},
     "Fix rotation/retard requires ghost velocities: use 'comm_modify vel yes'"),
]


@pytest.mark.parametrize("args,variables,message", CASES, ids=[c[2][21:60] for c in CASES])
def test_bad_input_stops_with_its_message(args, variables, message, refused):
    code, output = refused(DECK, {"args": args, **variables})
    assert code == 1 and f"ERROR: {message}" in output


def test_a_contact_list_from_no_force_call_stops_the_run(refused):
    # pair_modify compute no: the list is never filled; every rank finds it
    # stale on its own (error->one, no collective check each step)
    code, output = refused(DECK, {"args": f"{BB} {BW} pair_contacts list", "pair": "hooke_off"})
    assert code != 0
    assert ("ERROR on proc 0: Fix rotation/retard: pair style granular/opt's contact list is "
            "not from this step's force call (is the pair style's compute turned off?); rerun "
            "with pair_contacts sweep") in output


def test_the_scaffold_itself_runs_with_good_arguments(out):
    run_deck(DECK, out, {"args": f"{BB} {BW} walls 1 wall_with_contacts"})
