"""Speed against error of fix rotne/prager's RPY product on a 2-D slope-like monolayer.

For N in {2000, 8000, 32000} polydisperse particles (radii 0.4-0.6, area
fraction about 0.3), all in one run:
* direct, through LAMMPS (decks/validation/rp_pair.in, layer layout) on 1 and
  2 MPI ranks, the fix's own evaluation time (its global vector [5]), the
  fastest of 10 steps;
* direct, tree at several THETA and, above a no-slip wall, cutoff at several
  RC, through the same kernels on one core (lammps_plugins/build/librpykernel.so);
* a numpy-vectorised direct peer, and pystokes when it is installed.
Errors are the relative L2 error of v against direct (of the same geometry).
Each product below N = 8000 is timed --repeats times and the fastest kept
(the machines are shared).

    python bench/bench_rotne_prager.py [--sizes 2000 8000 32000] [--repeats 3]
"""

from __future__ import annotations

import argparse
import math
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests" / "plugins" / "rotne_prager"))

import rpy_lib  # noqa: E402
from workflows.engines.deck_runner import lmp_command  # noqa: E402


def monolayer(n, seed=1):
    rng = np.random.default_rng(seed)
    side = math.sqrt(n * math.pi * 0.25 / 0.3)
    x = np.c_[rng.uniform(0, side, (n, 2)), np.zeros(n)]
    a = rng.uniform(0.4, 0.6, n)
    f = np.c_[0.1 * rng.normal(size=n), -1.0 + 0.1 * rng.normal(size=n), np.zeros(n)]
    return x, a, f


def timed(fn, repeats=1):
    best, out = math.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def numpy_direct(x, a, f, mu=1.0, chunk=256):
    v = np.zeros_like(x)
    for s in range(0, len(a), chunk):
        d = x[s:s + chunk, None, :] - x[None, :, :]
        r2 = np.einsum("ijk,ijk->ij", d, d)
        aa = a[s:s + chunk, None] ** 2 + a[None, :] ** 2
        with np.errstate(divide="ignore", invalid="ignore"):
            inv_r = 1.0 / np.sqrt(r2)
            c_id = (1 + aa / (3 * r2)) * inv_r / (8 * math.pi * mu)
            c_rr = (1 - aa / r2) * inv_r / (8 * math.pi * mu) / r2
        far = r2 > (a[s:s + chunk, None] + a[None, :]) ** 2
        c_id, c_rr = np.where(far, c_id, 0.0), np.where(far, c_rr, 0.0)
        proj = np.einsum("ijk,jk->ij", d, f)
        v[s:s + chunk] = c_id @ f + np.einsum("ij,ijk->ik", c_rr * proj, d)
        v[s:s + chunk] += f[s:s + chunk] / (6 * math.pi * mu * a[s:s + chunk, None])
    return v    # overlapping pairs are left out: a peer for timing, not for accuracy


try:
    import pystokes.unbounded

    pystokes_available = True
except ImportError:
    pystokes_available = False


def pystokes_product(x, a, f, mu=1.0):
    """pystokes' RPY mobility (one radius, arrays laid out x..., y..., z...)."""
    n = len(a)
    rbm = pystokes.unbounded.Rbm(radius=float(a[0]), particles=n, viscosity=mu)
    v = np.zeros(3 * n)
    rbm.mobilityTT(v, np.ascontiguousarray(x.T.ravel()), np.ascontiguousarray(f.T.ravel()))
    return v.reshape(3, n).T


