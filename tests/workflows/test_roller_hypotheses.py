"""workflows.reports.roller_hypotheses: the comparison row of each hypothesis, and rows kept from a last table."""

import json

import pytest
from scipy import stats

import workflows.reports.roller_hypotheses as rh

CASE = next(iter(rh.CASES))


def runs(mu, count):
    return [{"runaway_count": count + k, "mu_global": mu + 0.01 * k, "mu_body": 0.4 + 0.01 * k, "front": 40.0 + k,
             "height": 3.0 + 0.1 * k}
            for k in range(3)]


def test_rolling_rows_are_compared_with_the_hooke_contact_not_the_baseline():
    values = {("baseline", CASE): runs(0.29, 40), ("hooke contact", CASE): runs(0.20, 70),
              ("rolling mu_R 0.05 (diagnostic)", CASE): runs(0.25, 30)}
    table = rh.summarise(values, [1, 2, 3])
    row = table[f"rolling mu_R 0.05 (diagnostic) | {CASE}"]
    assert row["against"] == "hooke contact"
    # mu_global 0.25 against the hooke contact's 0.20 (the baseline's 0.29 is farther off), sd 0.01 each
    assert row["mu_global_p"] == pytest.approx(stats.ttest_ind([0.25, 0.26, 0.27], [0.20, 0.21, 0.22]).pvalue)
    assert table[f"hooke contact | {CASE}"]["mu_global_p"] < 0.01    # against the baseline
    assert table[f"baseline | {CASE}"]["against"] is None


def test_rows_not_run_again_are_kept_with_their_commit(tmp_path):
    path = tmp_path / "hypotheses.json"
    path.write_text(json.dumps({"seeds": [1, 2, 3], "table": {
        f"box 15 d_l | {CASE}": {"runaway_count": 29.0},
        f"walls e 0.5 | {CASE}": {"runaway_count": 1.0, "commit": "abc1234"},
        f"a hypothesis since removed | {CASE}": {"runaway_count": 5.0}}}))
    kept = rh._earlier_rows(path, ["baseline", "walls e 0.5"], [1, 2, 3])
    assert kept == {f"box 15 d_l | {CASE}": {"commit": rh.EARLIER_COMMIT, "runaway_count": 29.0}}
    assert rh._earlier_rows(path, ["baseline"], [1, 2]) == {}    # other seeds: nothing kept
    assert rh._row_order(set(kept) | {f"baseline | {CASE}"}) == [f"baseline | {CASE}", f"box 15 d_l | {CASE}"]
