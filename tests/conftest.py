import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ.setdefault("OMP_NUM_THREADS", "1")


@pytest.fixture
def out(tmp_path):
    """A fresh output folder for one deck run."""
    return tmp_path / "out"


@pytest.fixture
def refused(out):
    """Run a deck that must stop; returns (exit code, its output). The table-driven
    bad-input tests of every deck and style assert their exact messages on it."""
    from workflows.engines.deck_runner import DeckError, run_deck

    def run(deck, variables=None, nprocs=1):
        with pytest.raises(DeckError) as err:
            run_deck(deck, out, variables, nprocs)
        return err.value.returncode, err.value.output

    return run


# The study-001 scenes at tiny and the outputs an exact change must keep to
# the byte: (deck variables, output files).
STUDY_001_OUTPUTS = {"chute": ({"dam": 1}, ("forces.txt", "dump.flow", "dump.deposit")),
                     "psm": ({}, ("forces.txt", "dump.flow")),
                     "channel": ({}, ("forces.txt", "dump.flow"))}


@pytest.fixture
def scene_outputs(out):
    """Run a study-001 scene at tiny with extra variables; its outputs' bytes by file name."""
    from workflows.engines.deck_runner import run_deck

    def run(scene, label, variables):
        extra, names = STUDY_001_OUTPUTS[scene]
        run_deck(f"decks/{scene}.in", out / label, {"preset": "tiny", **extra, **variables})
        return {name: (out / label / name).read_bytes() for name in names}

    return run
