import math

import pytest
from scipy import stats as sps

from tooluse_report import stats


def test_mann_whitney_equals_scipy():
    a = [0.10, 0.12, 0.31, 0.25, 0.22, 0.17, 0.40, 0.28, 0.19, 0.33]
    b = [0.05, 0.07, 0.11, 0.02, 0.09, 0.13, 0.08, 0.06, 0.04, 0.12]
    r = stats.mann_whitney(a, b)
    ref = sps.mannwhitneyu(a, b, alternative="two-sided")
    assert r.u == ref.statistic
    assert r.p == ref.pvalue
    assert r.method == "asymptotic"  # both samples have more than 8 values
    assert (r.n1, r.n2) == (10, 10)


def test_small_samples_without_ties_use_the_exact_method():
    r = stats.mann_whitney([1, 2, 3], [4, 5, 6])
    assert r.method == "exact"
    assert r.u == 0
    assert r.rank_biserial == -1.0
    assert r.p == pytest.approx(0.1)  # exact: 2 / C(6,3)


def test_ties_switch_to_asymptotic():
    assert stats.scipy_method([1, 2, 2], [3, 4, 5]) == "asymptotic"


def test_rank_biserial_sign_and_range():
    assert stats.mann_whitney([5, 6, 7], [1, 2, 3]).rank_biserial == 1.0
    assert stats.mann_whitney([1, 2, 3], [1, 2, 3]).rank_biserial == 0.0


def test_holm_step_down():
    # Sorted p: 0.01 (x3), 0.02 (x2 -> 0.04), 0.04 (x1 -> 0.04, monotone)
    assert stats.holm([0.04, 0.01, 0.02]) == pytest.approx([0.04, 0.03, 0.04])
    assert stats.holm([0.5, 0.6]) == pytest.approx([1.0, 1.0])
    adjusted = stats.holm([0.01, math.nan])
    assert adjusted[0] == pytest.approx(0.01)
    assert math.isnan(adjusted[1])


def test_stars():
    assert stats.stars(5e-5) == "****"
    assert stats.stars(5e-4) == "***"
    assert stats.stars(5e-3) == "**"
    assert stats.stars(0.04) == "*"
    assert stats.stars(0.05) == "ns"


def test_empty_sample_is_an_error():
    with pytest.raises(ValueError):
        stats.mann_whitney([], [1.0])
