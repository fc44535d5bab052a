"""Release references: one settled fill, draws told apart by a 1e-9 m nudge.

A scene reference made from independent seeds (tests/reference/<scene>.yaml)
carries the scatter of whole fills. At tiny that scatter hides a 10 % change
of the balls' friction: in the chute the released mass slides on the bed, and
its internal friction moves the flow less than another fill does
(results/reference_sensitivity.md). A release reference removes the fills'
scatter. Every draw starts from one settled fill, committed as a LAMMPS data
file under tests/reference/starts/. The draws differ by a seeded nudge of every
ball by up to 1e-9 m (decks/include/nudge.in, `-var nudge K`). The quantities
are the mass centre's travel, drop and speed at `t_check` after the release,
from mass_centre.txt (decks/include/mass_centre_log.in, full precision).

Why this separates physics from chaos: a nudge grows at the flow's Lyapunov
rate (in the tiny chute from 1e-9 m to 5e-5 m median in 0.1 s, and to a
ball's size by 0.3 s), so at t_check the nudges' scatter is the chaos of the
flow's first moments. A change of summation order (2 ranks, another compiler)
starts at 1e-16 m and grows at the same rate, 1e7 times below the nudges at
any time; a change of a contact coefficient moves every contact's force at
once, far above them. A 2-rank draw of the test nudge is a draw like any
other (tests/scenes/test_reference_values.py runs it).

The start file is made once by ``python -m workflows.checks.reference make
SCENE`` (seed START_SEED, the deck's settle only) and its SHA-256 is kept in
the reference; a reference whose start has changed is refused.
"""

from __future__ import annotations

import hashlib
from functools import partial
from pathlib import Path

import numpy as np

from workflows.engines.deck_runner import PROJECT_ROOT, run_deck

START_DIR = PROJECT_ROOT / "tests" / "reference" / "starts"
START_SEED = 1


def release_quantities(out: Path, t_check: float, flow_axis: int | None, up_axis: int) -> dict:
    """The mass centre's drop, travel along FLOW_AXIS (None: no flow direction) and speed, and the
    kinetic energy, at T_CHECK after the log's first row (the release)."""
    log = np.loadtxt(out / "mass_centre.txt", ndmin=2)
    time, centre, velocity = log[:, 1] - log[0, 1], log[:, 2:5], log[:, 5:8]
    if time[-1] < t_check:
        raise ValueError(f"{out / 'mass_centre.txt'} ends at t = {time[-1]:g} s, before t_check = {t_check:g} s")
    at = [float(np.interp(t_check, time, centre[:, k])) for k in range(3)]
    speed = float(np.linalg.norm([np.interp(t_check, time, velocity[:, k]) for k in range(3)]))
    quantities = {"drop": centre[0, up_axis] - at[up_axis], "speed": speed,
                  "kinetic_energy": float(np.interp(t_check, time, log[:, 8]))}
    if flow_axis is not None:
        quantities["travel"] = at[flow_axis] - centre[0, flow_axis]
    return quantities


def has_start_file(scene: str) -> bool:
    """Whether SCENE is a release reference that starts from a committed fill (the drum's does not)."""
    return scene in RELEASES and RELEASES[scene][2] is not None


def start_file(scene: str) -> Path:
    return START_DIR / f"{scene}.data"


def start_digest(scene: str) -> str:
    return hashlib.sha256(start_file(scene).read_bytes()).hexdigest()


def _start_relative(scene: str) -> str:
    return str(start_file(scene).relative_to(PROJECT_ROOT))


