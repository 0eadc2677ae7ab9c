"""Ratings with openskill's Plackett-Luce model: one game per round, placed by round score.

Plackett-Luce takes any number of players, so one-on-one and melee rounds are rated the same way. Rounds are
fed in match order, then round order, so the ratings are the same however the matches were run.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Rating:
    """A bot's skill estimate: mean, uncertainty, and the conservative ordinal (mu - 3 sigma) used to rank."""

    mu: float
    sigma: float

    @property
    def ordinal(self) -> float:
        """A 99.7% lower bound on the skill: what leaderboards sort by."""
        return self.mu - 3 * self.sigma


class Ratings:
    """Running openskill ratings of a tournament's bots."""

    def __init__(self, bots: Sequence[str]) -> None:
        from openskill.models import PlackettLuce

        self._model = PlackettLuce()
        self._players = [self._model.rating(name=bot) for bot in bots]

    def play(self, bots: Sequence[int], scores: Sequence[float]) -> None:
        """One round between ``bots`` (tournament indices) with these round scores (higher is better)."""
        teams = [[self._players[b]] for b in bots]
        rated = self._model.rate(teams, scores=list(scores))
        for bot, team in zip(bots, rated, strict=True):
            self._players[bot] = team[0]

    def get(self, bot: int) -> Rating:
        """The current rating of bot ``bot``."""
        player = self._players[bot]
        return Rating(player.mu, player.sigma)
