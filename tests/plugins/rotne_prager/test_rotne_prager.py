"""fix rotne/prager and its RPY kernels: oracle, analytic, positivity, wall, MPI, dtcheck."""

import math

import numpy as np
import pytest
from pygrpy.grpy_tensors import muTT

import rpy_lib
from postprocess.io.dump import iter_frames
from workflows.engines.deck_runner import DeckError, run_deck

DECK = "decks/validation/rp_pair.in"


def pygrpy_product(x, a, f, mu=1.0):
    return np.einsum("ijab,jb->ia", muTT(x, a), f) / mu


def overlapping_set(rng, n=50):
    """Polydisperse spheres packed so densely that most pairs overlap, some nested."""
    x = rng.uniform(0.0, 2.5, size=(n, 3))
    a = rng.uniform(0.1, 1.2, size=n)
    x[1] = x[0] + [0.01, 0.0, 0.0]          # nested: r << |a_0 - a_1|
    a[0], a[1] = 1.1, 0.2
    return x, a


# ---- kernels -------------------------------------------------------------------------

def test_kernel_matches_pygrpy_on_overlapping_polydisperse_sets():
    rng = np.random.default_rng(2)
    x, a = overlapping_set(rng)
    d = np.linalg.norm(x[:, None] - x[None], axis=-1)
    kinds = {"far": d > a[:, None] + a[None], "overlap": (d <= a[:, None] + a[None]) & (d > np.abs(a[:, None] - a[None])),
             "nested": (d <= np.abs(a[:, None] - a[None])) & (d > 0)}
    assert all(k.sum() > 0 for k in kinds.values()), {k: int(v.sum()) for k, v in kinds.items()}
    f = rng.normal(size=x.shape)
    v = rpy_lib.product(x, a, f, mu=0.7)
    ref = pygrpy_product(x, a, f, mu=0.7)
    assert np.abs(v - ref).max() <= 1e-12 * np.abs(ref).max()


def spread_set(rng, planar, n=400):
    """Particles over many cells of the near-pair grid (side 2 max a), with
    overlapping pairs across cell faces and one pair at exact contact
    (r = a_i + a_j in binary: 0.75^2 + 1^2 = 1.25^2)."""
    side = 24.0 if planar else 10.0
    x = rng.uniform(0.0, side, size=(n, 3))
    if planar:
        x[:, 2] = 0.0
    a = rng.uniform(0.3, 0.9, size=n)
    x[0], a[0] = [30.0, 30.0, 0.0], 0.5
    x[1], a[1] = [30.75, 31.0, 0.0], 0.75
    return x, a


@pytest.mark.parametrize("planar", [True, False], ids=["monolayer", "3-D"])
def test_symmetric_product_finds_every_overlapping_pair_on_its_grid(planar):
    rng = np.random.default_rng(5)
    x, a = spread_set(rng, planar)
    d = np.linalg.norm(x[:, None] - x[None], axis=-1)
    touching = np.triu(d <= a[:, None] + a[None], 1)
    assert touching.sum() > 40 and touching[0, 1]
    f = rng.normal(size=x.shape)
    if planar:
        f[:, 2] = 0.0
    v = rpy_lib.product(x, a, f)
    ref = pygrpy_product(x, a, f)
    assert np.abs(v - ref).max() <= 1e-12 * np.abs(ref).max()
    np.testing.assert_allclose(v, rpy_lib.product(x, a, f, method="rows"), rtol=0, atol=1e-13 * np.abs(ref).max())


def test_coincident_centres_give_the_larger_sphere_self_mobility_and_no_nan():
    x = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    a = np.array([1.0, 0.5, 1.0])
    b01 = rpy_lib.block(x, a, 0, 1)
    np.testing.assert_allclose(b01, np.eye(3) / (6 * math.pi * 1.0), rtol=1e-15)
    b02 = rpy_lib.block(x, a, 0, 2)    # equal radii at r = 0
    np.testing.assert_allclose(b02, np.eye(3) / (6 * math.pi * 1.0), rtol=1e-15)
    assert np.all(np.isfinite(rpy_lib.product(x, a, np.ones((3, 3)))))


@pytest.mark.parametrize("r", [2.5, 4.0, 10.0])
def test_two_equal_spheres_side_by_side_and_in_line(r):
    x = np.array([[0.0, 0.0, 0.0], [r, 0.0, 0.0]])
    a = np.array([1.0, 1.0])
    u0 = 1 / (6 * math.pi)
    side = rpy_lib.product(x, a, np.array([[0, 1.0, 0], [0, 1.0, 0]]))[0, 1] / u0
    line = rpy_lib.product(x, a, np.array([[1.0, 0, 0], [1.0, 0, 0]]))[0, 0] / u0
    assert side == pytest.approx(1 + 3 / (4 * r) + 1 / (2 * r**3), rel=1e-12)
    assert line == pytest.approx(1 + 3 / (2 * r) - 1 / r**3, rel=1e-12)


