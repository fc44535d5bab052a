"""pair_style polygon/area, fix polygon/shape, fix nve/polygon (study 002's polygonal DEM, section 2.1).

Through decks/validation/polygon_forces.in, against:
* a peer built on shapely (GEOS), sharing no code with the plugin, in both
  clipping orders (pair_style ... clip ordered|facing): each part
  pair's overlap area, centroid and outline crossings, then eqs. 1-2, the
  tangential dashpot (the spring starts unstretched) and the torques, summed
  per particle, for a scene of convex particles and three-part L-shaped
  clusters, moving and spinning;
* a block on a fixed floor (a wall): it holds below atan(mu), and slides at
  g (sin - mu cos) above it, at g sin without friction;
* Newton's third law and the balance of torques about the origin;
* two ranks against one, after 400 steps with the tangential springs loaded;
* a restart in the middle against a run without a break (the same bytes),
  in both clipping orders (the order comes back from the restart file);
* bad scenes and bad styles, refused with the message a user reads.
"""

import json
import math

import numpy as np
import pytest
from shapely.geometry import Polygon as ShapelyPolygon

from workflows.engines.deck_runner import DeckError, run_deck

DECK = "decks/validation/polygon_forces.in"
Y, GAMMA, MU, DENSITY = 1e9, 0.3, 0.5, 5000.0


def _irregular(rng, n, radius, centre):
    """Study 002's irregular convex polygon: corners on a stretched, turned circle (section 2.2)."""
    while True:
        angles = np.sort(rng.uniform(0, 2 * np.pi, n))
        gaps = np.diff(np.r_[angles, angles[0] + 2 * np.pi])
        if gaps.min() > 0.5 * 2 * np.pi / n:
            break
    stretch, turn = 1 + 0.5 * rng.uniform(), rng.uniform(0, 2 * np.pi)
    x, y = stretch * radius * np.cos(angles), radius * np.sin(angles)
    c, s = np.cos(turn), np.sin(turn)
    return np.c_[centre[0] + c * x - s * y, centre[1] + s * x + c * y]


def _l_cluster(rng, size, centre):
    """Three unit squares in an L, scaled, turned and moved: a non-convex particle of three convex parts."""
    squares = [np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float) + off for off in ([0, 0], [1, 0], [0, 1])]
    turn = rng.uniform(0, 2 * np.pi)
    rot = np.array([[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]])
    return [(size * (sq - 2 / 3)) @ rot.T + centre for sq in squares]


def scene(seed=3, rows=4, cols=5, spacing=0.9):
    """A grid of particles close enough that neighbours overlap, with random velocities and spins."""
    rng = np.random.default_rng(seed)
    particles = []
    for r in range(rows):
        for c in range(cols):
            centre = np.array([c * spacing, r * spacing]) + rng.uniform(-0.05, 0.05, 2)
            parts = (_l_cluster(rng, 0.4, centre) if (r + c) % 3 == 0 else
                     [_irregular(rng, int(rng.integers(3, 11)), 0.5, centre)])
            particles.append({"parts": [p.tolist() for p in parts], "velocity": rng.uniform(-1, 1, 2).tolist(),
                              "omega": float(rng.uniform(-3, 3))})
    return {"particles": particles}


def _moments(corners):
    p = ShapelyPolygon(corners)
    return p.area, np.array(p.centroid.coords[0])


