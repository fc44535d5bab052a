"""Atom-step rate of the study-001 flows against stock LAMMPS's granular benchmark, in one run.

    python bench/bench_scene_speed.py [--np 2] [--preset small] [--scenes chute,psm,channel]
                                      [--stock-steps 2000] [--set NAME=VALUE ...]
                                      [--variant LABEL:NAME=VALUE[,NAME=VALUE...] ...]

Stock: the wheel's own ``share/lammps/bench/in.chute`` (32,000 atoms,
gran/hooke/history), run for ``--stock-steps`` steps before the scenes and
again after them; the ratio is taken against the faster of the two (a
single stock run of a few seconds ranged over 12-18 M atom-steps/s on 2
ranks on this shared machine, while the scenes' loops held). Scenes: each deck at
the preset with its own defaults (``--set`` passes variables to every scene,
e.g. ``skin=0.006``); each deck's flow is its last run (the fill and settle
runs before it are not timed). For each it
prints the flow's atom-steps per second, the ratio to stock measured in the
same run and the loop breakdown (Pair, Neigh, Comm, Output, Modify, Other
shares of the loop, averaged over ranks), from the log's last "Loop time"
and "MPI task timing breakdown".

``--variant`` runs every scene once more per variant, with those variables
on top of ``--set``, in the same run: the cost of one part is the change in
loop time when a variant removes or replaces it (the profile table of issue
17), e.g.

    --variant stock:accel=off
    --variant no-retard:retard=0 --variant no-images:snap_dt=100
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from workflows.engines.deck_runner import lmp_command  # noqa: E402
from workflows.engines.lammps_env import executable  # noqa: E402

SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")
SCENES = {
    "chute": ("decks/chute.in", {"dam": 1}),
    "psm": ("decks/psm.in", {}),
    "channel": ("decks/channel.in", {}),
}
_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def stock_deck() -> Path:
    """The wheel's bench/in.chute (next to its data.chute)."""
    lmp = Path(executable("lmp")).resolve()
    import lammps
    share = Path(lammps.__file__).resolve().parent / "share" / "lammps" / "bench"
    if not (share / "in.chute").is_file():
        raise FileNotFoundError(f"no in.chute in {share} (lmp is {lmp})")
    return share / "in.chute"


def last_loop(log_text: str) -> dict:
    """Rate and breakdown of a log's last timed run."""
    matches = list(_LOOP.finditer(log_text))
    if not matches:
        raise ValueError("no 'Loop time of' line in the log")
    m = matches[-1]
    seconds, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    tail = log_text[m.end():]
    shares = {}
    for section in SECTIONS:
        row = re.search(rf"^{section}\s*\|\s*([0-9.eE+-]+)?\s*\|\s*([0-9.eE+-]+)\s*\|.*?\|\s*([0-9.]+)\s*$",
                        tail, re.MULTILINE)
        shares[section] = float(row.group(3)) if row else float("nan")
    return {"loop_s": seconds, "procs": procs, "steps": steps, "atoms": atoms,
            "rate": steps * atoms / seconds if seconds > 0 else float("nan"), "shares": shares}


def run(cmd: list[str], cwd: Path, timeout: float = 7200) -> str:
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace", timeout=timeout)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd[:4])} ... exited {proc.returncode}:\n{proc.stdout[-2000:]}")
    return proc.stdout


def time_stock(work: Path, steps: int, nprocs: int) -> dict:
    deck = stock_deck()
    copy = work / "stock"
    copy.mkdir(exist_ok=True)
    shutil.copy(deck.parent / "data.chute", copy / "data.chute")
    (copy / "in.chute").write_text(re.sub(r"^run\s+\d+", f"run {steps}", deck.read_text(), flags=re.MULTILINE))
    cmd = [executable("lmp"), "-in", "in.chute", "-log", "log.lammps", "-screen", "none"]
    if nprocs > 1:
        cmd = [executable("mpirun"), "-np", str(nprocs)] + cmd
    run(cmd, copy)
    return last_loop((copy / "log.lammps").read_text())


def time_scene(name: str, work: Path, preset: str, nprocs: int, extra: dict) -> dict:
    deck, own = SCENES[name]
    variables = {"preset": preset, **own, **extra}
    out = work / f"{name}_flow"
    out.parent.mkdir(parents=True, exist_ok=True)
    run(lmp_command(deck, {**variables, "out": out}, nprocs), ROOT)
    return last_loop((out / "log.lammps").read_text())


def parse_setting(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"--set takes NAME=VALUE, got {text!r}")
    return name, value


def parse_variant(text: str) -> tuple[str, dict]:
    label, sep, settings = text.partition(":")
    if not sep or not label or not settings:
        raise argparse.ArgumentTypeError(f"--variant takes LABEL:NAME=VALUE[,NAME=VALUE...], got {text!r}")
    return label, dict(parse_setting(item) for item in settings.split(","))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--preset", default="small", choices=["tiny", "small", "paper"])
    parser.add_argument("--scenes", default="chute,psm,channel")
    parser.add_argument("--stock-steps", type=int, default=2000)
    parser.add_argument("--set", action="append", default=[], type=parse_setting, metavar="NAME=VALUE")
    parser.add_argument("--variant", action="append", default=[], type=parse_variant,
                        metavar="LABEL:NAME=VALUE[,...]")
    parser.add_argument("--work", type=Path, default=None, help="keep the runs here (default a temporary folder)")
    args = parser.parse_args(argv)
    scenes = [s for s in args.scenes.split(",") if s]
    unknown = [s for s in scenes if s not in SCENES]
    if unknown or args.np < 1:
        parser.error(f"unknown scene(s) {unknown} (known: {', '.join(SCENES)}) or --np < 1")
    with tempfile.TemporaryDirectory() as tmp:
        work = (args.work or Path(tmp)).resolve()
        work.mkdir(parents=True, exist_ok=True)
        rows = {"stock in.chute": time_stock(work, args.stock_steps, args.np)}
        for scene in scenes:
            rows[scene] = time_scene(scene, work, args.preset, args.np, dict(args.set))
            for label, settings in args.variant:
                rows[f"{scene} {label}"] = time_scene(scene, work / label, args.preset, args.np,
                                                      {**dict(args.set), **settings})
        rows["stock in.chute, again"] = time_stock(work, args.stock_steps, args.np)
    # the faster of the two stock runs, one before and one after the scenes:
    # the less disturbed on a shared machine, and the stricter ratio
    stock = max(rows["stock in.chute"]["rate"], rows["stock in.chute, again"]["rate"])
    print(f"atom-steps per second on {args.np} rank(s), preset {args.preset}"
          + (f", {' '.join(f'{k}={v}' for k, v in args.set)}" if args.set else "")
          + "; x stock: against the faster stock run")
    width = max(16, *(len(name) for name in rows))
    header = f"{'run':{width}s} {'atoms':>6s} {'steps':>6s} {'loop s':>8s} {'M atom-steps/s':>15s} {'x stock':>8s} " + \
             " ".join(f"{s:>7s}" for s in SECTIONS)
    print(header)
    for name, r in rows.items():
        print(f"{name:{width}s} {r['atoms']:6d} {r['steps']:6d} {r['loop_s']:8.1f} {r['rate'] / 1e6:15.3f} "
              f"{r['rate'] / stock:8.3f} " + " ".join(f"{r['shares'][s]:6.1f}%" for s in SECTIONS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
