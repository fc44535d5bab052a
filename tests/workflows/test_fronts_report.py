"""workflows.reports.fronts_report: the README section is rebuilt between its markers, from the summary."""

from workflows.reports.fronts_report import BEGIN, END, markdown, summarise_linear, write_section


def test_section_is_replaced_between_its_markers(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(f"# Scenes\n\nbefore\n\n{BEGIN}\nold numbers\n{END}\n\nafter\n")
    write_section(readme, markdown({"triangle": {"medium": {"head_to_tail": 2.5, "speed_peak_behind_front": 3.0,
                                                            "head_thickness": 1, "tail_thickness": 0.4,
                                                            "length": 9, "run": "r"}}}))
    text = readme.read_text()
    assert text.count(BEGIN) == 1 and "old numbers" not in text
    assert text.startswith("# Scenes\n\nbefore") and text.rstrip().endswith("after")
    assert "| medium | 2.5 | 3 | n/a |" in text


def test_linear_summary_pools_heads_per_interaction():
    def product(size, hi, seed, heads):
        return {"variables": {"size": size, "hi": hi, "seed": seed}, "growth_rate": 2.0, "tau": 0.5,
                "wavelength": 0.03, "mean_radius": 0.001, "head_count": len(heads),
                "heads": [{"particles": n, "width": w} for n, w in heads]}
    summary = summarise_linear({"a": product("small", "full", 1, [(10, 0.01), (20, 0.02)]),
                                "b": product("large", "full", 1, [(30, 0.03)]),
                                "c": product("small", "self", 1, [(5, 0.2)])})
    fit = summary["head_width_fit"]["full"]
    assert fit["heads"] == 3 and abs(fit["slope"] - 0.001) < 1e-12 and abs(fit["r2"] - 1) < 1e-12
    assert summary["by_size"]["small_full"]["growth_rate_per_tau"] == [1.0]
    assert summary["by_size"]["small_full"]["mean_wavelength_over_a"] == 30.0
