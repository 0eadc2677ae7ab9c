"""Tiny bots and a battle runner for engine tests."""

from __future__ import annotations

from collections.abc import Sequence

from arena import BattleSettings, TurnSnapshot
from bots import AdvancedRobot, Robot, create_battle


class Duck(AdvancedRobot):
    """Does nothing at all."""


class RobotDuck(Robot):
    """A Robot-kind bot that does nothing."""


def run_turns(bots: Sequence, positions, turns: int, **settings) -> list[TurnSnapshot]:
    """Play one round up to ``turns`` turns (or its end) and return the snapshots (index 0 is the start)."""
    battle = create_battle(bots, BattleSettings(num_rounds=1, turn_time_limit=None, **settings), seed=1,
                           positions=positions)
    snaps: list[TurnSnapshot] = []
    battle.add_observer(snaps.append)
    with battle._watchdog:
        battle.start_round()
        while not battle.round_over and battle.time < turns:
            battle.step()
    return snaps
