"""Schedules: who meets whom, in which blocks of rounds, with which seeds."""

from __future__ import annotations

import pytest

from tournaments import TournamentConfig
from tournaments.schedule import match_seed, schedule


def test_round_robin_meets_every_pair_in_blocks_of_rounds() -> None:
    config = TournamentConfig(("A", "B", "C", "D"), rounds=25, rounds_per_match=10)
    matches = schedule(config)
    assert len(matches) == 6 * 3
    assert [m.rounds for m in matches[::6]] == [10, 10, 5]
    assert {m.bots for m in matches} == {(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)}
    assert [m.bots for m in matches[:6]] == [m.bots for m in matches[6:12]]   # block by block
    assert [m.index for m in matches] == list(range(18))


def test_gauntlet_and_melee() -> None:
    gauntlet = schedule(TournamentConfig(("A", "B", "C"), mode="gauntlet", rounds=1))
    assert [m.bots for m in gauntlet] == [(0, 1), (0, 2)]
    melee = schedule(TournamentConfig(("A", "B", "C"), mode="melee", rounds=4, rounds_per_match=2))
    assert [m.bots for m in melee] == [(0, 1, 2), (0, 1, 2)]


def test_match_seeds_depend_on_the_tournament_seed_and_index_only() -> None:
    config = TournamentConfig(("A", "B", "C"), rounds=20, seed=5)
    seeds = [m.seed for m in schedule(config)]
    assert seeds == [match_seed(5, i) for i in range(len(seeds))]
    assert len(set(seeds)) == len(seeds)
    assert seeds != [m.seed for m in schedule(TournamentConfig(config.bots, rounds=20, seed=6))]


@pytest.mark.parametrize(("changes", "message"), [
    ({"bots": ("A",)}, "at least 2 bots"),
    ({"bots": ("A", "A")}, "repeated: A"),
    ({"mode": "ladder"}, "unknown mode"),
    ({"rounds": 0}, "--rounds"),
    ({"width": 100}, "width"),
    ({"seed": -1}, "non-negative"),
])
def test_bad_configs_say_what_is_wrong(changes: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        TournamentConfig(**{"bots": ("A", "B"), **changes})