def test_mobility_stays_positive_definite_under_heavy_overlap():
    rng = np.random.default_rng(9)
    x, a = overlapping_set(rng, n=40)
    m = rpy_lib.matrix(x, a)
    np.testing.assert_allclose(m, m.T, atol=1e-15)
    assert np.linalg.eigvalsh(m).min() > 0
    for _ in range(20):
        f = rng.normal(size=x.shape)
        assert np.dot(f.ravel(), rpy_lib.product(x, a, f).ravel()) > 0


def test_wall_self_mobility_is_swan_brady():
    for h in (1.0, 1.3, 2.0, 5.0, 50.0):
        x = np.array([[0.3, -0.2, h - 2.0]])
        a = np.array([1.0])
        b = rpy_lib.block(x, a, 0, 0, mu=2.0, wall_z=-2.0)
        s = 1.0 / h
        m0 = 1 / (6 * math.pi * 2.0)
        par = m0 * (1 - 9 / 16 * s + s**3 / 8 - s**5 / 16)
        perp = m0 * (1 - 9 / 8 * s + s**3 / 2 - s**5 / 8)
        np.testing.assert_allclose(np.diag(b), [par, par, perp], rtol=1e-12)


def test_pair_far_from_the_wall_tends_to_free_space():
    x = np.array([[0.0, 0.0, 1e5], [3.0, 1.0, 1e5 + 0.5]])
    a = np.array([1.0, 0.7])
    wall = rpy_lib.block(x, a, 0, 1, wall_z=0.0)
    free = rpy_lib.block(x, a, 0, 1)
    np.testing.assert_allclose(wall, free, rtol=1e-4, atol=1e-9)


def test_wall_mobility_positive_definite_down_to_contact():
    rng = np.random.default_rng(4)
    n = 30
    x = np.c_[rng.uniform(0, 4, (n, 2)), rng.uniform(0.05, 2.0, n)]    # some overlap the wall
    a = rng.uniform(0.3, 1.0, n)
    m = rpy_lib.matrix(x, a, wall_z=0.0)
    assert np.all(np.isfinite(m))
    sym = 0.5 * (m + m.T)
    assert np.linalg.eigvalsh(sym).min() > 0


def test_tree_error_and_speedup_on_a_monolayer():
    rng = np.random.default_rng(1)
    n = 4000
    x = np.c_[rng.uniform(0, 1.2 * math.sqrt(n), (n, 2)), np.zeros(n)]
    a = rng.uniform(0.4, 0.6, n)
    f = np.c_[0.1 * rng.normal(size=n), -1 + 0.1 * rng.normal(size=n), np.zeros(n)]
    direct = rpy_lib.product(x, a, f)
    for theta, bound in ((0.3, 1e-4), (0.7, 1e-3)):
        tree = rpy_lib.product(x, a, f, method="tree", parameter=theta)
        assert np.linalg.norm(tree - direct) / np.linalg.norm(direct) < bound


def test_cutoff_error_falls_with_the_cutoff_near_a_wall():
    rng = np.random.default_rng(6)
    n = 600
    x = np.c_[rng.uniform(0, 60, (n, 2)), np.full(n, 1.2)]
    a = rng.uniform(0.4, 0.6, n)
    f = np.c_[np.zeros(n), -np.ones(n), np.zeros(n)]
    full = rpy_lib.product(x, a, f, wall_z=0.0)
    errors = [np.linalg.norm(rpy_lib.product(x, a, f, wall_z=0.0, method="cutoff", parameter=rc) - full)
              / np.linalg.norm(full) for rc in (5.0, 10.0, 20.0)]
    # wall-screened interactions decay as 1/r^3, so a monolayer's truncation error ~ 1/rc
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 3e-2 and errors[0] / errors[2] > 2.5


# ---- the fix in LAMMPS -----------------------------------------------------------------

def frames(out):
    return [f for f in iter_frames(out / "state.dump")]


def test_fix_velocities_match_pygrpy(out):
    run_deck(DECK, out, {"layout": "random", "n": 60, "mu": 0.8})
    first, second = frames(out)
    x = np.column_stack([first["x"], first["y"], first["z"]])
    f = np.column_stack([first["fx"], first["fy"], first["fz"]])
    v = np.column_stack([second["vx"], second["vy"], second["vz"]])
    ref = pygrpy_product(x, first["radius"], f, mu=0.8)
    assert np.abs(v - ref).max() <= 1e-12 * np.abs(ref).max()
    # the per-atom output is v minus the self term
    hydro = np.column_stack([second["f_rp[1]"], second["f_rp[2]"], second["f_rp[3]"]])
    self_v = f / (6 * math.pi * 0.8 * first["radius"][:, None])
    np.testing.assert_allclose(hydro, v - self_v, rtol=0, atol=1e-12 * np.abs(v).max())
    # explicit Euler: x1 = x0 + dt v0
    x1 = np.column_stack([second["x"], second["y"], second["z"]])
    np.testing.assert_allclose(x1, x + 1e-6 * v, rtol=0, atol=1e-14)


