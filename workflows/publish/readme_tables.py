"""The measured tables of the generated docs, from the committed sweep indexes under results/.

    python -m workflows.publish.readme_tables [--readme FILE ...] [--check]

Without --readme it rewrites every file of GENERATED: the scorecard page,
the study pages and the project README (its verdict counts).

The scorecard's table goes between ``<!-- scorecard: begin (make
scorecard) -->`` and ``<!-- scorecard: end -->``. Each table below groups one index's rows (status ok) by its case variables
and gives every column as the seeds' mean +- standard deviation (the mean
alone for one seed), with the seed count and the mean run time. The tables
live between marker lines ``<!-- table NAME: begin (make scorecard) -->`` and
``<!-- table NAME: end -->``; `make scorecard` rewrites them, ``--check``
exits 1 when the file differs from what the committed products give (the
test suite runs it, so a number typed into a table is caught). A missing
index leaves the table saying "not run" with the command that makes it.
A benchmark's committed table (``Included``: results/<study>/bench_*.md,
written by workflows/publish/committed_table.py) is copied between its markers as it
stands.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path

from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish.scorecard import counts_line, evaluate, load_claims, markdown
from workflows.publish.scorecard_groups import read_rows


@dataclass(frozen=True)
class _Marked:
    """A generated section of the README: between its begin and end marker lines."""
    name: str

    def begin(self) -> str:
        return f"<!-- table {self.name}: begin (make scorecard) -->"

    def end(self) -> str:
        return f"<!-- table {self.name}: end -->"


@dataclass(frozen=True)
class Table(_Marked):
    index: str                          # results/<study>/<spec>/index.csv
    cases: tuple[tuple[str, str], ...]  # (variable, heading) that tell the cases apart
    columns: tuple[tuple[str, str, int], ...]   # (index column or "+"-joined sum, heading, digits)
    command: str
    note: str = ""


@dataclass(frozen=True)
class Included(_Marked):
    path: str                           # results/<study>/<bench>.md
    command: str


_BIDISPERSE = (("mu_global", "mu_global", 3), ("mu_body", "mu_body", 3), ("runaway_count", "rolled away", 0),
               ("gini_small", "Gini (small, final)", 2))
_CHUTE = (("peak_normal", "peak F_n [N]", 2), ("time_of_peak", "t_peak [s]", 3),
          ("impulse_normal", "impulse [N s]", 2), ("front", "front x [m]", 3), ("mu_global", "mu_global", 3),
          ("lateral_width", "deposit width [m]", 3), ("lateral_sd", "lateral sd [m]", 3))
_FIG11 = (("mu_global", "mu_global", 3), ("mu_body", "mu_body", 3), ("h_layer_over_ds", "h_layer / d_s", 2))
_BUILDINGS = "left_peak_normal+middle_peak_normal+right_peak_normal"

TABLES = (
    Table("003-table2-small", "results/003_bidisperse/bidisperse_table2/index.csv",
          (("vs", "v_s"), ("init", "init")), _BIDISPERSE,
          "make sweep SWEEP=workflows/sweeps/bidisperse_table2.toml"),
    Table("003-table2-paper", "results/003_bidisperse/bidisperse_table2_paper/index.csv",
          (("vs", "v_s"), ("init", "init")), _BIDISPERSE,
          "make sweep SWEEP=workflows/sweeps/bidisperse_table2_paper.toml"),
    Table("003-fig11-ratio15", "results/003_bidisperse/bidisperse_fig11_ratio15_small/index.csv",
          (("vs", "v_s"),), _BIDISPERSE[:3],
          "make sweep SWEEP=workflows/sweeps/bidisperse_fig11_ratio15_small.toml"),
    Table("003-fig11-small", "results/003_bidisperse/bidisperse_fig11_small/index.csv",
          (("ratio", "ratio"), ("vs", "v_s")), _FIG11 + (("gini_small", "Gini (small, final)", 2),),
          "make sweep SWEEP=workflows/sweeps/bidisperse_fig11_small.toml"),
    Table("003-ratio833", "results/003_bidisperse/bidisperse_ratio833_small/index.csv",
          (("vs", "v_s"),), _FIG11, "make sweep SWEEP=workflows/sweeps/bidisperse_ratio833_small.toml"),
    Table("003-fig11-area500", "results/003_bidisperse/bidisperse_fig11_area500/index.csv",
          (("ratio", "ratio"), ("vs", "v_s")), _FIG11,
          "make sweep SWEEP=workflows/sweeps/bidisperse_fig11_area500.toml"),
    Table("003-ratio4-paper", "results/003_bidisperse/bidisperse_ratio4_paper/index.csv",
          (("vs", "v_s"),), _FIG11, "make sweep SWEEP=workflows/sweeps/bidisperse_ratio4_paper.toml"),
    Table("003-fall-height", "results/003_bidisperse/bidisperse_fall_height/index.csv",
          (("travel", "travel / d_l"),), _FIG11,
          "make sweep SWEEP=workflows/sweeps/bidisperse_fall_height.toml"),
    Table("003-area-small", "results/003_bidisperse/bidisperse_area_small/index.csv",
          (("area", "area / large discs"),), _FIG11,
          "make sweep SWEEP=workflows/sweeps/bidisperse_area_small.toml"),
    Table("001-chute-cases", "results/001_chute/chute_cases_small/index.csv",
          (("cs", "case"),), _CHUTE, "make sweep SWEEP=workflows/sweeps/chute_cases_small.toml"),
    Table("001-chute-paper", "results/001_chute/chute_paper/index.csv",
          (("cs", "case"),), _CHUTE, "make sweep SWEEP=workflows/sweeps/chute_paper.toml"),
    Table("001-psm", "results/001_psm/psm_cases_small/index.csv",
          (("psm", "matrix"), ("attack", "attack [deg]")),
          (("left_peak_normal", "left [N]", 3), ("middle_peak_normal", "middle [N]", 2),
           ("right_peak_normal", "right [N]", 3), (_BUILDINGS, "sum [N]", 2),
           ("lateral_width", "deposit width [m]", 3), ("lateral_sd", "lateral sd [m]", 3)),
          "make sweep SWEEP=workflows/sweeps/psm_cases_small.toml"),
)


INCLUDED = (
    Included("001-error-chute", "results/001_chute/bench_scene_error_chute.md",
             "python bench/bench_scene_error.py --scene chute --np 2"),
    Included("001-error-channel", "results/001_chute/bench_scene_error_channel.md",
             "python bench/bench_scene_error.py --scene channel --np 2"),
    Included("003-error", "results/003_bidisperse/bench_bidisperse_error.md",
             "python bench/bench_bidisperse_error.py --np 1 --jobs 2"),
)


def _value(row: dict, column: str) -> float | None:
    parts = column.split("+")
    if any(row.get(p) in ("", None) for p in parts):
        return None
    return sum(float(row[p]) for p in parts)


def _cell(values: list[float], digits: int) -> str:
    if not values:
        return "-"
    mean = statistics.fmean(values)
    if len(values) == 1:
        return f"{mean:.{digits}f}"
    return f"{mean:.{digits}f} +- {statistics.stdev(values):.{digits}f}"


def render_included(table: Included, root: Path = PROJECT_ROOT) -> str:
    """The benchmark's committed table between its markers, or "not run" with its command."""
    path = root / table.path
    text = path.read_text().rstrip("\n") if path.exists() else f"Not run: `{table.command}`."
    return f"{table.begin()}\n{text}\n{table.end()}"