def peer_forces(sc):
    """Per particle (force x, force y, torque z) from eqs. 1-2 and the tangential dashpot, with shapely's overlaps."""
    bodies = []
    for p in sc["particles"]:
        moments = [_moments(c) for c in p["parts"]]
        area = sum(a for a, _ in moments)
        com = sum(a * c for a, c in moments) / area
        bodies.append({"parts": [np.array(c) for c in p["parts"]], "com": com, "mass": DENSITY * area,
                       "v": np.array(p["velocity"]), "w": p["omega"]})
    out = np.zeros((len(bodies), 3))
    for i, bi in enumerate(bodies):
        for j, bj in enumerate(bodies):
            if i >= j:
                continue
            m = bi["mass"] * bj["mass"] / (bi["mass"] + bj["mass"])
            for pa in bi["parts"]:
                for pb in bj["parts"]:
                    sa, sb = ShapelyPolygon(pa), ShapelyPolygon(pb)
                    overlap = sa.intersection(sb)
                    if overlap.area <= 0:
                        continue
                    crossings = np.array([g.coords[0] for g in getattr(sa.exterior.intersection(sb.exterior), "geoms",
                                                                         [sa.exterior.intersection(sb.exterior)])])
                    assert len(crossings) == 2, "the scene is meant to have simple contacts"
                    s1, s2 = crossings
                    chord = np.linalg.norm(s2 - s1)
                    n = np.array([-(s2 - s1)[1], (s2 - s1)[0]]) / chord
                    if n @ (np.array(sb.centroid.coords[0]) - np.array(sa.centroid.coords[0])) < 0:
                        n = -n
                    P = np.array(overlap.centroid.coords[0])
                    r1, r2 = np.linalg.norm(P - bi["com"]), np.linalg.norm(P - bj["com"])
                    length = 4 * r1 * r2 / (r1 + r2)
                    mid = (s1 + s2) / 2

                    def vel(b, x):
                        r = x - b["com"]
                        return b["v"] + b["w"] * np.array([-r[1], r[0]])

                    rate = chord * (vel(bi, mid) - vel(bj, mid)) @ n
                    fn = max(0.0, (Y * overlap.area + GAMMA * math.sqrt(m * Y) * rate) / length)
                    # at step 0 the spring is unstretched: the tangential force is the dashpot's, capped
                    t = np.array([-n[1], n[0]])
                    kt = Y * chord / length / 3
                    ft = -GAMMA * math.sqrt(m * kt) * ((vel(bj, P) - vel(bi, P)) @ t)
                    ft = max(-MU * fn, min(MU * fn, ft))
                    f = fn * n + ft * t    # on j
                    out[j, :2] += f
                    out[i, :2] -= f
                    out[j, 2] += (P - bj["com"])[0] * f[1] - (P - bj["com"])[1] * f[0]
                    out[i, 2] -= (P - bi["com"])[0] * f[1] - (P - bi["com"])[1] * f[0]
    return out


def run_scene(tmp_path, sc, name="run", nprocs=1, **variables):
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(sc))
    out = tmp_path / name
    run_deck(DECK, out, {"shapes": path, "Y": Y, "gamma": GAMMA, "mu": MU, "density": DENSITY, **variables},
             nprocs=nprocs)
    return np.loadtxt(out / "forces.txt", skiprows=9)


@pytest.mark.parametrize("clip", ["ordered", "facing"])
def test_forces_and_torques_match_a_shapely_peer(tmp_path, clip):
    sc = scene()
    table = run_scene(tmp_path, sc, clip=clip)
    expected = peer_forces(sc)
    touching = np.abs(expected[:, :2]).sum(axis=1) > 0
    assert touching.sum() >= 15, "most particles of the scene should touch a neighbour"
    scale = np.abs(expected[:, :2]).max()
    np.testing.assert_allclose(table[:, 6:8], expected[:, :2], rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(table[:, 8], expected[:, 2], rtol=0, atol=1e-9 * scale)


def test_forces_sum_to_zero_and_torques_balance(tmp_path):
    table = run_scene(tmp_path, scene(seed=5))
    xy, force, torque = table[:, 1:3], table[:, 6:8], table[:, 8]
    scale = np.abs(force).max()
    assert np.abs(force.sum(axis=0)).max() <= 1e-12 * scale * len(table)
    # about the origin: each particle's spin torque plus the moment of its force
    total = torque.sum() + np.sum(xy[:, 0] * force[:, 1] - xy[:, 1] * force[:, 0])
    assert abs(total) <= 1e-10 * scale


def test_two_ranks_give_the_one_rank_answer(tmp_path):
    sc = scene(seed=7)
    one = run_scene(tmp_path, sc, "np1", nprocs=1, steps=400)
    two = run_scene(tmp_path, sc, "np2", nprocs=2, steps=400)
    assert one.shape == two.shape
    # the same contacts in another summation order: round-off, not a different answer
    np.testing.assert_allclose(two, one, rtol=1e-9, atol=1e-9 * np.abs(one).max())


def test_the_tangential_springs_load(tmp_path):
    """After steps, the friction has loaded: the forces differ from the frictionless run's."""
    sc = scene(seed=7)
    with_friction = run_scene(tmp_path, sc, "mu", steps=50)
    without = run_scene(tmp_path, sc, "nomu", steps=50, mu=0)
    assert np.abs(with_friction[:, 6:9] - without[:, 6:9]).max() > 1e-3 * np.abs(without[:, 6:8]).max()


@pytest.mark.parametrize("parts, message", [
    ([[[0, 0], [1, 0], [0.2, 0.2], [0, 1]]], "particle 1, part 1: not convex and counter-clockwise at corner"),
    ([[[0, 0], [0, 1], [1, 0]]], "particle 1, part 1: not convex and counter-clockwise at corner"),
    ([[[0, 0], [1, 0]]], "particle 1, part 1: 2 corners; a part has 3..32"),
    ([[[0, 0], [1, 0], [0, 1]]] * 4, "particle 1: 'parts' must list 1..3 convex polygons"),
])
def test_a_bad_scene_is_refused_by_name(tmp_path, parts, message):
    with pytest.raises(DeckError) as caught:
        run_scene(tmp_path, {"particles": [{"parts": parts}]})
    assert message in str(caught.value)


@pytest.mark.parametrize("variables, message", [
    ({"Y": -1}, "pair_style polygon/area: Y must be > 0, got -1"),
    ({"gamma": -0.1}, "pair_style polygon/area: gamma must be >= 0, got -0.1"),
    ({"density": 0}, "Fix polygon/shape: density must be > 0, got 0"),
    ({"clip": "sideways"}, "pair_style polygon/area: clip must be ordered or facing, got sideways"),
])
def test_bad_parameters_are_refused_by_name(tmp_path, variables, message):
    with pytest.raises(DeckError) as caught:
        run_scene(tmp_path, scene(rows=1, cols=2), **variables)
    assert message in str(caught.value)


@pytest.mark.parametrize("clip", ["ordered", "facing"])
def test_a_restart_continues_the_run_exactly(tmp_path, clip):
    """theta, the inertia, every tangential spring and the clip order come back from the restart file."""
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(scene(seed=7)))
    deck = "tests/plugins/polygon/polygon_restart.in"
    out = tmp_path / "restart"
    run_deck(deck, out, {"mode": "write", "shapes": path, "clip": clip})
    run_deck(deck, out, {"mode": "read", "shapes": path})
    assert (out / "end.read").read_bytes().split(b"ITEM: ATOMS")[1] == \
        (out / "end.write").read_bytes().split(b"ITEM: ATOMS")[1]