# scene -> (deck, the flow's variables, the settle's variables (None: the deck's own start is the same
# on any machine, and the nudge acts on it), t_check [s], flow axis, up axis). The
# flow's variables hold the stock scene's (reference.py's SCENES) and t_flow just past t_check.
# t_check: where the nudges' scatter has grown a few hundred times (chaos has begun) and is still
# below 1e-5 of the travel (measured with the scene's first 8 nudges; see the module's doc).
RELEASES = {
    "chute_release": ("decks/chute.in", {"dam": 1, "t_flow": 0.12}, {"dam": 1}, 0.1, 0, 2),
    "psm_release": ("decks/psm.in", {"t_flow": 0.12}, {}, 0.1, 0, 2),
    # (the channel's flow is faster: by 0.1 s the nudges' scatter is 1e-4 of the travel)
    "channel_release": ("decks/channel.in", {"angle": 50, "cs": "cs4", "t_flow": 0.07},
                        {"angle": 50, "cs": "cs4"}, 0.05, 0, 2),
    # (2-D, in t* = sqrt(d_s/g); x down the incline, y up. Walton-Braun discs: the nudges' scatter grows
    # 1e3 times faster than the chute's in t*, and at 0.2 t* has already reached a friction change's shift)
    "bidisperse_release": ("decks/bidisperse.in", {"ratio": 3, "vs": 0.6, "t_end": 0.15}, {"ratio": 3, "vs": 0.6},
                           0.1, 0, 1),
    # (the poured heap's discs at the end of the pour, with rotation retarded as in the deck's default;
    # they are still falling and spreading: its flow has no direction, and its mass centre falls)
    "heap_release": ("decks/validation/heap.in", {"settle_time": 0.03}, {}, 0.02, None, 1),
    # (the polygon model, the drum's default, non-convex set: the generator's placement is the start, the
    # same on any machine, so there is no start file and the nudge acts at t = 0; the grains fall under
    # the settle's drag onto the ring; by 0.3 s a friction change's shift is within 15 sd of the nudges')
    "drum_release": ("decks/drum.in", {"shapes": "nonconvex", "protocol": "rotate", "settle": 0.25, "turns": 0.001},
                     None, 0.2, None, 1),
}


def release_scenes() -> dict:
    """RELEASES as entries of reference.SCENES: (deck, variables, seed variable, quantities)."""
    scenes = {}
    for scene, (deck, flow, _, t_check, flow_axis, up_axis) in RELEASES.items():
        variables = {**flow, "mass_centre_log": 1}
        if has_start_file(scene):
            variables["start_in"] = _start_relative(scene)
        scenes[scene] = (deck, variables, "nudge",
                         partial(release_quantities, t_check=t_check, flow_axis=flow_axis, up_axis=up_axis))
    return scenes


def make_start(scene: str) -> Path:
    """Settle the scene's fill at START_SEED and write it as tests/reference/starts/SCENE.data."""
    import tempfile

    from postprocess.io.output import write_atomic

    deck, _, settle, _, _, _ = RELEASES[scene]
    START_DIR.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        data = Path(tmp) / "start.data"
        run_deck(deck, Path(tmp) / "settle", {**settle, "seed": START_SEED, "settle_only": 1,
                                              "start_out": str(data)}, timeout=1800)
        # (write_data's first line carries the date and the LAMMPS version: the digest is of the fill)
        lines = data.read_text().splitlines(keepends=True)
        text = f"LAMMPS data file: the settled fill of {deck} at seed {START_SEED} (release reference)\n"
        write_atomic(start_file(scene), (text + "".join(lines[1:])).encode())
    return start_file(scene)


def check_start(scene: str, reference: dict) -> None:
    """Refuse a release reference whose start file is not the one it was made from."""
    if not has_start_file(scene):
        return
    path = start_file(scene)
    if not path.is_file():
        raise FileNotFoundError(f"{scene}: the start file {path} is missing; "
                                f"`python -m workflows.checks.reference make {scene}` writes it")
    if reference.get("start_sha256") != start_digest(scene):
        raise ValueError(f"{scene}: {path} is not the start this reference was made from "
                         f"(sha256 {start_digest(scene)[:12]}, reference {str(reference.get('start_sha256'))[:12]}); "
                         "remake the reference")
