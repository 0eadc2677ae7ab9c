"""A battle dropped before its end frees its bots: controllers, robots and greenlets do not pile up."""

from __future__ import annotations

import gc
import weakref

import greenlet

from arena import BattleSettings
from bots import Robot, create_battle

ENDED: list[str] = []


def live_greenlets() -> int:
    gc.collect()
    return sum(1 for o in gc.get_objects() if isinstance(o, greenlet.greenlet))


def dropped_mid_round(bots, turns: int = 5) -> list[weakref.ref]:
    """Start a battle, play a few turns, drop it; weak references to its controllers."""
    battle = create_battle(bots, BattleSettings(num_rounds=3, turn_time_limit=None), seed=1)
    battle.start_round()
    for _ in range(turns):
        battle.step()
    return [weakref.ref(robot.controller) for robot in battle.robots]


def test_dropping_battles_mid_round_frees_every_bot():
    before = live_greenlets()
    controllers = [ref for _ in range(50) for ref in dropped_mid_round(["SpinBot", "Walls"])]
    gc.collect()
    assert [ref for ref in controllers if ref() is not None] == []
    assert live_greenlets() <= before + 1


class Tidy(Robot):
    """Runs a finally block when its code is ended: what a dropped bot still gets to do."""

    def run(self):
        try:
            while True:
                self.ahead(10)
        finally:
            ENDED.append(self.get_name())


def test_close_ends_the_bots_code_at_once():
    ENDED.clear()
    battle = create_battle([Tidy, "SittingDuck"], BattleSettings(num_rounds=2, turn_time_limit=None), seed=1)
    battle.start_round()
    battle.step()
    battle.close()
    assert ENDED == ["Tidy"]
    assert battle.round_over
    battle.close()  # a second close does nothing
    assert ENDED == ["Tidy"]
