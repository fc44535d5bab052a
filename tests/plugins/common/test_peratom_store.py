"""The common per-atom store: a restart read back with another width stops with both widths."""

import pytest

from workflows.engines.deck_runner import run_deck

DECK = "tests/plugins/common/peratom_store_restart.in"


def test_same_width_reads_back(out):
    run = run_deck(DECK, out, {"width_after": 3})
    assert "read back with width 3" in run.output


@pytest.mark.parametrize("width", [2, 5])
def test_another_width_names_both(refused, width):
    _, output = refused(DECK, {"width_after": width})
    assert f"Fix walton-braun/history: the restart file holds 3 values per atom, this run needs {width}" in output


def test_width_must_be_an_integer(refused):
    _, output = refused(DECK, {"width_after": "wide"})
    assert "Fix walton-braun/history: width expects an integer, got 'wide'" in output
