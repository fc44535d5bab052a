"""workflows.publish.scorecard: claims declare their test, rows come from products, every shipped verdict pinned."""

import json

import pytest

from workflows.engines.deck_runner import PROJECT_ROOT
from workflows.publish import verdicts as v
from workflows.publish.scorecard import evaluate, load_claims, markdown

# Every shipped claim's verdict from the committed products: a change of a rule, a parameter or a
# product shows here in the diff.
SHIPPED = {
    "000-single-head": "single run",
    "000-vortex-pair": "single run",
    "000-head-scaling": "single run",
    "000-rear-push": "single run",
    "000-drag-instability": "single run",
    "000-head-width": "single run",
    "000-head-tail": "single run",
    "000-speed-peak": "single run",
    "003-table2-mixed-005": "differs",
    "003-table2-bottom-005": "differs",
    "003-table2-top-005": "differs",
    "003-table2-mixed-02": "differs",
    "003-table2-bottom-02": "differs",
    "003-table2-top-02": "differs",
    "003-table2-paper-mixed-005": "differs",
    "003-table2-paper-bottom-005": "agrees",
    "003-table2-paper-top-005": "differs",
    "003-table2-paper-mixed-02": "differs",
    "003-table2-paper-bottom-02": "differs",
    "003-table2-paper-top-02": "differs",
    "003-table2-init-005": "contrary",
    "003-table2-init-02": "not resolved",
    "003-table2-paper-init-005": "contrary",
    "003-table2-paper-init-02": "contrary",
    "003-fig11-ratio15-flat": "contrary",
    "003-fig11-ratio15-flat-body": "reproduced",
    "003-fig11-ratio2-flat": "contrary",
    "003-fig11-ratio3-minimum": "not resolved",
    "003-fig11-ratio4-minimum": "not resolved",
    "003-fig11-ratio2-flat-body": "not resolved",
    "003-fig11-ratio3-minimum-body": "reproduced",
    "003-fig11-ratio4-minimum-body": "reproduced",
    "003-fig21-fall-height": "reproduced",
    "003-fig21-fall-height-body": "reproduced",
    "002-repose-round": "single run",
    "002-stability-round": "single run",
    "002-repose-convex": "single run",
    "002-stability-convex": "single run",
    "002-repose-nonconvex": "single run",
    "002-stability-nonconvex": "single run",
    "002-round-lower": "single run",
    "002-convex-repose": "single run",
    "002-nonconvex-stability": "single run",
    "002-ball-bearing": "single run",
    "002-polygon-repose-round": "not resolved",
    "002-polygon-stability-round": "differs",
    "002-polygon-repose-convex": "differs",
    "002-polygon-stability-convex": "differs",
    "002-polygon-repose-nonconvex": "agrees",
    "002-polygon-stability-nonconvex": "differs",
    "002-polygon-round-below-convex": "reproduced",
    "002-polygon-round-below-nonconvex": "reproduced",
    "002-polygon-convex-repose": "not resolved",
    "002-polygon-nonconvex-stability": "not resolved",
    "002-polygon-ball-bearing": "reproduced",
    "001-cs6-cs7-peak": "not resolved",
    "001-cs6-cs7-scatter": "reproduced",
    "001-cs6-cs7-width": "reproduced",
    "001-cs6-cs8-front": "agrees",
    "001-cs6-cs8-mu": "agrees",
    "001-cs6-cs8-scatter": "agrees",
    "001-psm-factor-110": "agrees",
    "001-psm-factor-45": "not resolved",
    "001-psm-attack": "not resolved",
    "001-psm-widens": "reproduced",
    "001-psm-attack-spread": "agrees",
}


def claim(**fields):
    base = {"id": "x", "study": "003", "quantity": "mu", "published": 0.36, "citation": "Table 2",
            "command": "make sweep SWEEP=s.toml", "kind": "value", "resolution_relative": 0.1,
            "key": "mu_global", "select": {"vs": 0.05, "init": "mixed"}, "source": "results/s/index.csv"}
    return {**base, **fields}


def write_index(root, rows):
    path = root / "results" / "s" / "index.csv"
    path.parent.mkdir(parents=True)
    path.write_text("key,vs,init,mu_global,status\n" + "".join(f"k{i},{vs},{init},{mu},ok\n"
                                                              for i, (vs, init, mu) in enumerate(rows)))


