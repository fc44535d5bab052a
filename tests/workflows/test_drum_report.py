"""workflows.reports.drum_report on tiny drum runs: products, index, figures, and a README section
rewritten in place between its markers."""

import csv
import json

from postprocess.avalanches import Avalanches
from postprocess.io.dump import Trajectory
from workflows.reports import drum_report
from workflows.engines.deck_runner import run_deck


def test_report_writes_products_index_figures_and_its_section(tmp_path):
    runs = tmp_path / "drum"
    for shape in ("round", "nonconvex"):
        run_deck("decks/drum.in", runs / f"tiny_{shape}", {"shapes": shape})
    readme = tmp_path / "README.md"
    readme.write_text("# Scenes\n\nintro\n")
    results = tmp_path / "results"
    argv = ["--out", str(runs), "--results", str(results), "--readme", str(readme), "--preset", "tiny"]
    assert drum_report.main(argv) == 0
    product = json.loads((results / "tiny" / "nonconvex.json").read_text())
    # the product is the analysis of the run, not a copy typed in
    direct = Avalanches(drum_radius=product["particles"]["drum_radius"],
                        drum_log=str(runs / "tiny_nonconvex" / "energy.txt"),
                        stages=str(runs / "tiny_nonconvex" / "stages.txt")).run(
        Trajectory([runs / "tiny_nonconvex" / "dump.drum.zst"])).results
    assert product["n_total"] == direct["n_total"] == 40
    assert product["avalanches"] == direct["avalanches"]
    assert product["run"]["variables"]["shapes"] == "nonconvex"
    rows = list(csv.DictReader((results / "index.csv").open()))
    assert [r["shapes"] for r in rows] == ["round", "nonconvex"] and all(r["status"] == "ok" for r in rows)
    assert (results / "figures" / "round_tiny.png").stat().st_size > 10000
    text = readme.read_text()
    assert text.startswith("# Scenes\n\nintro\n") and text.count(drum_report.BEGIN) == 1
    assert "| convex | not run |" in text
    # a second report replaces the section instead of adding one
    assert drum_report.main(argv) == 0
    assert readme.read_text() == text
