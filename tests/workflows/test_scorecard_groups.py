"""workflows.publish.scorecard_groups: case-against-case verdicts on constructed sweep indexes."""

import math

import pytest

from workflows.publish.scorecard import AGREES, DIFFERS, NOT_RUN, TREND, evaluate


def write_index(root, rows, columns=("cs", "peak")):
    path = root / "results" / "s" / "index.csv"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("key," + ",".join(columns) + ",status\n"
                    + "".join(f"k{i}," + ",".join(map(str, r)) + ",ok\n" for i, r in enumerate(rows)))


def claim(rule, **fields):
    base = {"id": "x", "study": "001", "quantity": "q", "published": "p", "citation": "c",
            "command": "make sweep SWEEP=s.toml", "rule": rule, "key": "peak",
            "a": {"cs": "cs6"}, "b": {"cs": "cs7"}, "source": "results/s/index.csv"}
    return {**base, **fields}


def cases(a, b):
    return [("cs6", v) for v in a] + [("cs7", v) for v in b]


def test_difference_z_is_d_over_the_combined_standard_error(tmp_path):
    write_index(tmp_path, cases([9.0, 10.0, 11.0], [11.0, 12.0, 13.0]))
    row = evaluate(claim("minor_difference", minor=0.0), tmp_path)
    se = math.hypot(1 / math.sqrt(3), 1 / math.sqrt(3))
    assert row["measured"] == {"cs cs6": 10.0, "cs cs7": 12.0, "difference": "+20.0 %", "z": round(2 / se, 2)}
    assert row["scatter"] == round(se, 4) and row["preset"] == "3 seeds"
    assert row["verdict"] == DIFFERS    # z = 2.45 and 20 % > minor 0
    assert evaluate(claim("minor_difference", minor=0.25), tmp_path)["verdict"] == AGREES


def test_minor_agrees_when_the_seeds_do_not_resolve_the_difference(tmp_path):
    write_index(tmp_path, cases([8.0, 10.0, 12.0], [10.0, 12.0, 14.0]))    # z = 1.22
    assert evaluate(claim("minor_difference", minor=0.0), tmp_path)["verdict"] == AGREES


@pytest.mark.parametrize("b,direction,verdict", [
    ([13.0, 14.0, 15.0], None, AGREES),         # +40 %, z 4.9
    ([13.0, 14.0, 15.0], "higher", AGREES),
    ([13.0, 14.0, 15.0], "lower", DIFFERS),     # resolved, the wrong way
    ([9.5, 11.5, 13.5], "higher", TREND),       # +15 %, z 1.3
    ([9.5, 10.0, 10.5], None, DIFFERS),         # z 0
])
def test_noticeable_needs_a_resolved_difference_of_the_right_sign(tmp_path, b, direction, verdict):
    write_index(tmp_path, cases([9.0, 10.0, 11.0], b))
    assert evaluate(claim("noticeable_difference", direction=direction), tmp_path)["verdict"] == verdict


def test_ratio_about_a_published_factor(tmp_path):
    write_index(tmp_path, cases([19.0, 20.0, 21.0], [9.0, 10.0, 11.0]))    # ratio 2.0
    row = evaluate(claim("ratio_about", published_value=2.0), tmp_path)
    assert row["verdict"] == AGREES and row["measured"]["ratio"] == 2.0
    assert evaluate(claim("ratio_about", published_value=3.0), tmp_path)["verdict"] == TREND     # > 1, too far
    assert evaluate(claim("ratio_about", published_value=0.5), tmp_path)["verdict"] == DIFFERS   # other side of 1
    assert evaluate(claim("ratio_about", published_value=2.4, about=0.25), tmp_path)["verdict"] == AGREES
    assert evaluate(claim("ratio_about", published_value=2.4, about=0.1), tmp_path)["verdict"] == TREND


def test_ratio_about_a_quoted_reduction_scales_with_the_effect(tmp_path):
    write_index(tmp_path, cases([6.4, 6.5, 6.6], [9.9, 10.0, 10.1]))    # 35 % lower: ratio 0.65
    assert evaluate(claim("ratio_about", published_value=0.8), tmp_path)["verdict"] == AGREES   # 0.25 x 0.8
    row = evaluate(claim("ratio_about", published_value=0.8, tolerance_on="effect"), tmp_path)
    assert row["verdict"] == TREND    # 20 % +- 5 %: 35 % lower is beyond it, on the same side of 1


def test_summed_keys_and_one_seed_is_not_run(tmp_path):
    write_index(tmp_path, [("cs6", 1.0, 2.0), ("cs6", 2.0, 2.0), ("cs7", 1.0, 1.0)], columns=("cs", "l", "r"))
    row = evaluate(claim("minor_difference", key=None, keys=["l", "r"]), tmp_path)
    assert row["verdict"] == NOT_RUN    # cs7 has one seed: no scatter to compare with


def test_no_minimum_over_v_s(tmp_path):
    flat = [(vs, mu) for vs, level in ((0.0, 0.40), (0.3, 0.41), (0.6, 0.40), (1.0, 0.41))
            for mu in (level - 0.01, level, level + 0.01)]
    write_index(tmp_path, flat, columns=("vs", "peak"))
    row = evaluate(claim("no_minimum", along="vs", a=None, b=None), tmp_path)
    assert row["verdict"] == AGREES and row["measured"]["mean"] == {"0": 0.4, "0.3": 0.41, "0.6": 0.4, "1": 0.41}
    dip = [(vs, mu - 0.08 if vs == 0.6 else mu) for vs, mu in flat]
    write_index(tmp_path, dip, columns=("vs", "peak"))
    row = evaluate(claim("no_minimum", along="vs", a=None, b=None), tmp_path)
    assert row["verdict"] == DIFFERS and row["measured"]["deepest interior"].startswith("vs 0.6: -0.0800")


def test_a_minimum_over_v_s_within_a_selection(tmp_path):
    rows = [(ratio, vs, mu + (dip if vs == 0.6 and ratio == 3 else 0.0))
            for ratio, dip in ((2, 0.0), (3, -0.08)) for vs in (0.0, 0.3, 0.6, 1.0)
            for mu in (0.39, 0.40, 0.41)]
    write_index(tmp_path, rows, columns=("ratio", "vs", "peak"))
    row = evaluate(claim("minimum", along="vs", select={"ratio": 3}, a=None, b=None), tmp_path)
    assert row["verdict"] == AGREES and row["measured"]["deepest interior"].startswith("vs 0.6: -0.0800")
    assert row["measured"]["lowest interior"].startswith("vs 0.6: -0.0800")
    assert evaluate(claim("minimum", along="vs", select={"ratio": 2}, a=None, b=None), tmp_path)["verdict"] == DIFFERS
    shallow = [(r, vs, mu + (0.075 if (r, vs) == (3, 0.6) else 0.0)) for r, vs, mu in rows]    # 0.005 below: 0.6 se
    write_index(tmp_path, shallow, columns=("ratio", "vs", "peak"))
    assert evaluate(claim("minimum", along="vs", select={"ratio": 3}, a=None, b=None), tmp_path)["verdict"] == TREND
