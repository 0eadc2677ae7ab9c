"""Intervals and tests for the learners' reports and the robot-learning experiments: small samples, no scipy.

- :func:`mean_interval`: a percentile bootstrap interval for a mean (seeded, so a table is reproducible).
- :func:`wilson_interval`: Wilson's score interval for a share (learned runs out of all runs; also the learners'
  reports' and the tournaments' win rates).
- :func:`mann_whitney`: the Mann-Whitney U test (normal approximation with the tie correction), one- or two-sided.
- :func:`difference_interval`: a bootstrap interval for the difference of two means.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from statistics import NormalDist
from typing import Literal

import numpy as np


def _normal_cdf(x: float) -> float:
    return 0.5 * math.erfc(-x / math.sqrt(2.0))


def mean_interval(values: Sequence[float], level: float = 0.95, resamples: int = 4000,
                  seed: int = 0) -> tuple[float, float] | None:
    """Percentile bootstrap interval of the mean of ``values`` (None for fewer than two values)."""
    data = np.asarray(values, dtype=np.float64)
    if len(data) < 2:
        return None
    rng = np.random.default_rng(seed)
    means = data[rng.integers(0, len(data), (resamples, len(data)))].mean(axis=1)
    tail = (1.0 - level) / 2
    return float(np.quantile(means, tail)), float(np.quantile(means, 1.0 - tail))


def difference_interval(first: Sequence[float], second: Sequence[float], level: float = 0.95,
                        resamples: int = 4000, seed: int = 0) -> tuple[float, float] | None:
    """Percentile bootstrap interval of ``mean(first) - mean(second)``, each sample resampled on its own."""
    a, b = np.asarray(first, dtype=np.float64), np.asarray(second, dtype=np.float64)
    if len(a) < 2 or len(b) < 2:
        return None
    rng = np.random.default_rng(seed)
    diffs = (a[rng.integers(0, len(a), (resamples, len(a)))].mean(axis=1)
             - b[rng.integers(0, len(b), (resamples, len(b)))].mean(axis=1))
    tail = (1.0 - level) / 2
    return float(np.quantile(diffs, tail)), float(np.quantile(diffs, 1.0 - tail))


def wilson_interval(successes: int, trials: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a success rate (95% by default); (0, 1) when there were no trials."""
    if trials == 0:
        return 0.0, 1.0
    if not 0 <= successes <= trials:
        raise ValueError(f"{successes} successes cannot come from {trials} trials")
    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    p = successes / trials
    centre = p + z * z / (2 * trials)
    spread = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials))
    denominator = 1 + z * z / trials
    low = 0.0 if successes == 0 else max(0.0, (centre - spread) / denominator)
    high = 1.0 if successes == trials else min(1.0, (centre + spread) / denominator)
    return low, high


Alternative = Literal["less", "greater", "two-sided"]


@dataclass(frozen=True, slots=True)
class UTest:
    """A Mann-Whitney U test's result."""

    u: float
    """U of the first sample: pairs (x, y) with x > y, ties counted a half."""
    p: float
    """p-value of the chosen alternative."""
    alternative: Alternative


def mann_whitney(first: Sequence[float], second: Sequence[float],
                 alternative: Alternative = "two-sided") -> UTest:
    """Mann-Whitney U test of ``first`` against ``second``; ``"less"``: the first tends to be smaller.

    p from the normal approximation with the tie correction and a continuity correction of 1/2 (good from
    about 8 values per sample). Two identical samples give p = 1.
    """
    x, y = np.asarray(first, dtype=np.float64), np.asarray(second, dtype=np.float64)
    n1, n2 = len(x), len(y)
    if n1 < 1 or n2 < 1:
        raise ValueError("the U test needs at least one value in each sample")
    values = np.concatenate([x, y])
    order = np.argsort(values, kind="mergesort")
    ranks = np.empty(len(values))
    sorted_values = values[order]
    i = 0
    ties = 0.0
    while i < len(values):
        j = i
        while j + 1 < len(values) and sorted_values[j + 1] == sorted_values[i]:
            j += 1
        ranks[order[i:j + 1]] = (i + j) / 2 + 1
        t = j - i + 1
        ties += t ** 3 - t
        i = j + 1
    u = float(ranks[:n1].sum() - n1 * (n1 + 1) / 2)
    mean = n1 * n2 / 2
    n = n1 + n2
    variance = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))) if n > 1 else 0.0
    if variance <= 0:
        return UTest(u, 1.0, alternative)
    sd = math.sqrt(variance)
    if alternative == "less":
        p = _normal_cdf((u - mean + 0.5) / sd)
    elif alternative == "greater":
        p = 1.0 - _normal_cdf((u - mean - 0.5) / sd)
    elif alternative == "two-sided":
        p = min(1.0, 2 * (1.0 - _normal_cdf(max(abs(u - mean) - 0.5, 0.0) / sd)))
    else:
        raise ValueError(f"the alternative is 'less', 'greater' or 'two-sided', not {alternative!r}")
    return UTest(u, min(1.0, p), alternative)
