"""Statistics of the report: two-sided Mann-Whitney U tests between
conditions, Holm-adjusted p-values and the rank-biserial effect size."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy import stats


@dataclass(frozen=True)
class MannWhitney:
    u: float            # U statistic of the first sample (scipy's `statistic`)
    p: float            # two-sided p-value
    method: str         # "exact" or "asymptotic", as scipy chose it
    n1: int
    n2: int
    rank_biserial: float  # 2 U / (n1 n2) - 1: +1 when every a > every b


def scipy_method(a: Sequence[float], b: Sequence[float]) -> str:
    """The method scipy's mannwhitneyu(method='auto') uses for these samples
    (scipy 1.10: asymptotic when both samples exceed 8 values or there are
    ties, exact otherwise)."""
    if len(a) > 8 and len(b) > 8:
        return "asymptotic"
    values = np.concatenate([np.asarray(a, float), np.asarray(b, float)])
    if len(np.unique(values)) < len(values):
        return "asymptotic"
    return "exact"


def mann_whitney(a: Sequence[float], b: Sequence[float]) -> MannWhitney:
    """scipy.stats.mannwhitneyu(a, b, alternative='two-sided'), with the
    method scipy chose and the rank-biserial correlation."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    if len(a) == 0 or len(b) == 0:
        raise ValueError("Mann-Whitney U needs two non-empty samples")
    result = stats.mannwhitneyu(a, b, alternative="two-sided")
    u = float(result.statistic)
    p = float(result.pvalue)
    return MannWhitney(u=u, p=p, method=scipy_method(a, b), n1=len(a), n2=len(b),
                       rank_biserial=2.0 * u / (len(a) * len(b)) - 1.0)


def holm(pvalues: Sequence[float]) -> list[float]:
    """Holm-Bonferroni step-down adjusted p-values, in the input order.
    NaN p-values (a test that could not be made) stay NaN and do not count."""
    idx = [i for i, p in enumerate(pvalues) if not math.isnan(p)]
    m = len(idx)
    order = sorted(idx, key=lambda i: pvalues[i])
    adjusted = [math.nan] * len(pvalues)
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * pvalues[i]))
        adjusted[i] = running
    return adjusted


def stars(p: float) -> str:
    """**** < 1e-4, *** < 1e-3, ** < 0.01, * < 0.05, else 'ns'."""
    if math.isnan(p):
        return ""
    for threshold, mark in ((1e-4, "****"), (1e-3, "***"), (1e-2, "**"), (0.05, "*")):
        if p < threshold:
            return mark
    return "ns"