def test_the_clip_orders_agree_to_round_off_and_differ_in_bits(tmp_path):
    """Both orders give the same forces to round-off, and not the same bits (the restart test can tell them)."""
    sc = scene(seed=7)
    ordered = run_scene(tmp_path, sc, "ordered", steps=200)
    facing = run_scene(tmp_path, sc, "facing", steps=200, clip="facing")
    np.testing.assert_allclose(facing, ordered, rtol=1e-9, atol=1e-9 * np.abs(ordered).max())
    assert not np.array_equal(facing, ordered)


def _incline(tmp_path, tilt, mu=MU):
    """A 0.1 m square resting (1e-4 m deep) on a 3 m floor, released under gravity tilted by `tilt`."""
    floor = [[-1.5, -0.2], [1.5, -0.2], [1.5, 0.0], [-1.5, 0.0]]
    h = 0.05 - 1e-4
    block = [[-0.05, -0.05 + h], [0.05, -0.05 + h], [0.05, 0.05 + h], [-0.05, 0.05 + h]]
    path = tmp_path / f"incline{tilt}.json"
    path.write_text(json.dumps({"particles": [{"parts": [floor]}, {"parts": [block]}]}))
    out = tmp_path / f"incline{tilt}"
    run_deck("tests/plugins/polygon/polygon_incline.in", out,
             {"shapes": path, "tilt": tilt, "Y": 1e7, "gamma": 1.0, "mu": mu, "dt": 1e-4, "t_end": 0.8})
    return np.loadtxt(out / "track.txt")[:, 1:]    # time, x, y, vx, omega of the block


def test_a_block_holds_below_the_friction_angle(tmp_path):
    t, x, y, vx, w = _incline(tmp_path, 20.0).T    # tan 20 deg = 0.36 < mu = 0.5
    late = t > 0.4
    assert np.abs(vx[late]).max() < 1e-3 and np.abs(x[-1] - x[0]) < 1e-3
    assert np.abs(w[late]).max() < 1e-2, "the block should neither slide nor rock"


def test_a_block_slides_above_it_at_g_sin_minus_mu_cos(tmp_path):
    tilt = 35.0
    t, x, y, vx, w = _incline(tmp_path, tilt).T
    sliding = (t > 0.2) & (t < 0.8)
    a = np.polyfit(t[sliding], vx[sliding], 1)[0]
    th = math.radians(tilt)
    expected = 9.81 * (math.sin(th) - MU * math.cos(th))    # 1.609 m/s^2
    assert a == pytest.approx(expected, rel=0.02)
    # without friction it would be g sin: the friction is what slows it
    (tmp_path / "free").mkdir()
    t0, x0, y0, vx0, w0 = _incline(tmp_path / "free", tilt, mu=0.0).T
    a0 = np.polyfit(t0[sliding], vx0[sliding], 1)[0]
    assert a0 == pytest.approx(9.81 * math.sin(th), rel=0.02)
