"""A tournament split into matches: a pairing and a block of its rounds, each with its own seed.

A match's seed depends only on the tournament seed and the match's index, so the results are the same
whatever the number of workers, the backend or the order in which matches finish. Matches are ordered block by
block (the first block of every pairing, then the second ...), so a partial tournament covers every pairing.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from tournaments.config import TournamentConfig


@dataclass(frozen=True, slots=True)
class Match:
    """One battle of a tournament: some of the rounds of one pairing."""

    index: int
    """Position in the schedule; the key of the match in the results."""
    bots: tuple[int, ...]
    """Indices into the tournament's bots, in battle order."""
    first_round: int
    """Index of the match's first round within its pairing."""
    rounds: int
    """Rounds in this match."""
    seed: int
    """The battle's seed."""


def pairings(config: TournamentConfig) -> list[tuple[int, ...]]:
    """The groups of bots that meet: every pair, the first bot against each other one, or everyone."""
    count = len(config.bots)
    if config.mode == "round-robin":
        return list(itertools.combinations(range(count), 2))
    if config.mode == "gauntlet":
        return [(0, other) for other in range(1, count)]
    return [tuple(range(count))]


def match_seed(tournament_seed: int, index: int) -> int:
    """The seed of match ``index``: a 32-bit value from the tournament seed and the index alone."""
    return int(np.random.SeedSequence([tournament_seed, index]).generate_state(1)[0])


def schedule(config: TournamentConfig) -> list[Match]:
    """Every match of the tournament, in index order."""
    blocks = [(first, min(config.rounds_per_match, config.rounds - first))
              for first in range(0, config.rounds, config.rounds_per_match)]
    matches: list[Match] = []
    for first, rounds in blocks:
        for group in pairings(config):
            index = len(matches)
            matches.append(Match(index, group, first, rounds, match_seed(config.seed, index)))
    return matches
