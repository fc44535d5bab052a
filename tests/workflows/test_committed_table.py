"""workflows.publish.committed_table: a benchmark's table with the command and the commits that made it."""

import re

from workflows.publish.committed_table import write_table


def test_the_table_file_holds_caption_table_and_provenance(tmp_path):
    path = write_table(tmp_path / "results" / "bench.md", "cap", ["| a |", "|---|", "| 1 |"],
                       "python bench/b.py --np 2", ["bbb", "aaa", "bbb"])
    lines = path.read_text().splitlines()
    assert lines[:5] == ["cap", "", "| a |", "|---|", "| 1 |"] and lines[5] == ""
    assert re.fullmatch(r"\(`python bench/b.py --np 2`; runs at commit aaa, bbb; table written at commit "
                        r"\S+, \d{4}-\d\d-\d\d, \S+ with \d+ cores\.\)", lines[6]), lines[6]
    assert not list(tmp_path.glob("results/*.tmp*"))


def test_without_run_commits_only_the_table_commit_is_given(tmp_path):
    text = write_table(tmp_path / "t.md", "cap", ["| a |"], "python bench/b.py").read_text()
    assert "runs at commit" not in text and "table written at commit" in text
