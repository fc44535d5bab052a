"""The drum deck's per-run logs: energy.txt and stages.txt (decks/drum.in, "Outputs").

energy.txt (fix ave/time): TimeStep time drum_omega com_x com_y e_trans e_rot,
every 0.005 s (study 002, section 3.3). stages.txt: one line per stage of the
rotation protocol, "index start_time name".
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

ENERGY_COLUMNS = ("timestep", "time", "drum_omega", "com_x", "com_y", "e_trans", "e_rot")


@dataclass(frozen=True)
class DrumLog:
    time: np.ndarray
    drum_omega: np.ndarray
    com_x: np.ndarray
    com_y: np.ndarray
    e_trans: np.ndarray
    e_rot: np.ndarray

    def omega_at(self, t: float) -> float:
        """The drum's angular velocity at time t (the log's nearest earlier row)."""
        k = int(np.searchsorted(self.time, t + 1e-9 * max(1.0, abs(t)), side="right")) - 1
        return float(self.drum_omega[max(k, 0)])


def read_energy(path) -> DrumLog:
    path = Path(path)
    try:
        data = np.loadtxt(path, comments="#", ndmin=2)
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: not a drum energy log ({exc})") from None
    if data.shape[1] != len(ENERGY_COLUMNS) or len(data) == 0:
        raise ValueError(f"{path}: a drum energy log has {len(ENERGY_COLUMNS)} columns "
                         f"({' '.join(ENERGY_COLUMNS)}), got {data.shape[1]} in {len(data)} rows")
    # stage boundaries write one row twice (the end of a run and the start of the next)
    _, first = np.unique(data[:, 0], return_index=True)
    data = data[np.sort(first)]
    return DrumLog(*(data[:, k] for k in range(1, 7)))


@dataclass(frozen=True)
class Stage:
    index: int
    start: float
    name: str


def read_stages(path) -> list[Stage]:
    path = Path(path)
    stages = []
    try:
        lines = path.read_text().splitlines()
    except OSError as exc:
        raise ValueError(f"{path}: cannot read the stages ({exc.strerror})") from None
    for number, line in enumerate(lines, start=1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) != 3:
            raise ValueError(f"{path}:{number}: a stage line is 'index start_time name', got {line!r}")
        stages.append(Stage(int(parts[0]), float(parts[1]), parts[2]))
    if not stages:
        raise ValueError(f"{path}: no stages")
    return stages


def cycles_start(stages: list[Stage]) -> float:
    """Start time of the stop-and-go cycles (the first ramp up) of a repose run."""
    for stage in stages:
        if stage.name == "up":
            return stage.start
    raise ValueError("the stages hold no stop-and-go cycle (no 'up' stage): not a repose run")