def test_run_0_velocities_are_those_of_the_first_step(out):
    """Setup sets v = M F of the configuration as built; the first step moves with the same v."""
    run_deck(DECK, out, {"layout": "random", "n": 60, "mu": 0.8})
    setup, first_step = frames(out)
    v0 = np.column_stack([setup["vx"], setup["vy"], setup["vz"]])
    v1 = np.column_stack([first_step["vx"], first_step["vy"], first_step["vz"]])
    assert np.abs(v0).max() > 0
    np.testing.assert_allclose(v0, v1, rtol=0, atol=1e-12 * np.abs(v1).max())


@pytest.mark.parametrize("layout", ["random", "layer"])
def test_interaction_self_is_free_draining_stokes_drag(out, layout):
    run_deck(DECK, out, {"layout": layout, "n": 60, "mu": 0.8, "interaction": "self"})
    for frame in frames(out):
        drag = 6 * math.pi * 0.8 * frame["radius"]
        for v, f in (("vx", "fx"), ("vy", "fy")):
            np.testing.assert_allclose(frame[v], frame[f] / drag, rtol=1e-12, atol=0)
        assert np.abs(frame["f_rp[1]"]).max() < 1e-12 * np.abs(frame["vx"]).max()    # no interaction


def test_fix_pair_side_by_side(out):
    run_deck(DECK, out, {"layout": "pair", "r": 3.0})
    vy = frames(out)[1]["vy"]
    u0 = 1 / (6 * math.pi)
    np.testing.assert_allclose(vy / u0, 1 + 3 / 12 + 1 / 54, rtol=1e-12)


def test_two_dimensional_layer_moves_in_plane(out):
    run_deck(DECK, out, {"layout": "layer", "n": 80})
    first, second = frames(out)
    assert np.all(second["vz"] == 0.0) and np.all(second["z"] == 0.0)
    x = np.column_stack([first["x"], first["y"], first["z"]])
    f = np.column_stack([first["fx"], first["fy"], np.zeros(len(first["x"]))])
    ref = pygrpy_product(x, first["radius"], f)
    np.testing.assert_allclose(second["vx"], ref[:, 0], rtol=0, atol=1e-12 * np.abs(ref).max())


@pytest.mark.parametrize("variables", [{"method": "direct"}, {"method": "tree", "theta": 0.6},
                                       {"method": "cutoff", "rc": 4.0, "wall": "noslip", "wall_z": -2.0}])
def test_serial_and_two_ranks_agree(out, variables):
    runs = {}
    for nprocs in (1, 2):
        run_deck(DECK, out / f"np{nprocs}", {"layout": "random", "n": 120, "steps": 3, **variables}, nprocs)
        runs[nprocs] = frames(out / f"np{nprocs}")[-1]
    for c in ("x", "y", "z", "vx", "vy", "vz"):
        np.testing.assert_allclose(runs[2][c], runs[1][c], rtol=1e-12, atol=1e-14)


def test_dtcheck_refuses_an_unstable_step(out):
    with pytest.raises(DeckError) as err:
        run_deck(DECK, out, {"layout": "bond", "kn": 100, "dt": 0.2, "dtcheck": "yes"})
    assert ("Fix rotne/prager: dt = 0.2 exceeds 0.5 x the explicit-Euler bound 2/(kn max M_ii) = "
            "0.37699111843077") in err.value.output


def test_a_step_under_the_bound_settles_and_far_above_blows_up(out):
    # bond rest length 2.7, start at 3.0; bound enforced by dtcheck yes 0.5: 0.1885
    run_deck(DECK, out / "under", {"layout": "bond", "kn": 100, "dt": 0.18, "steps": 200,
                                   "dtcheck": "yes"})
    last = frames(out / "under")[-1]
    assert abs((last["x"][1] - last["x"][0]) - 2.7) < 1e-6
    run_deck(DECK, out / "above", {"layout": "bond", "kn": 100, "dt": 1.0, "steps": 3})
    last = frames(out / "above")[-1]
    assert abs((last["x"][1] - last["x"][0]) - 2.7) > 10 * 0.3


