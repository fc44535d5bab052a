"""workflows.publish.verdicts: each verdict word is one test, checked on numbers with known answers."""

import math
import statistics

import pytest

from workflows.publish import verdicts as v


def test_value_agrees_within_twice_the_combined_error_and_differs_beyond():
    seeds = [0.35, 0.36, 0.37]    # mean 0.36, sd 0.01, SE 0.01/sqrt(3) = 0.005774
    se = 0.01 / math.sqrt(3)
    assert v.value(seeds, 0.36 + 1.99 * se, 0.0, 0.1).verdict == v.AGREES
    assert v.value(seeds, 0.36 + 2.01 * se, 0.0, 0.1).verdict == v.DIFFERS
    # the study's own sd widens the bound: sqrt(SE^2 + 0.01^2) = 0.011547
    assert v.value(seeds, 0.36 + 0.023, 0.01, 0.1).verdict == v.AGREES
    assert v.value(seeds, 0.36 + 0.0235, 0.01, 0.1).verdict == v.DIFFERS
    judged = v.value(seeds, 0.36, 0.0, 0.1)
    assert (judged.measured, judged.n_seeds, judged.se) == (0.36, 3, round(se, 4))


def test_value_is_not_resolved_when_twice_the_standard_error_exceeds_the_resolution():
    seeds = [0.2, 0.3, 0.4]    # SE 0.0577: 2 SE = 0.115
    assert v.value(seeds, 0.3, 0.0, 0.11).verdict == v.NOT_RESOLVED
    assert v.value(seeds, 0.3, 0.0, 0.12).verdict == v.AGREES


@pytest.mark.parametrize("seeds,verdict", [([], v.NOT_RUN), ([0.3], v.SINGLE_RUN), ([0.3, 0.31], v.SINGLE_RUN)])
def test_fewer_than_three_seeds_claim_nothing(seeds, verdict):
    judged = v.value(seeds, 0.3, 0.0, 0.1)
    assert judged.verdict == verdict and judged.n_seeds == len(seeds)


def welch_by_hand(a, b):
    """Welch's t and Welch-Satterthwaite degrees of freedom, from their formulas."""
    va, vb = statistics.variance(a) / len(a), statistics.variance(b) / len(b)
    t = (statistics.fmean(b) - statistics.fmean(a)) / math.sqrt(va + vb)
    df = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
    return t, df


def test_welch_p_is_the_two_sided_tail_of_welchs_t():
    from scipy import stats

    a, b = [1.0, 1.2, 0.9, 1.1], [1.3, 1.5, 1.6]
    t, df = welch_by_hand(a, b)
    assert v.welch_p(v.Group(a), v.Group(b)) == pytest.approx(2 * stats.t.sf(abs(t), df), rel=1e-12)


def test_effect_reproduced_contrary_and_not_resolved_by_sign_and_p():
    low, high = v.Group([1.0, 1.1, 0.9]), v.Group([2.0, 2.1, 1.9])
    assert v.effect(low, high, "higher").verdict == v.REPRODUCED
    assert v.effect(low, high, "lower").verdict == v.CONTRARY
    assert v.effect(high, low, "any").verdict == v.REPRODUCED
    near = v.Group([1.05, 0.95, 1.12])
    judged = v.effect(low, near, "higher")
    assert judged.verdict == v.NOT_RESOLVED and judged.p > 0.05
    with pytest.raises(ValueError, match="direction must be higher, lower or any, got 'up'"):
        v.effect(low, high, "up")


def test_a_minimum_needs_the_interior_below_both_ends():
    g = lambda *x: v.Group(list(x))
    dip = {0.0: g(1.0, 1.02, 0.98), 0.5: g(0.8, 0.81, 0.79), 1.0: g(1.1, 1.12, 1.08)}
    assert v.minimum(dip).verdict == v.REPRODUCED
    # below the lower end only: not both ends -> not reproduced; above neither -> not contrary
    half = {0.0: g(1.0, 1.02, 0.98), 0.5: g(0.99, 1.03, 0.97), 1.0: g(1.1, 1.12, 1.08)}
    assert v.minimum(half).verdict == v.NOT_RESOLVED
    rise = {0.0: g(1.0, 1.02, 0.98), 0.5: g(1.3, 1.31, 1.29), 1.0: g(1.5, 1.52, 1.48)}
    assert v.minimum(rise).verdict == v.CONTRARY


def test_flat_compares_the_range_of_the_means_with_the_band():
    g = lambda *x: v.Group(list(x))
    groups = {0.0: g(1.0, 1.01, 0.99), 0.5: g(1.03, 1.04, 1.02)}    # range 0.03, SE_range 0.0082
    assert v.flat(groups, 0.05).verdict == v.REPRODUCED
    assert v.flat(groups, 0.01).verdict == v.CONTRARY
    assert v.flat(groups, 0.035).verdict == v.NOT_RESOLVED


def test_magnitude_interval_against_the_band():
    a, b = v.Group([4.0, 4.1, 3.9]), v.Group([2.0, 2.05, 1.95])    # ratio 2.0
    assert v.magnitude(a, b, 2.0, 0.5).verdict == v.AGREES
    assert v.magnitude(a, b, 3.0, 0.5).verdict == v.DIFFERS
    assert v.magnitude(a, b, 2.0, 0.01).verdict == v.NOT_RESOLVED
    shown = v.magnitude(a, b, 2.0, 0.5).measured
    low, high = shown["95 % interval"]
    assert low < 2.0 < high and shown["ratio"] == 2.0