def render(table: Table, root: Path = PROJECT_ROOT) -> str:
    """The table's section, markers included."""
    path = root / table.index
    lines = [table.begin()]
    if not path.exists():
        lines.append(f"Not run: `{table.command}`.")
    else:
        rows = read_rows(path)
        keys = [c for c, _ in table.cases]
        groups: dict[tuple, list[dict]] = {}
        for r in rows:
            groups.setdefault(tuple(r.get(k, "") for k in keys), []).append(r)
        heads = [h for _, h in table.cases] + [h for _, h, _ in table.columns] + ["seeds", "run [s]"]
        lines += ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
        for case, members in groups.items():
            cells = [v if v != "" else "-" for v in case]
            for column, _, digits in table.columns:
                cells.append(_cell([v for v in (_value(r, column) for r in members) if v is not None], digits))
            walls = [float(r["wall_s"]) for r in members if r.get("wall_s") not in ("", None)]
            cells += [str(len(members)), f"{statistics.fmean(walls):.0f}" if walls else "-"]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
        lines.append(f"(`{table.index}`, mean +- the seeds' standard deviation; `{table.command}`.)")
    lines.append(table.end())
    return "\n".join(lines)


SCORECARD_BEGIN, SCORECARD_END = "<!-- scorecard: begin (make scorecard) -->", "<!-- scorecard: end -->"


def scorecard_section(root: Path = PROJECT_ROOT) -> str:
    """The whole scorecard (workflows/publish/scorecard.py) as a README section, markers included."""
    claims = load_claims(root / "workflows" / "published.toml")
    table = markdown([evaluate(c, root) for c in claims]).split("\n", 4)[4].rstrip("\n")
    return f"{SCORECARD_BEGIN}\n{table}\n{SCORECARD_END}"


COUNTS_BEGIN, COUNTS_END = "<!-- verdicts: begin (make scorecard) -->", "<!-- verdicts: end -->"


def counts_section(root: Path = PROJECT_ROOT) -> str:
    """The scorecard's verdict counts, one line between its markers (the project README)."""
    claims = load_claims(root / "workflows" / "published.toml")
    return f"{COUNTS_BEGIN}{counts_line([evaluate(c, root) for c in claims])}{COUNTS_END}"


def _replace(body: str, begin: str, end: str, text: str) -> str:
    if begin in body and end in body:
        return body[:body.index(begin)] + text + body[body.index(end) + len(end):]
    return body


def rewrite(readme: Path, root: Path = PROJECT_ROOT) -> str:
    """The README with the scorecard and every table that has markers in it regenerated."""
    body = _replace(readme.read_text(), SCORECARD_BEGIN, SCORECARD_END, scorecard_section(root))
    body = _replace(body, COUNTS_BEGIN, COUNTS_END, counts_section(root))
    for table in TABLES:
        body = _replace(body, table.begin(), table.end(), render(table, root))
    for included in INCLUDED:
        body = _replace(body, included.begin(), included.end(), render_included(included, root))
    return body


GENERATED = [PROJECT_ROOT / "docs" / name for name in
             ("scorecard.md", "study_000.md", "study_001.md", "study_002.md", "study_003.md", "deck_choices.md")]
GENERATED.append(PROJECT_ROOT / "README.md")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m workflows.publish.readme_tables", description=__doc__.splitlines()[0])
    parser.add_argument("--readme", type=Path, action="append", default=None,
                        help="a file with generated sections (repeatable; default: GENERATED)")
    parser.add_argument("--check", action="store_true", help="exit 1 if the README's tables are stale")
    args = parser.parse_args(argv)
    stale = 0
    for readme in args.readme or GENERATED:
        fresh = rewrite(readme)
        if args.check:
            if fresh != readme.read_text():
                print(f"{readme}: its generated tables differ from results/ (run `make scorecard`)",
                      file=sys.stderr)
                stale = 1
        else:
            readme.write_text(fresh)
    return stale


if __name__ == "__main__":
    sys.exit(main())
