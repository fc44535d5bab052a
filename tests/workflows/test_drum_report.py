"""workflows.reports.drum_report on tiny drum runs: products, index, figures, and a README section
rewritten in place between its markers."""

import csv
import json
import shutil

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


def test_runs_of_several_seeds_are_products_of_their_own_and_summed_over_seeds(tmp_path):
    folders = [tmp_path / "seed1", tmp_path / "seed2"]
    for seed, out in zip((1, 2), folders):
        run_deck("decks/drum.in", out / "tiny_convex", {"shapes": "convex", "seed": seed})
    results, readme = tmp_path / "results", tmp_path / "README.md"
    readme.write_text("# Scenes\n")
    argv = ["--out", *map(str, folders), "--results", str(results), "--readme", str(readme), "--preset", "tiny"]
    assert drum_report.main(argv) == 0
    one, two = (json.loads((results / "tiny" / name).read_text()) for name in ("convex.json", "convex_seed2.json"))
    assert (one["run"]["variables"]["seed"], two["run"]["variables"]["seed"]) == ("1", "2")
    summary = json.loads((results / "summary.json").read_text())
    assert summary["seeds"]["convex"]["seeds"] == [1, 2]
    assert summary["seeds"]["convex"]["angle_of_repose"] == [one["angle_of_repose"], two["angle_of_repose"]]
    assert summary["runs"]["convex"]["angle_of_repose"] == one["angle_of_repose"]    # the lowest seed's
    assert summary["seeds"]["convex"]["bulk_slide_share"] == [one["bulk_slide_share"], two["bulk_slide_share"]]
    assert "- none yet: each set needs two seeds or more." in readme.read_text()    # one set: no differences
    assert [r["seed"] for r in csv.DictReader((results / "index.csv").open())] == ["1", "2"]
    assert "| convex | 1, 2 |" in readme.read_text()
    # the same seed twice is refused
    assert drum_report.main(["--out", str(folders[0]), str(folders[0]), "--results", str(results),
                             "--readme", str(readme), "--preset", "tiny"]) == 2


def test_the_differences_between_sets_over_seeds_give_welch_p():
    over = {"convex": {"angle_of_marginal_stability": [35.0, 36.0, 37.0], "angle_of_repose": [28.0, 28.5]},
            "nonconvex": {"angle_of_marginal_stability": [39.0, 40.0, 41.0], "angle_of_repose": [28.0]}}
    lines = drum_report.seed_differences(over)
    # t = 4 / sqrt(2/3) on 4 degrees of freedom; phi_R has one non-convex seed and is left out
    assert lines == ["- angle of marginal stability, nonconvex minus convex: 4 deg (p = 0.008; 3 and 3 seeds); "
                     "the study: +3.76 deg."]


def test_keep_products_reads_a_gone_runs_committed_product_and_leaves_it_as_it_was(tmp_path):
    runs, results, readme = tmp_path / "drum", tmp_path / "results", tmp_path / "README.md"
    for shape in ("round", "convex"):
        run_deck("decks/drum.in", runs / f"tiny_{shape}", {"shapes": shape})
    readme.write_text("# Scenes\n")
    argv = ["--out", str(runs), "--results", str(results), "--readme", str(readme), "--preset", "tiny"]
    assert drum_report.main(argv) == 0
    first = json.loads((results / "summary.json").read_text())
    product, figure = (results / "tiny" / "round.json").read_bytes(), (results / "figures" / "round_tiny.png").read_bytes()
    # the round run's folder is gone: without the flag its row goes, with it the committed product stands
    shutil.rmtree(runs / "tiny_round")
    assert drum_report.main(argv) == 0
    assert list(json.loads((results / "summary.json").read_text())["runs"]) == ["convex"]
    assert drum_report.main(argv + ["--keep-products"]) == 0
    summary = json.loads((results / "summary.json").read_text())
    assert summary["runs"] == first["runs"] and summary["findings"] == first["findings"]
    assert summary["kept"] == [f"round, seed 1: {results / 'tiny' / 'round.json'}, its run at commit "
                               f"{first['runs']['round']['run']['git_revision']}"]
    assert (results / "tiny" / "round.json").read_bytes() == product
    assert (results / "figures" / "round_tiny.png").read_bytes() == figure
    assert [r["shapes"] for r in csv.DictReader((results / "index.csv").open())] == ["round", "convex"]
    assert "Read from committed products" in readme.read_text()
    assert json.loads((results / "provenance.json").read_text())["runs"]["round, seed 1"].startswith("kept: ")
    # a file there that is not a product is refused by name
    (results / "tiny" / "round.json").write_text("{}")
    try:
        drum_report.main(argv + ["--keep-products"])
    except SystemExit as stop:
        assert str(stop) == f"drum_report: {results / 'tiny' / 'round.json'}: not a drum product (no 'run' or " \
                            "'particles'), cannot keep it"
    else:
        raise AssertionError("a non-product was kept")
