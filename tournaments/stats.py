"""The statistics RoboRumble and LiteRumble report, as small pure functions."""

from __future__ import annotations

import math
from collections.abc import Iterable
from statistics import NormalDist


def wilson_interval(successes: int, trials: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a success rate; (0, 1) when there were no trials."""
    if trials == 0:
        return 0.0, 1.0
    if not 0 <= successes <= trials:
        raise ValueError(f"{successes} successes cannot come from {trials} trials")
    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    p = successes / trials
    centre = p + z * z / (2 * trials)
    spread = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials))
    denominator = 1 + z * z / trials
    return max(0.0, (centre - spread) / denominator), min(1.0, (centre + spread) / denominator)


def percentage_score(mine: float, theirs: float) -> float:
    """A bot's share of a pairing's score in percent (RoboRumble's pairing score); 50 when nobody scored."""
    total = mine + theirs
    return 50.0 if total == 0 else 100.0 * mine / total


def average_percentage_score(pairing_scores: Iterable[float]) -> float:
    """APS: the mean of a bot's percentage scores, one per pairing (each pairing weighs the same)."""
    scores = list(pairing_scores)
    return sum(scores) / len(scores) if scores else 0.0


def pairing_win(percent: float) -> float:
    """A pairing counted for the win share: 1 when won (over 50%), 0.5 when drawn, 0 when lost."""
    return 1.0 if percent > 50.0 else 0.5 if percent == 50.0 else 0.0
