"""The study-001 chute's scalars from one run folder, whichever engine wrote it.

Read from ``forces.txt`` (the dam's force, study 001 eq. 4: normal = F . n
with n the face normal pointing down-slope), ``dump.flow`` (runout front and
mu_global = H_cm / L_cm, ``postprocess runout``) and ``dump.deposit``
(deposit width across the chute: the 1st to 99th percentile of y, so that a
few balls bounced to a side wall do not set it). Both decks/chute.in and
decks/liggghts/chute.liggghts write these files with the same columns.
"""

from __future__ import annotations

import math
import re
from pathlib import Path


from postprocess.impact import Impact
from postprocess.io.dump import iter_frames, read_last
from postprocess.io.forcefile import read_force_file
from postprocess.runout import Runout
from postprocess.spread import Spread
from workflows.geometry.chute_geometry import ChuteGeometry

_LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def dam_normal(angle_deg: float) -> tuple[float, float, float]:
    """Unit normal of the dam's front face, pointing down-slope (the dam stands normal to the bed)."""
    theta = math.radians(angle_deg)
    return (math.cos(theta), 0.0, -math.sin(theta))


def loop_rate(log: Path) -> dict:
    """Atom-steps per second of the runs in a LAMMPS or LIGGGHTS log ("Loop time of ..." lines)."""
    seconds = atom_steps = 0.0
    procs = None
    for line in Path(log).read_text(errors="replace").splitlines():
        m = _LOOP.match(line.strip())
        if m:
            seconds += float(m.group(1))
            procs = int(m.group(2))
            atom_steps += int(m.group(3)) * int(m.group(4))
    if seconds <= 0:
        raise ValueError(f"{log}: no timed run (no 'Loop time of' line)")
    return {"loop_s": seconds, "atom_steps": atom_steps, "procs": procs,
            "atom_steps_per_s": atom_steps / seconds}


def chute_metrics(run_dir: Path, angle: float, density: float, dt: float) -> dict:
    """Peak normal force on the dam, its time, impulse, runout front, mu_global, deposit width."""
    run_dir = Path(run_dir)
    impact = Impact(normal=dam_normal(angle)).run([read_force_file(run_dir / "forces.txt")])
    dam = impact.results.obstacles["forces"]
    runout = Runout(flow_axis="x", vertical_axis="z", density=density, dt=dt)
    runout.run(iter_frames(run_dir / "dump.flow"))
    deposit = read_last(run_dir / "dump.deposit")
    geometry = ChuteGeometry.from_decks(angle)
    return {
        "peak_normal_force_N": dam["peak_normal"],
        "time_of_peak_s": dam["time_of_peak"],
        "peak_shear_force_N": dam["peak_shear"],
        "impulse_normal_Ns": dam["impulse_normal"],
        "runout_front_x_m": runout.results.front,
        "runout_past_transition_m": runout.results.front - geometry.x_start_of_runout,
        "centre_of_mass_travel_m": runout.results.L_cm,
        "centre_of_mass_drop_m": runout.results.H_cm,
        "mu_global": runout.results.mu_global,
        "deposit_width_m": Spread().run([deposit]).results.lateral_width,
        "atoms_deposit": int(deposit.natoms),
        "_dam_series": dam,
    }