def test_every_shipped_verdict_is_pinned():
    rows = [evaluate(c) for c in load_claims(PROJECT_ROOT / "workflows" / "published.toml")]
    assert {r["claim_id"]: r["verdict"] for r in rows} == SHIPPED


def test_no_agreement_is_claimed_on_fewer_than_three_seeds():
    for c in load_claims(PROJECT_ROOT / "workflows" / "published.toml"):
        row = evaluate(c)
        if row["verdict"] in (v.AGREES, v.REPRODUCED, v.DIFFERS, v.CONTRARY):
            assert row["n_seeds"] >= 3, row["claim_id"]


def test_a_row_holds_the_fields_of_scorecard_json(tmp_path):
    write_index(tmp_path, [(0.05, "mixed", 0.35), (0.05, "mixed", 0.37), (0.05, "mixed", 0.36), (0.2, "mixed", 0.9)])
    row = evaluate(claim(), tmp_path)
    assert {"study", "claim_id", "kind", "published", "published_sd", "measured", "n_seeds", "se", "p",
            "verdict", "rule", "product"} <= row.keys()
    assert (row["verdict"], row["measured"], row["n_seeds"], row["p"]) == (v.AGREES, 0.36, 3, None)
    assert row["product"] == "results/s/index.csv" and "2 sqrt(SE^2 + 0.0^2)" in row["rule"]
    assert evaluate(claim(published=0.39), tmp_path)["verdict"] == v.DIFFERS


def test_an_effect_row_reports_its_p(tmp_path):
    write_index(tmp_path, [(0.05, "mixed", x) for x in (0.30, 0.31, 0.29)] +
                [(0.2, "mixed", x) for x in (0.40, 0.42, 0.41)])
    row = evaluate(claim(kind="effect", a={"vs": 0.05}, b={"vs": 0.2}, direction="higher", published="rises"),
                   tmp_path)
    assert row["verdict"] == v.REPRODUCED and 0 < row["p"] < 0.01 and row["published"] is None
    assert row["measured"]["vs 0.05"] == 0.3 and row["measured"]["vs 0.2"] == 0.41


def test_a_missing_product_is_not_run_with_its_command(tmp_path):
    row = evaluate(claim(), tmp_path)
    assert row["verdict"] == v.NOT_RUN and row["measured"] is None
    assert "not run (`make sweep SWEEP=s.toml`)" in markdown([row])


def test_an_ours_measure_is_marked_in_the_table(tmp_path):
    write_index(tmp_path, [(0.05, "mixed", 0.36)])
    row = evaluate(claim(ours="rollers left out"), tmp_path)
    assert row["verdict"] == v.SINGLE_RUN and "mu [ours: rollers left out]" in markdown([row])


def test_summary_measures_show_their_criterion_but_claim_nothing_on_one_run(tmp_path):
    (tmp_path / "results").mkdir()
    summary = {"triangle": {"small": {"head_to_tail": 2.0}, "large": {"head_to_tail": 1.2}}}
    (tmp_path / "results" / "summary.json").write_text(json.dumps(summary))
    row = evaluate(claim(kind="effect", measure="head_tail", source="results/summary.json"), tmp_path)
    assert row["verdict"] == v.SINGLE_RUN and row["notes"]["criterion met"] is False
    assert row["measured"] == {"small": 2.0, "large": 1.2}


@pytest.mark.parametrize("fields,message", [
    ({"kind": "agreement"}, "kind must be one of value, effect, magnitude, got 'agreement'"),
    ({"kind": "magnitude"}, "a magnitude claim needs a, b, published_value, band"),
    ({"kind": "effect", "shape": "flat", "along": "vs"}, "an effect claim needs band_relative"),
    ({"kind": "effect", "measure": "nothing"}, "unknown measure 'nothing'"),
])
def test_a_claim_that_does_not_declare_its_test_is_refused(tmp_path, fields, message):
    base = claim(**fields)
    toml = "[[claim]]\n" + "".join(f"{k} = {json.dumps(x) if not isinstance(x, dict) else _inline(x)}\n"
                                    for k, x in base.items())
    path = tmp_path / "claims.toml"
    path.write_text(toml)
    with pytest.raises(ValueError, match=message):
        load_claims(path)


