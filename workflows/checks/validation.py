"""Validation of the stock LAMMPS granular contacts against closed-form answers.

Each check runs a deck of ``decks/validation/`` and compares what it measured
with a formula evaluated here, independently of the deck:

* restitution of ``pair granular`` hooke + ``damping coeff_restitution``: e itself;
* restitution of ``gran/hooke/history``: exp(-pi gamma_n / (2 w_d));
* frozen sphere sliding on an incline: g (sin t - mu cos t);
* free sphere rolling without slip: 5/7 g sin t;
* onset of rolling with ``rolling sds``: tan t = mu_roll;
* a poured heap keeps a steeper angle of repose with the rotation control of
  study 001 (``fix rotation/retard``) than with free rotation: at least 8 deg.

``python -m workflows.checks.validation`` (what ``make demo`` runs) prints the table,
serial and under ``mpirun -np 2``; it exits 1 if a check fails.
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass
from pathlib import Path

from workflows.engines.deck_runner import run_deck

G = 9.81
DENSITY, RADIUS, KN = 2650.0, 0.005, 1e5
MASS = 4.0 / 3.0 * math.pi * RADIUS**3 * DENSITY
MOVING_SPEED = 1e-6  # m/s after 0.25 s: well above round-off, far below rolling


@dataclass
class Check:
    name: str
    nprocs: int
    requested: float
    measured: float
    rel_tol: float | None = 0.01
    abs_tol: float | None = None
    # short deterministic runs must agree across rank counts to round-off;
    # long chaotic ones (the poured heap) only statistically
    mpi_exact: bool = True

    @property
    def error(self) -> float:
        return abs(self.measured - self.requested)

    @property
    def passed(self) -> bool:
        if self.abs_tol is not None:
            return self.error <= self.abs_tol
        return self.error <= self.rel_tol * abs(self.requested)

    def row(self) -> str:
        tol = f"{self.abs_tol:g} abs" if self.abs_tol is not None else f"{self.rel_tol:.0%} rel"
        rel = self.error / abs(self.requested) if self.requested else float("nan")
        return (f"{self.name:<37} {self.nprocs:>2} {self.requested:>12.6g} {self.measured:>12.6g} "
                f"{rel:>9.2e} {tol:>9} {'pass' if self.passed else 'FAIL':>5}")


@dataclass
class AtLeast(Check):
    """A measured value that must reach a minimum (``requested``)."""

    @property
    def passed(self) -> bool:
        return self.measured >= self.requested

    def row(self) -> str:
        return (f"{self.name:<37} {self.nprocs:>2} {'>= ' + format(self.requested, 'g'):>12} "
                f"{self.measured:>12.6g} {'':>9} {'minimum':>9} {'pass' if self.passed else 'FAIL':>5}")


def hooke_history_restitution(gamman: float, kn: float = KN, mass: float = MASS) -> float:
    """Damped-oscillator restitution of gran/hooke/history for two equal spheres."""
    w_d = math.sqrt(kn / (mass / 2.0) - gamman**2 / 4.0)
    return math.exp(-math.pi * gamman / (2.0 * w_d))


def _deck(name: str) -> str:
    return f"decks/validation/{name}.in"


def restitution(e: float, out: Path, nprocs: int = 1) -> Check:
    res = run_deck(_deck("collision"), out, {"e": e}, nprocs).result()
    return Check(f"granular hooke restitution e={e:g}", nprocs, e, res["e_measured"])


def hooke_history(gamman: float, out: Path, nprocs: int = 1) -> Check:
    res = run_deck(_deck("hooke_history"), out, {"gamman": gamman}, nprocs).result()
    return Check(f"hooke/history restitution g={gamman:g}", nprocs,
                 hooke_history_restitution(gamman), res["e_measured"])


def slide(theta: float, mu: float, out: Path, nprocs: int = 1) -> Check:
    res = run_deck(_deck("incline"), out, {"mode": "slide", "theta": theta, "mu": mu},
                   nprocs).result()
    t = math.radians(theta)
    return Check(f"sliding accel t={theta:g} mu={mu:g}", nprocs,
                 G * (math.sin(t) - mu * math.cos(t)), res["a_measured"])


def roll(theta: float, mu: float, out: Path, nprocs: int = 1) -> Check:
    res = run_deck(_deck("incline"), out, {"mode": "roll", "theta": theta, "mu": mu},
                   nprocs).result()
    return Check(f"rolling accel t={theta:g} mu={mu:g}", nprocs,
                 5.0 / 7.0 * G * math.sin(math.radians(theta)), res["a_measured"])


def rolls_at(theta: float, mu_roll: float, out: Path, nprocs: int = 1) -> bool:
    res = run_deck(_deck("incline"), out,
                   {"mode": "resist", "theta": theta, "mu": 0.8, "mu_roll": mu_roll},
                   nprocs).result()
    return res["final_speed"] > MOVING_SPEED


def rolling_onset(mu_roll: float, out: Path, nprocs: int = 1, iterations: int = 7) -> Check:
    """Bisect the angle at which a sphere with rolling resistance starts to roll."""
    expected = math.degrees(math.atan(mu_roll))
    lo, hi = expected - 5.0, expected + 5.0
    if rolls_at(lo, mu_roll, out, nprocs) or not rolls_at(hi, mu_roll, out, nprocs):
        raise RuntimeError(f"rolling onset for mu_roll={mu_roll} is not within {lo:.2f}..{hi:.2f} deg")
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if rolls_at(mid, mu_roll, out, nprocs):
            hi = mid
        else:
            lo = mid
    return Check(f"rolling sds onset mu_roll={mu_roll:g} [deg]", nprocs, expected,
                 0.5 * (lo + hi), abs_tol=1.0)


def heap_angles(out: Path, nprocs: int = 1, seed: int | None = None, **variables_extra) -> dict[str, float]:
    """Angle of repose [deg] of the poured heap with free and with retarded rotation
    (the deck's own seed unless one is given; ``variables_extra``: more deck variables)."""
    from postprocess.io.dump import read_last
    from postprocess.repose import heap_angle

    angles = {}
    for rotation in ("free", "retarded"):
        variables = {"rotation": rotation, **({"seed": seed} if seed is not None else {}), **variables_extra}
        run = run_deck(_deck("heap"), out / rotation, variables, nprocs)
        final = read_last(run.out / "final.dump")
        angles[rotation] = heap_angle(final["x"], final["y"], final["radius"])["mean"]
    return angles


def heap_contrast(out: Path, nprocs: int = 1) -> Check:
    angles = heap_angles(out, nprocs)
    name = f"heap angle retard-free {angles['retarded']:.1f}-{angles['free']:.1f}"
    return AtLeast(name, nprocs, 8.0, angles["retarded"] - angles["free"], mpi_exact=False)


def all_checks(out: Path, nprocs: int):
    """The checks of the table, each yielded as soon as it is measured."""
    for e in (0.2, 0.5, 0.9):
        yield restitution(e, out / f"e{e}", nprocs)
    for g in (1000.0, 5000.0, 12000.0):
        yield hooke_history(g, out / f"g{g}", nprocs)
    yield slide(30.0, 0.3, out / "slide", nprocs)
    yield roll(30.0, 0.3, out / "roll", nprocs)
    yield rolling_onset(0.2, out / "onset", nprocs)
    yield heap_contrast(out / "heap", nprocs)


HEADER = (f"{'check':<37} {'np':>2} {'requested':>12} {'measured':>12} "
          f"{'rel err':>9} {'tolerance':>9} {'':>5}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--np", type=int, nargs="+", default=[1, 2], help="rank counts to run")
    parser.add_argument("--out", type=Path, default=None,
                        help="output folder (default: out/validation/demo)")
    args = parser.parse_args(argv)
    base = args.out or Path("out/validation/demo")
    print(HEADER)
    results = {}
    for nprocs in args.np:
        results[nprocs] = []
        for check in all_checks(base / f"np{nprocs}", nprocs):
            results[nprocs].append(check)
            print(check.row(), flush=True)
    ok = all(c.passed for cs in results.values() for c in cs)
    if len(results) > 1:
        first, *rest = results.values()
        for other in rest:
            for a, b in zip(first, other):
                if not a.mpi_exact:
                    continue
                same = math.isclose(a.measured, b.measured, rel_tol=1e-9, abs_tol=1e-12)
                ok &= same
                if not same:
                    print(f"MPI mismatch in {a.name}: {a.measured!r} vs {b.measured!r}")
        print("serial and parallel measurements of the deterministic checks agree to 1e-9: "
              f"{'yes' if ok else 'NO'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
