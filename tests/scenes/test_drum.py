"""decks/drum.in (study 002): the clump model's friction, a pile turning with the drum,
no grain leaving the drum serial and on two ranks, exact bulk energies, and bad input."""

import json
import math

import numpy as np
import pytest

from postprocess.io.dump import iter_frames
from workflows.engines.deck_runner import run_deck
from workflows.geometry.drum_clumps import fill_polygon

DECK = "decks/drum.in"
MU = 0.5
KN = 1e9 / 8 * 0.01          # the small preset's disc-pair stiffness


def write_rectangle_clump(folder, width, height, disc_radius):
    """One rectangular clump resting on y = 0 (its bottom discs touch the plane)."""
    corners = np.array([[-width / 2, 0], [width / 2, 0], [width / 2, height], [-width / 2, height]])
    clump = fill_polygon(corners, disc_radius, disc_radius, 5000.0)
    lines = ["rectangle clump", "", f"{len(clump.centres)} atoms", "1 atom types", "",
             "-1 1 xlo xhi", "-0.05 0.5 ylo yhi", "-0.05 0.05 zlo zhi", "", "Atoms # sphere", ""]
    for k, ((x, y), w) in enumerate(zip(clump.centres, clump.weights), start=1):
        rho = w / (4 / 3 * math.pi * clump.disc_radius ** 3)
        lines.append(f"{k} 1 {2 * clump.disc_radius:.17g} {rho:.17g} {x:.17g} {y + 1e-6:.17g} 0")
    lines += ["", "Molecules", ""] + [f"{k} 1 0 0 0" for k in range(1, len(clump.centres) + 1)]
    (folder / "clump.data").write_text("\n".join(lines) + "\n")
    c = clump.centre
    (folder / "clump.rigid").write_text(
        "1\n1 " + " ".join(repr(float(v)) for v in (clump.mass, c[0], c[1] + 1e-6, 0.0, *clump.inertia))
        + " 0 0 0 0 0 0 0 0 0\n")
    return clump


@pytest.mark.parametrize("offset", [-2.0, 2.0])
def test_a_flat_clump_on_a_tilted_plane_holds_below_and_slides_above_atan_mu(tmp_path, offset):
    write_rectangle_clump(tmp_path, 0.03, 0.012, 0.003)
    tilt = math.degrees(math.atan(MU)) + offset
    out = tmp_path / "out"
    out.mkdir()
    run_deck("tests/scenes/drum_incline.in", out,
             {"data": tmp_path / "clump.data", "bodies": tmp_path / "clump.rigid", "tilt": tilt,
              "kn": KN, "e": 0.3, "mu": MU, "dt": 1e-5, "t_end": 0.6})
    track = np.loadtxt(out / "track.txt")
    t, x = track[:, 1], track[:, 2]
    th = math.radians(tilt)
    if offset < 0:
        # held: after the springs take the load (tens of micrometres, under 1 % of
        # R_mean) it does not move at all
        assert np.ptp(x) < 1e-4
        assert np.ptp(x[t > 0.3]) < 1e-9
    else:
        late = t > 0.1
        accel = 2 * np.polyfit(t[late], x[late], 2)[0]
        expected = 9.81 * (math.sin(th) - MU * math.cos(th))
        assert accel == pytest.approx(expected, rel=0.02)


def tiny_rotation(out, nprocs, omega=math.pi / 20, model="clump"):
    # tiny's turns (0.05) at pi/20 are 2 s of drum time after the 0.5 s drop
    return run_deck(DECK, out, {"model": model, "shapes": "nonconvex", "protocol": "rotate", "omega": omega}, nprocs)


# per model: how far inside the wall's faces a centre stays, and when and how closely the pile turns
# with the drum at omega r. The clump model's bumpy wall holds the pile to 1 % from t = 1 s; on the
# polygon model's flat faces the particles on the steeper faces slide a little (measured 0.98-1.00
# after the first rearrangement, 1.3-1.6 s)
TURNING = {"clump": (lambda facts: 0.5 * facts["disc_radius"], 1.0, 0.01),
           "polygon": (lambda facts: 0.0, 1.75, 0.03)}


@pytest.mark.parametrize("model", ["clump", "polygon"])
@pytest.mark.parametrize("nprocs", [1, 2])
def test_tiny_drum_keeps_every_grain_inside_serial_and_on_two_ranks(out, nprocs, model):
    tiny_rotation(out, nprocs, model=model)
    facts = json.loads((out / "particles.json").read_text())
    clearance, settled, tolerance = TURNING[model]
    frames = list(iter_frames(out / "dump.drum.zst"))
    assert frames[-1].time == pytest.approx(2.5, abs=1e-9) and len(frames) == 251
    apothem = facts["drum_radius"] * math.cos(math.pi / 40)
    for frame in frames:
        assert frame.natoms == 40
        assert np.hypot(frame["x"], frame["y"]).max() < apothem - clearance(facts)
    if nprocs == 1 or model == "polygon":
        ratios = [np.sum(np.hypot(f["vx"], f["vy"])) / np.sum(math.pi / 20 * np.hypot(f["x"], f["y"]))
                  for f in frames if settled <= f.time <= 2.5]
        assert np.median(ratios) == pytest.approx(1.0, abs=tolerance)


@pytest.mark.parametrize("model", ["clump", "polygon"])
def test_bulk_energies_are_exact_in_free_fall(out, model):
    # no settling drag: 1/2 M (g t)^2 and a drop of g t^2 / 2 at t = 0.005 s, no spin
    run_deck(DECK, out, {"model": model, "shapes": "nonconvex", "protocol": "rotate", "settle": 0.01,
                         "settle_speed": 1e12, "turns": 1e-4})
    facts = json.loads((out / "particles.json").read_text())
    energy = np.loadtxt(out / "energy.txt")
    row = energy[np.isclose(energy[:, 1], 0.005)][0]
    mass = facts["density"] * facts["solid_area"]
    assert row[5] == pytest.approx(0.5 * mass * (9.81 * 0.005) ** 2, rel=1e-6)
    assert energy[0, 4] - row[4] == pytest.approx(0.5 * 9.81 * 0.005 ** 2, rel=1e-6)
    assert abs(row[6]) < 1e-12


@pytest.mark.parametrize("variables,message", [
    ({"shapes": "square"}, "drum: -var shapes must be round, convex or nonconvex, got square"),
    ({"omega": 0}, "drum: -var omega must be > 0 rad/s, got 0"),
    ({"omega": -0.1}, "drum: -var omega must be > 0 rad/s, got -0.1"),
    ({"protocol": "spin"}, "drum: -var protocol must be repose or rotate, got spin"),
    ({"drum_radius": 0.05}, "the fill does not fit in the drum: 40 particles"),
    # the clump model's discs (the polygon model has none)
    ({"model": "clump", "disc_radius": 0.6, "spacing": 1.0}, "the disc spacing 0.01225 m is larger than the smallest particle"),
    ({"model": "clump", "spacing": 0.6}, "drum: -var spacing 0.6 is over twice the disc radius 0.25: the outline would have gaps"),
    ({"e": 0}, "drum: -var e must be in (0, 1], got 0"),
    ({"clip": "sideways"}, "drum: -var clip must be ordered or facing, got sideways"),
])
def test_bad_input_stops_before_any_run(refused, variables, message):
    code, output = refused(DECK, variables)
    assert code == 2 and message in output
    assert "Setting up Verlet run" not in output
