"""fix rotation/retard: exact decay omega(t) = omega0 k^(t/lambda) and the edge values.

Study 001 eq. 2: omega <- k^(dt/lambda) omega with k = 1/(1 + c^zeta).
"""

import math

import pytest

from dumpfile import read_last
from workflows.engines.deck_runner import run_deck

WALL = "tests/plugins/rotation_retard/retard_spin_wall.in"
CLUSTER = "tests/plugins/rotation_retard/retard_spin_cluster.in"
FREE_BB = "bb zeta 0 kv 0 lambda inf vstart 0 vstop 0"
DT, STEPS, OMEGA0 = 1e-6, 1000, 50.0


def spin_wall(out, bw, **variables):
    args = f"{FREE_BB} bw {bw} walls 1 floor"
    run_deck(WALL, out, {"args": args, **variables})
    return read_last(out / "final.dump")


@pytest.mark.parametrize("wall", ["plane", "region"])
def test_wall_contact_halves_omega_every_lambda(wall, out):
    atom = spin_wall(out, "zeta 0 kv 0 lambda 0.002 vstart 0 vstop 0", wall=wall)
    assert atom["f_retard[1]"][0] == 1 and atom["f_retard[2]"][0] == 1
    assert atom["f_retard[3]"][0] == 0.5
    expected = OMEGA0 * 0.5 ** (STEPS * DT / 0.002)
    assert atom["omegaz"][0] == pytest.approx(expected, rel=1e-12, abs=0)


def test_global_vector_counts_rolling_contacts_and_removed_energy(out):
    spin_wall(out, "zeta 0 kv 0 lambda 0.002 vstart 0 vstop 0")
    rolling, mean_contacts, removed = map(float, (out / "global.txt").read_text().split())
    assert rolling == 1 and mean_contacts == 1
    factor = 0.5 ** (DT / 0.002)
    w_last = OMEGA0 * factor**STEPS
    inertia = 0.4 * (4 / 3 * math.pi * 0.005**3 * 2650) * 0.005**2
    assert removed == pytest.approx(0.5 * inertia * ((w_last / factor) ** 2 - w_last**2), rel=1e-9)


@pytest.mark.parametrize("ncontacts,zeta", [(1, 2.0), (2, 1.0), (4, 1.5), (6, -0.5)])
def test_c_frozen_neighbours_give_k_one_over_one_plus_c_to_zeta(ncontacts, zeta, out):
    run_deck(CLUSTER, out, {"ncontacts": ncontacts, "zeta": zeta, "lambda": 0.002})
    centre = read_last(out / "final.dump")
    k = 1.0 / (1.0 + ncontacts**zeta)
    assert centre["f_retard[1]"][0] == ncontacts
    assert centre["f_retard[3]"][0] == pytest.approx(k, rel=1e-15)
    assert centre["omegax"][0] == pytest.approx(OMEGA0 * k ** (STEPS * DT / 0.002), rel=1e-12, abs=0)


def test_lambda_inf_leaves_omega_untouched(out):
    atom = spin_wall(out, "zeta 0 kv 0 lambda inf vstart 0 vstop 0")
    assert atom["omegaz"][0] == OMEGA0
    assert math.isinf(atom["f_retard[4]"][0])


def test_lambda_zero_stops_rotation_in_one_step(out):
    atom = spin_wall(out, "zeta 0 kv 0 lambda 0 vstart 0 vstop 0", steps=1)
    assert atom["omegaz"][0] == 0.0
    assert atom["f_retard[5]"][0] == 1  # still rolling: lambda = 0 is retardation, not sliding


def test_kv_inf_means_free_rotation_even_at_zero_shear(out):
    atom = spin_wall(out, "zeta 0 kv inf lambda 0 vstart 0 vstop 0")
    assert atom["omegaz"][0] == OMEGA0


def test_shear_speed_enters_retarding_time(out):
    # spinning about a wall-parallel axis: contact-point slip speed v_s = r*omega
    kv, lam_c = 1e-4, 0.001
    atom = spin_wall(out, f"zeta 0 kv {kv} lambda {lam_c} vstart 0 vstop 0", steps=1, axis="x")
    w1 = atom["omegax"][0]
    # the slip speed is measured before the update, from omega0
    lam = kv * 0.005 * OMEGA0 + lam_c
    assert atom["f_retard[4]"][0] == pytest.approx(lam, rel=1e-6)
    assert w1 == pytest.approx(OMEGA0 * 0.5 ** (DT / lam), rel=1e-9)


def test_vstart_inf_keeps_a_particle_sliding_with_omega_zero(out):
    atom = spin_wall(out, "zeta 0 kv 0 lambda inf vstart inf vstop inf", steps=1)
    assert atom["f_retard[5]"][0] == 0
    assert atom["omegaz"][0] == 0.0


def test_particle_without_contacts_keeps_its_spin(out):
    atom = spin_wall(out, "zeta 0 kv 0 lambda 0 vstart inf vstop inf", lift=0.001)
    assert atom["f_retard[1]"][0] == 0
    assert atom["omegaz"][0] == OMEGA0
