"""fix wall/walton-braun's pieces: half-planes (with an edge), arcs, moving pieces.

A disc held in place against the pieces (tests/plugins/walton_braun/wall_pieces.in):
on first loading the Walton-Braun normal force is k_L x overlap, along the
normal from the touched surface to the disc's centre; each piece's force is
its vector's part. The foot of study 003 rounded by an arc (a half-plane, an
arc, a half-plane) gives one contact of the same force wherever along it the
disc touches at the same overlap. A moving piece drags a disc at rest by the
tangential spring, k_S x |v| x time.
"""

import math

import numpy as np
import pytest

from workflows.engines.deck_runner import DeckError, run_deck

DECK = "tests/plugins/walton_braun/wall_pieces.in"
KL, R = 1e5, 0.005


def touch(tmp_path, pieces, x, y, **extra):
    """The force of each piece on the disc (rows) at the last step, the disc's force and its torque."""
    out = tmp_path / f"run{len(list(tmp_path.iterdir()))}"
    # (a leading space: LAMMPS reads a command-line value that starts with '-' as a switch)
    run_deck(DECK, out, {"pieces": pieces, "pos": f" {x!r} {y!r}", **extra})
    rows = [line.split() for line in (out / "pieces.txt").read_text().splitlines() if not line.startswith("#")]
    blocks, k = [], 0
    while k < len(rows):
        n = int(rows[k][1])
        blocks.append([float(r[1]) for r in rows[k + 1:k + 1 + n]])
        k += n + 1
    on_pieces = np.array(blocks[-1]).reshape(-1, 3)[:, :2]
    _, fx, fy, tz = map(float, (out / "disc.txt").read_text().splitlines()[-1].split())
    return -on_pieces, np.array([fx, fy]), tz


def test_a_halfplane_is_a_plane_on_its_face_and_nothing_beyond_its_end(tmp_path):
    plane, _, _ = touch(tmp_path, "plane 0 0 0 0 1 0", 0.3, R - 1e-3)
    half, _, _ = touch(tmp_path, "halfplane 0 0 0 0 1 0 1 0 0", 0.3, R - 1e-3)
    assert half == pytest.approx(plane) and plane[0] == pytest.approx([0.0, KL * 1e-3])
    beyond, _, _ = touch(tmp_path, "halfplane 0 0 0 0 1 0 1 0 0", -0.001, R - 1e-3)
    assert np.abs(beyond).max() == 0.0


def test_a_halfplane_edge_pushes_from_its_edge_line(tmp_path):
    # centre 4 mm from the edge point (0, 0), at 30 deg below the face's direction's opposite
    d, a = 0.004, math.radians(210)
    force, on_disc, _ = touch(tmp_path, "halfplane 0 0 0 0 1 0 1 0 0 edge", d * math.cos(a), d * math.sin(a))
    assert force[0] == pytest.approx(KL * (R - d) * np.array([math.cos(a), math.sin(a)]), rel=1e-12)
    assert on_disc == pytest.approx(force[0])


def test_an_arc_is_touched_from_inside_within_its_sector_only(tmp_path):
    radius, overlap = 0.05, 4e-4
    for degrees, inside in ((-100, True), (-60, False)):
        a = math.radians(degrees)
        rho = radius - R + overlap
        force, _, _ = touch(tmp_path, f"arc 0 0 {radius} -120 -90", rho * math.cos(a), rho * math.sin(a))
        expected = KL * overlap * -np.array([math.cos(a), math.sin(a)]) if inside else np.zeros(2)
        assert force[0] == pytest.approx(expected, rel=1e-9, abs=1e-12)


def fillet(radius, theta=math.radians(30)):
    """The foot of decks/bidisperse.in (the flat y = 0 for x > 0, the incline rising to the left)
    rounded by an arc of `radius`: its pieces and its centre."""
    cx = radius * math.tan(theta / 2)
    s, c = math.sin(theta), math.cos(theta)
    t2 = (cx - radius * s, radius - radius * c)
    pieces = (f"halfplane {cx!r} 0 0 0 1 0 1 0 0 arc {cx!r} {radius!r} {radius!r} {-90 - 30} -90 "
              f"halfplane {t2[0]!r} {t2[1]!r} 0 {s!r} {c!r} 0 {-c!r} {s!r} 0")
    return pieces, (cx, radius)


