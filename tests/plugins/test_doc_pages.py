"""Every style's doc page (lammps_plugins/doc) has the shared sections, in the LAMMPS order,
and the index's table links every page once."""

import re
from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[2] / "lammps_plugins" / "doc"
TEMPLATE = ["Syntax", "Examples", "Description", "Output", "Restart", "Restrictions", "Related commands",
            "Default"]


def section_titles(text: str) -> list[str]:
    lines = text.split("\n")
    return [lines[k - 1].strip() for k in range(1, len(lines))
            if len(lines[k]) >= 3 and set(lines[k]) == {'"'} and lines[k - 1].strip()]


PAGES = sorted(p for p in DOC.glob("*.rst") if p.name != "index.rst")


@pytest.mark.parametrize("page", [p.name for p in PAGES])
def test_doc_page_follows_the_template(page):
    assert section_titles((DOC / page).read_text()) == TEMPLATE


def test_every_plugin_style_has_a_page():
    assert [p.stem for p in PAGES] == ["compute_wall_gran_force", "fix_rotation_retard",
                                                         "fix_rotne_prager", "fix_wall_gran_opt", "fix_wall_reach",
                                                         "pair_gran_walton_braun",
                                                         "pair_granular_opt", "pair_polygon_area",
                                                         "region_block_rotated",
                                                         "region_chute_bed"]


def test_the_index_links_every_page_once_and_names_an_existing_test():
    index = (DOC / "index.rst").read_text()
    assert sorted(re.findall(r"<(\w+)>`", index)) == [p.stem for p in PAGES]
    root = DOC.parents[1]
    tests = re.findall(r"``(tests/[\w/.]+)``", index)
    assert len(tests) == len(PAGES)
    for path in tests:
        assert (root / path).exists(), path