def lammps_eval_ms(n, nprocs, out, steps=10):
    """The fastest of ``steps`` evaluations, from the fix's own timer (f_rp[5])."""
    cmd = lmp_command(ROOT / "decks/validation/rp_pair.in",
                      {"layout": "layer", "n": n, "steps": steps, "thermo_every": 1, "preset": "tiny",
                       "out": out}, nprocs)
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=1800)
    if proc.returncode != 0:
        raise RuntimeError(proc.stdout[-2000:])
    rows = re.findall(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", proc.stdout, re.M)
    times = [float(r[5]) for r in rows if int(r[0]) > 0]
    if len(times) != steps:
        raise RuntimeError(f"expected {steps} thermo rows of rp_pair.in, found {len(times)}")
    return min(times)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[2000, 8000, 32000])
    parser.add_argument("--repeats", type=int, default=3,
                        help="time each product this many times up to N = 8000 and keep the fastest")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be at least 1")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.sizes:
            x, a, f = monolayer(n)
            reps = args.repeats if n <= 8000 else 1
            for nprocs in (1, 2):
                rows.append((n, f"direct, LAMMPS, {nprocs} rank(s)", lammps_eval_ms(n, nprocs, Path(tmp) / f"{n}_{nprocs}") / 1000, None))
            t_direct, v_direct = timed(lambda: rpy_lib.product(x, a, f), reps)
            rows.append((n, "direct, kernel, 1 core", t_direct, 0.0))
            t, v = timed(lambda: rpy_lib.product(x, a, f, method="rows"), reps)
            rows.append((n, "direct by rows (no symmetry)", t, np.linalg.norm(v - v_direct) / np.linalg.norm(v_direct)))
            for theta in (0.3, 0.5, 0.7):
                t, v = timed(lambda: rpy_lib.product(x, a, f, method="tree", parameter=theta), reps)
                rows.append((n, f"tree THETA {theta}", t, np.linalg.norm(v - v_direct) / np.linalg.norm(v_direct)))
            if n <= 8000:
                xw = x.copy()
                xw[:, 2] = 0.0
                t_wall, v_wall = timed(lambda: rpy_lib.product(xw, a, f, wall_z=-1.0), reps)
                rows.append((n, "wall direct, kernel", t_wall, 0.0))
                for rc in (10.0, 20.0, 40.0):
                    t, v = timed(lambda: rpy_lib.product(xw, a, f, wall_z=-1.0, method="cutoff", parameter=rc), reps)
                    rows.append((n, f"wall cutoff RC {rc:g}", t, np.linalg.norm(v - v_wall) / np.linalg.norm(v_wall)))
            if n <= 8000:
                t, _ = timed(lambda: numpy_direct(x, a, f), reps)
                rows.append((n, "numpy direct peer", t, None))
            if pystokes_available and n <= 8000:
                # pystokes covers equal radii in free space: compare on a = 0.5
                equal = np.full(n, 0.5)
                t_ours, v_ours = timed(lambda: rpy_lib.product(x, equal, f), reps)
                rows.append((n, "direct, equal radii, kernel", t_ours, 0.0))
                t, v = timed(lambda: pystokes_product(x, equal, f), reps)
                rows.append((n, "pystokes (plain RP at overlaps)", t, np.linalg.norm(v - v_ours) / np.linalg.norm(v_ours)))
    if not pystokes_available:
        print("pystokes: not installed (pip install pystokes), not timed")
    print(f"\n{'N':>6} {'method':<30} {'time/eval [ms]':>15} {'vs direct 1 core':>17} {'rel L2 error':>13}")
    ref = {n: t for n, name, t, _ in rows if name == "direct, kernel, 1 core"}
    for n, name, t, err in rows:
        e = "" if err is None else f"{err:.2e}"
        print(f"{n:>6} {name:<30} {1000 * t:>15.2f} {ref[n] / t:>16.2f}x {e:>13}")
    times = {(n, name): t for n, name, t, _ in rows}
    for n in args.sizes:
        if (n, "numpy direct peer") in times:
            peer = times[n, "numpy direct peer"]
            print(f"N = {n}: the numpy peer takes {peer / times[n, 'direct, kernel, 1 core']:.0f}x the direct "
                  f"kernel (1 core) and {peer / times[n, 'direct, LAMMPS, 1 rank(s)']:.0f}x fix rotne/prager "
                  f"on 1 rank")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
