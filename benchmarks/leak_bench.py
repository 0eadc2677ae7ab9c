"""Resident memory while an environment is reset over and over, and while battles are dropped mid-round.

Every ``reset(seed=...)`` of the Gymnasium environment starts a new battle and drops the one before, mid-round;
so does a training loop that gives up on a battle. Each dropped battle must free its bots (controllers, robots,
greenlets). The script prints the resident set size at intervals, the live greenlets at the end, the growth per
reset after a warm-up tenth, and whether memory stayed flat (under 1 KB per reset; a leaked bot costs about 13 KB).

    python benchmarks/leak_bench.py [--resets 100000] [--battles 10000] [--opponent SpinBot]
"""

from __future__ import annotations

import argparse
import gc
import os
import resource
import time
from collections.abc import Callable

import greenlet
import gymnasium

import envs  # noqa: F401 - registers tankarena/Duel-v0
from arena import BattleSettings
from bots import create_battle

FLAT_BYTES_PER_REPEAT = 1024
"""Growth per reset (or dropped battle) below which memory counts as flat."""


def resident_bytes() -> int:
    """The process's resident set size now (``/proc/self/statm``; the peak from ``getrusage`` elsewhere)."""
    try:
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except OSError:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def live_greenlets() -> int:
    """Greenlet objects the garbage collector can see, after a collection."""
    gc.collect()
    return sum(1 for o in gc.get_objects() if isinstance(o, greenlet.greenlet))


def measure(label: str, repeats: int, once: Callable[[int], None]) -> bool:
    """Run ``once(i)`` ``repeats`` times, printing memory at each tenth; whether it stayed flat after the first."""
    print(f"{label}: {repeats:,} times")
    print(f"  {'done':>9}  {'RSS MB':>8}  {'seconds':>8}")
    start = time.perf_counter()
    marks: list[tuple[int, int]] = []
    interval = max(1, repeats // 10)
    for i in range(repeats):
        once(i)
        if (i + 1) % interval == 0 or i + 1 == repeats:
            rss = resident_bytes()
            marks.append((i + 1, rss))
            print(f"  {i + 1:>9,}  {rss / 2**20:>8.1f}  {time.perf_counter() - start:>8.1f}")
    (first_done, first_rss), (last_done, last_rss) = marks[0], marks[-1]
    per_repeat = (last_rss - first_rss) / max(1, last_done - first_done)
    flat = per_repeat < FLAT_BYTES_PER_REPEAT
    print(f"  live greenlets at the end: {live_greenlets()}")
    print(f"  growth after the first tenth: {(last_rss - first_rss) / 2**20:+.1f} MB, {per_repeat:+,.0f} bytes "
          f"per repeat: {'flat' if flat else 'GROWING'}")
    return flat


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resets", type=int, default=100_000, help="Gymnasium resets with a new seed")
    parser.add_argument("--battles", type=int, default=10_000, help="battles dropped after a few turns")
    parser.add_argument("--opponent", default="SpinBot", help="the bot in every battle")
    args = parser.parse_args()

    env = gymnasium.make("tankarena/Duel-v0", opponent=args.opponent)
    action = env.action_space.sample()

    def reset(i: int) -> None:
        env.reset(seed=i)
        env.step(action)

    settings = BattleSettings(num_rounds=2, turn_time_limit=None)

    def drop(i: int) -> None:
        battle = create_battle([args.opponent, "Walls"], settings, seed=i)
        battle.start_round()
        for _ in range(3):
            battle.step()

    flat = measure(f"env.reset(seed=i) then one step, against {args.opponent}", args.resets, reset)
    env.close()
    flat = measure(f"a battle of {args.opponent} and Walls dropped after 3 turns", args.battles, drop) and flat
    print("memory stayed flat" if flat else "memory grew")


if __name__ == "__main__":
    main()
