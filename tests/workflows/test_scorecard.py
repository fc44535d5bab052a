"""workflows.publish.scorecard: verdicts from products, 'not run' with its command, nothing typed in."""

import json

from workflows.publish.scorecard import AGREES, DIFFERS, NOT_RUN, TREND, evaluate, load_claims, markdown
from workflows.engines.deck_runner import PROJECT_ROOT


def claim(**fields):
    base = {"id": "x", "study": "003", "quantity": "mu", "published": 0.36, "citation": "Table 2",
            "command": "make sweep SWEEP=s.toml", "rule": "within_scatter", "key": "mu_global",
            "select": {"vs": 0.05, "init": "mixed"}, "source": "results/s/index.csv"}
    return {**base, **fields}


def write_index(root, rows):
    path = root / "results" / "s" / "index.csv"
    path.parent.mkdir(parents=True)
    path.write_text("key,vs,init,mu_global,status\n" + "".join(f"k{i},{vs},{init},{mu},ok\n"
                                                              for i, (vs, init, mu) in enumerate(rows)))


def test_within_scatter_agrees_and_differs_by_twice_the_seeds_deviation(tmp_path):
    write_index(tmp_path, [(0.05, "mixed", 0.35), (0.05, "mixed", 0.37), (0.05, "mixed", 0.36),
                           (0.2, "mixed", 0.9)])
    row = evaluate(claim(), tmp_path)
    assert row["verdict"] == AGREES and row["measured"] == 0.36 and row["preset"] == "3 seeds"
    assert row["scatter"] == 0.01
    assert evaluate(claim(published=0.39), tmp_path)["verdict"] == DIFFERS    # 3 deviations away


def test_one_seed_shows_its_value_but_waits_for_seeds_to_judge(tmp_path):
    write_index(tmp_path, [(0.05, "mixed", 0.36)])
    row = evaluate(claim(), tmp_path)
    assert (row["verdict"], row["measured"], row["preset"]) == (NOT_RUN, 0.36, "1 seed")
    assert "not run with enough seeds to judge (`make sweep SWEEP=s.toml`)" in markdown([row])


def test_a_missing_product_is_not_run_with_its_command(tmp_path):
    row = evaluate(claim(), tmp_path)
    assert row["verdict"] == NOT_RUN and row["measured"] is None
    assert "not run (`make sweep SWEEP=s.toml`)" in markdown([row])


def test_statement_rules_read_the_summary(tmp_path):
    (tmp_path / "results").mkdir()
    summary = {"linear": {"head_width_fit": {"full": {"slope": 0.001, "r2": 0.6, "heads": 40}}}}
    (tmp_path / "results" / "summary.json").write_text(json.dumps(summary))
    row = evaluate(claim(rule="head_width", source="results/summary.json"), tmp_path)
    assert row["verdict"] == TREND
    summary["linear"]["head_width_fit"]["full"]["r2"] = 0.85
    (tmp_path / "results" / "summary.json").write_text(json.dumps(summary))
    assert evaluate(claim(rule="head_width", source="results/summary.json"), tmp_path)["verdict"] == AGREES


def test_the_shipped_claims_load_and_cite():
    claims = load_claims(PROJECT_ROOT / "workflows" / "published.toml")
    assert len({c["id"] for c in claims}) == len(claims) >= 14
    assert all(c["citation"].startswith("study ") and c["command"] for c in claims)


def drum_summary(tmp_path, runs, findings):
    path = tmp_path / "results" / "002_drum" / "summary.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps({"preset": "small", "runs": runs, "findings": findings}))


def drum_claim(**fields):
    return claim(**{"study": "002", "rule": "drum_angle", "key": "angle_of_marginal_stability",
                    "published": 45.14, "published_sd": 2.26, "select": {"shapes": "nonconvex"},
                    "source": "results/002_drum/summary.json", "command": "make study002", **fields})


def test_drum_angles_agree_within_twice_the_combined_avalanche_scatter(tmp_path):
    run = {"angle_of_marginal_stability": 40.0, "angle_of_marginal_stability_std": 1.5, "n_avalanches": 7}
    drum_summary(tmp_path, {"nonconvex": run}, {})
    # |40 - 45.14| = 5.14 <= 2 hypot(1.5, 2.26) = 5.42
    row = evaluate(drum_claim(), tmp_path)
    assert row["verdict"] == AGREES and row["measured"] == 40.0 and row["scatter"] == 1.5
    assert row["preset"] == "small, 1 seed, 7 avalanches"
    assert evaluate(drum_claim(published_sd=0.0), tmp_path)["verdict"] == DIFFERS    # 5.14 > 3.0
    assert evaluate(drum_claim(select={"shapes": "round"}), tmp_path)["verdict"] == NOT_RUN


def test_drum_findings_rules(tmp_path):
    gap = lambda d, sd: {"difference": d, "combined_sd": sd, "in_sd": d / sd}
    findings = {"round_below_nonround_repose": {"convex": gap(9.0, 2.0), "nonconvex": gap(3.0, 2.0)},
                "convex_nonconvex_repose": gap(-0.5, 2.0),
                "nonconvex_above_convex_stability": gap(1.0, 2.0),
                "bulk_slide_share": {"round": 0.4, "convex": 0.1, "nonconvex": 0.05}}
    drum_summary(tmp_path, {}, findings)
    verdicts = {rule: evaluate(claim(rule=rule, source="results/002_drum/summary.json"), tmp_path)["verdict"]
                for rule in ("drum_round_lower", "drum_convex_repose", "drum_nonconvex_stability",
                             "drum_ball_bearing")}
    # the non-convex gap is 1.5 sd: below the rule's 2 sd, so a trend only
    assert verdicts == {"drum_round_lower": TREND, "drum_convex_repose": AGREES,
                        "drum_nonconvex_stability": TREND, "drum_ball_bearing": AGREES}
