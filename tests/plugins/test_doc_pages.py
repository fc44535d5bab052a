"""Every style's doc page (lammps_plugins/doc) has the shared sections, in the LAMMPS order."""

from pathlib import Path

import pytest

DOC = Path(__file__).resolve().parents[2] / "lammps_plugins" / "doc"
TEMPLATE = ["Syntax", "Examples", "Description", "Output", "Restart", "Restrictions", "Related commands",
            "Default"]


def section_titles(text: str) -> list[str]:
    lines = text.split("\n")
    return [lines[k - 1].strip() for k in range(1, len(lines))
            if len(lines[k]) >= 3 and set(lines[k]) == {'"'} and lines[k - 1].strip()]


@pytest.mark.parametrize("page", sorted(p.name for p in DOC.glob("*.rst")))
def test_doc_page_follows_the_template(page):
    assert section_titles((DOC / page).read_text()) == TEMPLATE


def test_every_plugin_style_has_a_page():
    assert sorted(p.stem for p in DOC.glob("*.rst")) == ["compute_wall_gran_force", "fix_rotation_retard",
                                                         "fix_rotne_prager", "fix_wall_gran_hooke", "fix_wall_reach",
                                                         "pair_gran_walton_braun",
                                                         "pair_granular_hooke", "region_block_rotated",
                                                         "region_chute_bed"]
