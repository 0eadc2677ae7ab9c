"""The statistics RoboRumble and LiteRumble report, as small pure functions."""

from __future__ import annotations

from collections.abc import Iterable

from brains.stats import wilson_interval

__all__ = ["average_percentage_score", "pairing_win", "percentage_score", "wilson_interval"]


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