def _inline(table: dict) -> str:
    return "{ " + ", ".join(f"{k} = {json.dumps(x)}" for k, x in table.items()) + " }"


def test_the_shipped_claims_load_and_cite():
    claims = load_claims(PROJECT_ROOT / "workflows" / "published.toml")
    assert len({c["id"] for c in claims}) == len(claims) >= 14
    assert all(c["citation"].startswith("study ") and c["command"] for c in claims)


def test_a_drum_angle_of_three_seeds_takes_the_value_rule():
    from workflows.publish import verdicts as v
    from workflows.publish.summary_measures import drum_angle

    claim = {"select": {"shapes": "convex"}, "key": "angle_of_marginal_stability", "published": 41.38,
             "published_sd": 1.9, "resolution_relative": 0.10}
    run = {"angle_of_marginal_stability": 37.3, "angle_of_marginal_stability_std": 2.4, "n_avalanches": 7}
    assert drum_angle(claim, {"runs": {"convex": run}}).verdict == v.SINGLE_RUN
    near = {"runs": {"convex": run}, "seeds": {"convex": {"angle_of_marginal_stability": [40.0, 41.0, 42.0]}}}
    judged = drum_angle(claim, near)
    assert (judged.verdict, judged.n_seeds, judged.measured) == (v.AGREES, 3, 41.0)
    far = {"runs": {"convex": run}, "seeds": {"convex": {"angle_of_marginal_stability": [35.0, 36.0, 37.0]}}}
    assert drum_angle(claim, far).verdict == v.DIFFERS    # |36 - 41.38| > 2 sqrt(0.58^2 + 1.9^2)


def test_a_flat_claim_over_named_levels_takes_its_band_from_the_lowest_group(tmp_path):
    from workflows.publish import verdicts as v
    from workflows.publish.scorecard_groups import judge

    index = tmp_path / "index.csv"
    means = {"mixed": 0.40, "small_bottom": 0.31, "small_top": 0.39}
    index.write_text("key,init,vs,mu_global,status\n" + "".join(
        f"k{name}{k},{name},0.05,{mu + 0.001 * k},ok\n" for name, mu in means.items() for k in range(3)))
    claim = {"id": "t", "kind": "effect", "shape": "flat", "along": "init", "select": {"vs": 0.05},
             "key": "mu_global", "band_relative": 0.10}
    judged = judge(claim, index)
    assert judged.verdict == v.CONTRARY and judged.measured["band"] == pytest.approx(0.1 * 0.311)
    assert list(judged.measured["mean"]) == ["mixed", "small_bottom", "small_top"]
    assert judge({**claim, "band_relative": 0.5}, index).verdict == v.REPRODUCED    # 0.09 + 2 SE < 0.156


def test_a_drum_difference_over_seeds_takes_the_welch_test_or_its_band():
    from workflows.publish import verdicts as v
    from workflows.publish.summary_measures import drum_seeds

    claim = {"a": {"shapes": "convex"}, "b": {"shapes": "nonconvex"}, "key": "angle_of_marginal_stability",
             "direction": "higher"}
    summary = {"seeds": {"convex": {"angle_of_marginal_stability": [35.0, 36.0, 37.0]},
                         "nonconvex": {"angle_of_marginal_stability": [39.0, 40.0, 41.0]}}}
    judged = drum_seeds(claim, summary)
    assert judged.verdict == v.REPRODUCED and judged.measured["difference"] == 4.0
    assert judged.p == pytest.approx(0.00805, abs=5e-5)    # t = 4 / sqrt(2/3) = 4.90, 4 degrees of freedom
    assert drum_seeds({**claim, "direction": "lower"}, summary).verdict == v.CONTRARY
    two = {"seeds": {**summary["seeds"], "nonconvex": {"angle_of_marginal_stability": [39.0, 40.0]}}}
    assert drum_seeds(claim, two).verdict == v.SINGLE_RUN
    assert drum_seeds({**claim, "b": {"shapes": "round"}}, summary).verdict == v.NOT_RUN
    flat = {"a": claim["a"], "b": claim["b"], "key": claim["key"]}
    assert drum_seeds({**flat, "band": 6.0}, summary).verdict == v.REPRODUCED    # 4 + 2 x 0.82 <= 6
    assert drum_seeds({**flat, "band": 2.0}, summary).verdict == v.CONTRARY     # 4 - 1.63 > 2
