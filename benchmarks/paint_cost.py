"""What painting costs: turns per second of a battle with painting off and on, and of a bot that paints.

Painting is off by default (as in Robocode); off, a bot pays nothing per turn for it, and with it on a bot without
``on_paint`` pays one flag test. CPU time, best of five. Usage: ``python benchmarks/paint_cost.py [--rounds 20]``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence

from arena import BattleSettings
from bots import create_battle


def turns_per_second(bots: Sequence[str], rounds: int, painting: bool, repeats: int = 5) -> float:
    """Best-of-``repeats`` turns per CPU second of a seeded battle."""
    best = 0.0
    for _ in range(repeats):
        battle = create_battle(list(bots), BattleSettings(num_rounds=rounds, turn_time_limit=None), seed=1)
        battle.set_painting(painting)
        start = time.process_time()
        results = battle.run()
        best = max(best, results.total_turns / (time.process_time() - start))
    return best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20)
    args = parser.parse_args()
    for bots in (("SpinBot", "Walls"), ("BorderGuard", "SpinBot", "Walls")):
        off = turns_per_second(bots, args.rounds, False)
        on = turns_per_second(bots, args.rounds, True)
        print(f"{' vs '.join(bots):28s} painting off {off:9.0f} turns/s   on {on:9.0f} turns/s   on/off {on / off:.3f}")


if __name__ == "__main__":
    main()
