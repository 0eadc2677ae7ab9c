"""What the greenlet bot API costs per turn: idle greenlet bots against idle plain controllers.

Both battles have two robots that never move or fire, so the engine does the same work; the difference per turn
is the price of running bots in greenlets (two switches, the status event, the event queue). CPU time, best of
five, so that other load on the machine matters less. Usage:
``python benchmarks/bot_api_cost.py [--turns 20000]``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence

from arena import Battle, BattleSettings, Commands, RobotKind, RobotStatics
from arena.events import Event, RobotStatus
from bots import AdvancedRobot, BotController


class Idle(AdvancedRobot):
    """Sits still; its run() returns, so it only executes empty turns."""


class PlainController:
    """A controller with no greenlet and no bot code: the engine's own cost."""

    kind = RobotKind.ADVANCED

    def __init__(self, name: str) -> None:
        self.name = name
        self.failure = None

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        pass

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        pass

    def round_over(self, events: Sequence[Event]) -> None:
        pass


def seconds_per_turn(controllers: list, turns: int) -> float:
    settings = BattleSettings(num_rounds=1, inactivity_time=10**9, max_turns_per_round=turns)
    battle = Battle(settings, controllers, seed=1, positions=[(100, 100, 0), (700, 500, 0)])
    start = time.process_time()
    battle.run()
    return (time.process_time() - start) / battle.time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--turns", type=int, default=20000)
    args = parser.parse_args()
    plain = min(seconds_per_turn([PlainController("a"), PlainController("b")], args.turns) for _ in range(5))
    green = min(seconds_per_turn([BotController(Idle), BotController(Idle)], args.turns) for _ in range(5))
    print(f"engine with plain controllers: {plain * 1e6:.1f} us/turn (2 robots)")
    print(f"engine with greenlet bots:     {green * 1e6:.1f} us/turn (2 robots)")
    print(f"bot API cost: {(green - plain) * 1e6 / 2:.1f} us per bot per turn")


if __name__ == "__main__":
    main()