# (the joints themselves, where = 0 and 1, are 1e-9 inside the arc: exactly on a joint, round-off
# decides which of the two tangent pieces holds the ball)
@pytest.mark.parametrize("where", [-0.4, -0.05, 1e-9, 0.3, 0.7, 1 - 1e-9, 1.05, 1.6])
def test_a_rounded_foot_gives_one_contact_of_the_same_force_all_along(tmp_path, where):
    """`where` runs along the surface: < 0 on the incline, 0..1 on the arc, > 1 on the flat."""
    radius, overlap = 0.03, 5e-4
    pieces, (cx, cy) = fillet(radius)
    theta = math.radians(30)
    if 0 <= where <= 1:    # on the arc: from the incline's tangent point (-120 deg) to the flat's (-90)
        a = math.radians(-120 + 30 * where)
        rho = radius - R + overlap
        x, y, normal = cx + rho * math.cos(a), cy + rho * math.sin(a), -np.array([math.cos(a), math.sin(a)])
    elif where > 1:
        x, y, normal = cx + (where - 1) * 0.05, R - overlap, np.array([0.0, 1.0])
    else:
        n = np.array([math.sin(theta), math.cos(theta)])
        t2 = np.array([cx - radius * n[0], radius - radius * n[1]])
        up = np.array([-math.cos(theta), math.sin(theta)])
        x, y = t2 + (-where) * 0.05 * up + (R - overlap) * n
        normal = n
    force, on_disc, _ = touch(tmp_path, pieces, float(x), float(y))
    touching = [k for k in range(3) if np.abs(force[k]).max() > 0]
    assert len(touching) == 1
    assert on_disc == pytest.approx(KL * overlap * normal, rel=1e-9, abs=1e-9)


def test_a_moving_piece_drags_a_disc_at_rest(tmp_path):
    # the floor slides at +0.01 in x under a disc 1e-3 deep in it: after 100 steps of 1e-6 the
    # tangential spring holds k_S x 0.01 x 1e-4 = 0.1 (below the Coulomb cap 0.5 x 100)
    force, _, torque = touch(tmp_path, "plane 0 0 0 0 1 0 move 0.01 0 0", 0.0, R - 1e-3, steps=100)
    assert force[0][0] == pytest.approx(KL * 0.01 * 100e-6, rel=1e-9)
    assert force[0][1] == pytest.approx(KL * 1e-3)
    assert torque == pytest.approx(R * force[0][0], rel=1e-9)    # r x F, the contact R below the centre
    # a halfplane moving along its normal: its face (and edge) go with it
    moved, _, _ = touch(tmp_path, "halfplane 0 0 0 0 1 0 1 0 0 move 0 10 0", 0.3, R - 1e-3, steps=100)
    assert moved[0][1] == pytest.approx(KL * 2e-3, rel=1e-9)    # 1e-3 of overlap and the 1e-3 it rose


@pytest.mark.parametrize("pieces, message", [
    ("arc 0 0 0 -120 -90", "fix wall/walton-braun: arc 1 needs R > 0"),
    ("arc 0 0 0.1 -90 -120", "fix wall/walton-braun: arc 1 needs from < to <= from + 360 (degrees)"),
    ("move 0 1 0 plane 0 0 0 0 1 0", "fix wall/walton-braun: move must follow the piece it moves"),
    ("halfplane 0 0 0 0 1 0 0 2 0", "fix wall/walton-braun: halfplane 1 needs a direction t not along its normal"),
    ("halfplane 0 0 0 0 1 0", "fix wall/walton-braun: halfplane needs px py pz nx ny nz tx ty tz"),
    ("cylinder 0 0 1", "fix wall/walton-braun: unknown keyword cylinder (use kt, plane, halfplane, arc or move)"),
])
def test_bad_pieces_are_refused_by_name(tmp_path, pieces, message):
    with pytest.raises(DeckError) as caught:
        touch(tmp_path, pieces, 0.0, 0.1)
    assert message in str(caught.value)
