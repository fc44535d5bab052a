"""workflows.publish.readme_tables: the generated docs' measured tables come from results/, not from typing."""

from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish.readme_tables import GENERATED, INCLUDED, TABLES, Included, Table, main, render, render_included

README = PROJECT_ROOT / "docs" / "study_003.md"    # holds TABLES[0]


def test_the_committed_readme_tables_match_the_committed_results():
    assert main(["--check"]) == 0


def test_every_table_has_its_markers_in_one_generated_page():
    texts = [p.read_text() for p in GENERATED]
    for table in TABLES + INCLUDED:
        assert sum(t.count(table.begin()) for t in texts) == 1, table.name
        assert sum(t.count(table.end()) for t in texts) == 1, table.name


def test_a_typed_in_number_is_caught(tmp_path, capsys):
    text = README.read_text()
    begin = text.index(TABLES[0].begin())
    row = text.index("\n| 0.05 |", begin) + 1
    cell = text.index("0.", row + 8)    # the first measured number of the first row
    changed = text[:cell] + "9" + text[cell + 1:]
    copy = tmp_path / "README.md"
    copy.write_text(changed)
    assert main(["--readme", str(copy), "--check"]) == 1
    assert "its generated tables differ from results/ (run `make scorecard`)" in capsys.readouterr().err
    assert main(["--readme", str(copy)]) == 0
    assert copy.read_text() == text


def test_render_groups_seeds_and_sums_columns(tmp_path):
    index = tmp_path / "results" / "x" / "index.csv"
    index.parent.mkdir(parents=True)
    index.write_text("key,case,a,b,wall_s,status\n"
                     "k1,one,1.0,2.0,10,ok\nk2,one,3.0,2.0,20,ok\nk3,two,5.0,1.0,30,ok\nk4,two,,,5,failed\n")
    table = Table("t", "results/x/index.csv", (("case", "case"),), (("a", "a", 2), ("a+b", "a + b", 1)), "make x")
    text = render(table, tmp_path)
    assert "| one | 2.00 +- 1.41 | 4.0 +- 1.4 | 2 | 15 |" in text
    assert "| two | 5.00 | 6.0 | 1 | 30 |" in text    # one seed: the value alone; the failed run left out
    missing = Table("m", "results/none/index.csv", (("case", "case"),), (("a", "a", 2),), "make m")
    assert render(missing, tmp_path) == f"{missing.begin()}\nNot run: `make m`.\n{missing.end()}"


def test_an_included_benchmark_table_is_copied_as_it_stands(tmp_path):
    bench = tmp_path / "results" / "x" / "bench.md"
    bench.parent.mkdir(parents=True)
    bench.write_text("caption\n\n| a |\n|---|\n| 1 |\n\n(`python bench/b.py`; commit abc.)\n")
    table = Included("b", "results/x/bench.md", "python bench/b.py")
    assert render_included(table, tmp_path) == (f"{table.begin()}\ncaption\n\n| a |\n|---|\n| 1 |\n\n"
                                                f"(`python bench/b.py`; commit abc.)\n{table.end()}")
    missing = Included("m", "results/none/bench.md", "python bench/m.py")
    assert render_included(missing, tmp_path) == f"{missing.begin()}\nNot run: `python bench/m.py`.\n{missing.end()}"


def test_the_project_readmes_verdict_counts_match_the_committed_results():
    assert main(["--readme", str(PROJECT_ROOT / "README.md"), "--check"]) == 0
    assert "<!-- verdicts: begin (make scorecard) -->" in (PROJECT_ROOT / "README.md").read_text()
