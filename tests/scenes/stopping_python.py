"""GA_PYTHON for the checkpoint tests: workflows.engines.checkpoint, stopping the run at a set boundary.

The decks call ``${ga_python} -m MODULE ...``, the checkpoints' module among others
(decks/include/checkpoint*.in). With GA_PYTHON="python tests/scenes/stopping_python.py" every
module runs as usual, and every action of workflows.engines.checkpoint, except:

- ``budget`` (-var max_wall_s > 0) never shortens a chunk, so the chunks are those of a run
  without max_wall_s, and it answers "out of time" at the STOP_AT_STEP0-th chunk of the run that
  starts at step 0: a stop before a stage's first run, after the deck's commands between stages;
- ``seal`` of a checkpoint in stage KILL_AT_SEAL_STAGE kills the whole process group first
  (SIGKILL), so that the newest checkpoint is the one before it, such as the end of the stage
  before.

Where the wall clock or a poll would pick the stop, these pin it to the step.
"""

from __future__ import annotations

import os
import runpy
import signal
import sys
from pathlib import Path


def _budget(out: Path, step: int) -> None:
    answer = ""
    if step == 0:
        count = out / "checkpoint" / "stopping_python.step0"
        calls = int(count.read_text()) + 1 if count.is_file() else 1
        count.write_text(str(calls))
        if calls == int(os.environ.get("STOP_AT_STEP0", "0")):
            answer = "variable ckpt_out_of_time equal 1"
    (out / "checkpoint" / "budget.in").write_text(answer + "\n")


def main(argv: list[str]) -> None:
    if len(argv) < 2 or argv[0] != "-m":
        sys.exit(f"stopping_python: expected -m MODULE ..., got {argv}")
    module, action = argv[1], argv[2:]
    if module == "workflows.engines.checkpoint" and action[:1] == ["budget"]:
        _budget(Path(action[1]), int(action[2]))
        return
    if module == "workflows.engines.checkpoint" and action[:1] == ["seal"] \
            and action[2] == os.environ.get("KILL_AT_SEAL_STAGE"):
        os.killpg(os.getpgid(0), signal.SIGKILL)
    # (as python -m: the working directory, the project root, first on the path)
    sys.path.insert(0, os.getcwd())
    sys.argv = [module, *action]
    runpy.run_module(module, run_name="__main__", alter_sys=True)


if __name__ == "__main__":
    main(sys.argv[1:])
