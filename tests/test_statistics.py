"""The report's bootstrap intervals (sb3_vic.statistics): rliable's statistics and scheme, exact where a
probability of improvement takes few values, and printed digits that do not move with the bootstrap's seed."""

import itertools
from pathlib import Path

import numpy as np
import pytest
from rliable import metrics

from sb3_vic import statistics
from sb3_vic.report import PROBABILITY_STEP, SCORE_STEP, final_scores, load_trials
from sb3_vic.statistics import Interval, compositions, improvement, interval

ROOT = Path(__file__).resolve().parents[1]


def test_point_estimates_are_rlibles_statistics():
    rng = np.random.default_rng(3)
    x, y = rng.normal(0, 1, 7).round(1), rng.normal(0.2, 1, 9).round(1)  # rounded: ties occur
    assert improvement(x, y).point == pytest.approx(metrics.probability_of_improvement(x[:, None], y[:, None]))
    assert interval(x, "mean").point == pytest.approx(metrics.aggregate_mean(x[:, None]))
    assert interval(x, "iqm").point == pytest.approx(metrics.aggregate_iqm(x[:, None]))


def test_compositions_are_every_resample_with_its_probability():
    counts, weights = compositions(4)
    assert len(counts) == 35 and (counts.sum(axis=1) == 4).all() and len({tuple(c) for c in counts}) == 35
    assert weights.sum() == pytest.approx(1.0)
    drawn = {tuple(np.bincount(draw, minlength=4)) for draw in itertools.product(range(4), repeat=4)}
    assert drawn == {tuple(c) for c in counts}  # the 4^4 ordered draws fall on exactly these 35


def test_the_exact_interval_is_the_bootstrap_enumerated_on_both_sides():
    """3 and 4 trials: every pair of resamples (10 x 20 count vectors) enumerated by brute force gives the same
    2.5 % and 97.5 % quantiles as the convolution."""
    x, y = np.array([1.0, 3.0, 2.0]), np.array([2.0, 0.5, 4.0, 1.5])
    cx, wx = compositions(3)
    cy, wy = compositions(4)
    comparisons = (x[:, None] > y[None, :]) + 0.5 * (x[:, None] == y[None, :])
    values = (cx @ comparisons @ cy.T / 12).ravel()
    probabilities = np.outer(wx, wy).ravel()
    order = np.argsort(values, kind="stable")
    cdf = np.cumsum(probabilities[order])
    low, high = (values[order][np.argmax(cdf >= q - 1e-9)] for q in (0.025, 0.975))
    found = improvement(x, y)
    assert (found.low, found.high) == pytest.approx((low, high)) and found.mc_error == 0 and found.resamples == 0
    swapped = improvement(y, x)  # the larger arm first: P(y > x) = 1 - P(x > y), the interval mirrored
    assert (swapped.point, swapped.low, swapped.high) == pytest.approx((1 - found.point, 1 - high, 1 - low))


def test_the_exact_interval_agrees_with_a_million_draws():
    rng = np.random.default_rng(0)
    x, y = rng.normal(0, 1, 5), rng.normal(0.5, 1, 10)
    exact = improvement(x, y)
    comparisons = (x[:, None] > y[None, :]) + 0.0
    counts_x = rng.multinomial(5, np.full(5, 0.2), size=1_000_000)
    counts_y = rng.multinomial(10, np.full(10, 0.1), size=1_000_000)
    draws = np.einsum("rj,rj->r", counts_x @ comparisons, counts_y) / 50
    low, high = np.percentile(draws, [2.5, 97.5])
    assert abs(exact.low - low) <= 0.01 and abs(exact.high - high) <= 0.01  # one lattice step, 1 / (2 n m)


@pytest.mark.parametrize("sweep", ["hopper_2x2", "hopper_study_30", "arm_study_height"])
def test_the_printed_ends_do_not_move_with_the_bootstrap_seed(sweep):
    """Every interval the report prints for a committed sweep: across bootstrap seeds, each end moves by less than
    the step it is printed to (issue 73: at 500 resamples the ends moved by up to 0.04)."""
    finals = final_scores(load_trials(ROOT / "sweeps" / "results" / sweep))
    for values in finals.values():
        for name in ("mean", "iqm"):
            draws = [interval(values, name, seed) for seed in range(3)]
            step = min(d.step(SCORE_STEP) for d in draws)
            for end in ("low", "high"):
                ends = [getattr(d, end) for d in draws]
                assert max(ends) - min(ends) < step, (sweep, name, ends, step)
    pairs = list(itertools.combinations(finals.values(), 2))
    for x, y in pairs[::max(1, len(pairs) // 12)]:  # up to a dozen pairs a sweep: the default suite's time
        draws = [improvement(x, y, seed) for seed in range(3)]
        assert max(d.step(PROBABILITY_STEP) for d in draws) == PROBABILITY_STEP
        for end in ("low", "high"):
            ends = [getattr(d, end) for d in draws]
            assert max(ends) - min(ends) < PROBABILITY_STEP, (sweep, ends)


def test_issue_73s_cell_reads_by_its_exact_interval():
    """TD3 without the filter, P(variable > Kp 5): 500 resamples gave [0.48, 0.98]; the exact interval is the one
    the issue's 50k-200k resamples converged to."""
    finals = final_scores(load_trials(ROOT / "sweeps" / "results" / "hopper_2x2"))
    found = improvement(finals["td3 Hopper-VariableGain-v0 action_filter=1.0"],
                        finals["td3 Hopper-FixedGain-v0 action_filter=1.0 kp=5.0"])
    assert found.format(PROBABILITY_STEP) == "0.76 [0.51, 0.97]"


def test_an_interval_is_printed_to_digits_its_monte_carlo_error_supports():
    assert Interval(221.14, 214.06, 227.33, 0.004, 200_000).format(0.1) == "221.1 [214.1, 227.3]"
    assert Interval(221.14, 214.06, 227.33, 0.03, 200_000).format(0.1) == "221 [214, 227]"
    assert Interval(1333.0, 1201.0, 1448.0, 0.4, 200_000).format(0.1) == "1330 [1200, 1450]"
    assert Interval(0.756, 0.51, 0.97, 0.0, 0).format(0.01) == "0.76 [0.51, 0.97]"


def test_an_unknown_statistic_or_an_empty_arm_is_refused():
    with pytest.raises(ValueError, match="unknown statistic 'median': use one of mean, iqm"):
        interval(np.arange(3.0), "median")
    with pytest.raises(ValueError, match="needs a trial a side, got 0 and 3"):
        improvement(np.array([]), np.arange(3.0))


def test_a_constant_arm_has_a_degenerate_interval():
    assert interval(np.full(4, 2.0), "mean") == Interval(2.0, 2.0, 2.0, 0.0, 0)
    assert statistics.improvement(np.array([1.0]), np.array([0.0])) == Interval(1.0, 1.0, 1.0, 0.0, 0)
