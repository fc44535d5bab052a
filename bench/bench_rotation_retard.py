"""Cost of fix rotation/retard on a 32,000-atom chute flow (bench/in.chute_retard).

Runs the same restart with and without the fix, alternating, several times
in one session and prints the loop times and their ratio (min over repeats,
the least disturbed measurement on a shared machine). Two argument sets are
timed: CS5's rows (only the ball-wall set reads speeds) and a worst case in
which both sets read the relative and shear speeds, each with the pair
contacts read from the pair style's touch flags (pair_contacts touch, the
default) and swept by the fix itself (pair_contacts sweep); then both sets on
the plugin pair granular/opt and wall fix wall/gran/opt, the decks'
styles, with the contacts from their lists of the pairs and of the atoms
in contact (pair_contacts list), against a baseline of those styles
without the fix.

    python bench/bench_rotation_retard.py [--steps N] [--repeats R] [--np P]
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from workflows.engines.deck_runner import lmp_command  # noqa: E402

DECK = ROOT / "bench" / "in.chute_retard"
SETS = {
    "CS5 rows": "bb zeta 0 kv 0 lambda 0.002 vstart 0 vstop 0 "
                "bw zeta 0 kv 0.005 lambda 0 vstart 3.0 vstop 0.1",
    "all speeds": "bb zeta 0 kv 0.005 lambda 0.002 vstart 0.1 vstop 0.02 "
                  "bw zeta 0 kv 0.005 lambda 0 vstart 3.0 vstop 0.1",
}
# each set with the pair contacts from the pair style's touch flags (the
# default) and from the fix's own sweep of the pair list (the same contacts),
# on stock gran/hooke/history; and on the plugin pair granular/opt (the
# decks' pair style), whose list of the pairs in contact the fix reads
# (pair_contacts list), against its own baseline without the fix
BASELINES = {"hooke_history": "without fix", "granular_opt": "without fix, granular/opt"}
CASES = {f"{name}{label}": ("hooke_history", f"{rows} pair_contacts {how}")
         for name, rows in SETS.items() for label, how in (("", "touch"), (", sweep", "sweep"))}
CASES |= {f"{name}, granular/opt list": ("granular_opt", f"{rows} pair_contacts list")
          for name, rows in SETS.items()}


def loop_time(variables: dict, nprocs: int) -> float:
    proc = subprocess.run(lmp_command(DECK, variables, nprocs), cwd=ROOT, capture_output=True,
                          text=True, timeout=1800)
    if proc.returncode != 0:
        raise RuntimeError(proc.stdout[-3000:] + proc.stderr[-2000:])
    match = re.search(r"Loop time of ([0-9.eE+-]+) on", proc.stdout.split("Setting up Verlet run")[-1])
    return float(match.group(1))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--np", type=int, default=1)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        print(f"preparing the 32,000-atom chute state in {out} ...", flush=True)
        loop_time({"phase": "prepare", "out": out}, args.np)
        base = {"phase": "time", "out": out, "steps": args.steps}
        times = {pair: [] for pair in BASELINES} | {name: [] for name in CASES}
        for _ in range(args.repeats):
            for pair in BASELINES:
                times[pair].append(loop_time({**base, "pair": pair, "retard": 0}, args.np))
            for name, (pair, retard_args) in CASES.items():
                times[name].append(loop_time({**base, "pair": pair, "retard": 1,
                                              "retard_args": retard_args}, args.np))
    ref = {pair: min(times[pair]) for pair in BASELINES}
    atom_steps = 32000 * args.steps / ref["hooke_history"] / 1e6
    print(f"\n{args.steps} steps, {args.np} rank(s), min of {args.repeats} runs; "
          f"baseline {ref['hooke_history']:.3f} s ({atom_steps:.1f} M atom-steps/s)")
    width = max(len(label) for label in [*BASELINES.values(), *CASES])
    print(f"{'case':<{width}} {'loop time [s]':>14} {'ratio':>7} {'added':>7}")
    for pair, label in BASELINES.items():
        print(f"{label:<{width}} {ref[pair]:>14.3f} {1.0:>7.3f} {'':>7}")
    for name, (pair, _) in CASES.items():
        t = min(times[name])
        ratio = t / ref[pair]
        print(f"{name:<{width}} {t:>14.3f} {ratio:>7.3f} {100 * (ratio - 1):>6.1f}%")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