BAD = [
    ("", "Fix rotne/prager: missing required keyword mu (fluid viscosity)"),
    ("mu 0", "Fix rotne/prager: mu must be > 0, got 0"),
    ("mu -1", "Fix rotne/prager: mu must be > 0, got -1"),
    ("mu water", "Fix rotne/prager: mu expects a number, got 'water'"),
    ("mu", "Fix rotne/prager: mu is missing its value"),
    ("mu 1 method cutoff 5", "Fix rotne/prager: method cutoff needs wall noslip"),
    ("mu 1 method tree 1.5", "Fix rotne/prager: tree THETA must be in (0, 1], got 1.5"),
    ("mu 1 method tree 0", "Fix rotne/prager: tree THETA must be > 0, got 0"),
    ("mu 1 method tree", "Fix rotne/prager: method tree is missing its THETA"),
    ("mu 1 method fmm", "Fix rotne/prager: method must be direct, tree or cutoff, got 'fmm'"),
    ("mu 1 wall sticky", "Fix rotne/prager: wall must be none or noslip, got 'sticky'"),
    ("mu 1 wall noslip", "Fix rotne/prager: wall noslip is missing Z0"),
    ("mu 1 wall noslip low", "Fix rotne/prager: wall noslip Z0 expects a number, got 'low'"),
    ('mu 1 wall noslip ""', "Fix rotne/prager: wall noslip Z0 expects a number, got ''"),
    ("mu 1e999", "Fix rotne/prager: mu expects a number, got '1e999'"),
    ("mu 1 dtcheck yes 0.5", "Fix rotne/prager: dtcheck yes needs the contact stiffness: add kn K, or use dtcheck no"),
    ("mu 1 dtcheck maybe", "Fix rotne/prager: dtcheck must be no or yes FACTOR, got 'maybe'"),
    ("mu 1 kn -5 dtcheck no", "Fix rotne/prager: kn must be > 0, got -5"),
    ("mu 1 speed 3", "Fix rotne/prager: unknown keyword 'speed' (expected mu, kn, wall, method, interaction or dtcheck)"),
    ("mu 1 interaction none", "Fix rotne/prager: interaction must be full or self, got 'none'"),
    ("mu 1 interaction", "Fix rotne/prager: interaction needs full or self"),
    ("mu 1 method tree 0.5 wall noslip -3", "Fix rotne/prager: method tree is for free space"),
]


@pytest.mark.parametrize("args,message", BAD, ids=[m[26:60] for _, m in BAD])
def test_bad_input_stops_with_its_message(tmp_path, args, message):
    from workflows.engines.lammps_env import executable
    import subprocess

    deck = tmp_path / "in.bad"
    deck.write_text("units lj\natom_style sphere\nregion box block 0 5 0 5 0 5\ncreate_box 1 box\n"
                    "create_atoms 1 single 1 1 1\nset type 1 diameter 1 density 1\n"
                    "pair_style zero 2.0\npair_coeff * *\n"
                    f"fix rp all rotne/prager {args}\nrun 1\n")
    proc = subprocess.run([executable("lmp"), "-in", str(deck), "-log", "none"], capture_output=True,
                          text=True, timeout=60)
    assert proc.returncode == 1
    assert f"ERROR: {message}" in proc.stdout


def test_atom_style_without_radius_is_refused(tmp_path):
    from workflows.engines.lammps_env import executable
    import subprocess

    deck = tmp_path / "in.bad"
    deck.write_text("units lj\natom_style atomic\nregion box block 0 5 0 5 0 5\ncreate_box 1 box\n"
                    "fix rp all rotne/prager mu 1 dtcheck no\n")
    proc = subprocess.run([executable("lmp"), "-in", str(deck), "-log", "none"], capture_output=True,
                          text=True, timeout=60)
    assert "ERROR: Fix rotne/prager requires per-atom radius (atom_style sphere)" in proc.stdout


def test_particles_below_a_noslip_wall_are_refused(out):
    with pytest.raises(DeckError) as err:
        run_deck(DECK, out, {"layout": "random", "n": 20, "wall": "noslip", "wall_z": 1.0})
    assert "is not above the no-slip wall at z = 1" in err.value.output


def test_vectorised_wall_product_equals_the_exact_blocks():
    rng = np.random.default_rng(12)
    n = 60
    x = np.c_[rng.uniform(0, 8, (n, 2)), rng.uniform(0.1, 3.0, n)]    # some below one radius
    a = rng.uniform(0.3, 1.0, n)
    f = rng.normal(size=(n, 3))
    exact = (rpy_lib.matrix(x, a, wall_z=0.0) @ f.ravel()).reshape(n, 3)
    fast = rpy_lib.product(x, a, f, wall_z=0.0)
    assert np.abs(fast - exact).max() <= 1e-12 * np.abs(exact).max()
    within = rpy_lib.product(x, a, f, wall_z=0.0, method="cutoff", parameter=100.0)
    assert np.abs(within - exact).max() <= 1e-12 * np.abs(exact).max()
