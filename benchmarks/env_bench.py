"""Steps per second of the PettingZoo environments next to the raw engine's turns per second, in one run.

The engine plays SittingDuck against the opponent; the environment plays a learner that holds the zero action
(it sits still, like SittingDuck) against the same opponent, so both simulate the same battle and the ratio of
the time per step to the time per turn is what the environment costs on top. Each figure is the best of
several interleaved repeats (the machine is shared). Random actions and the discrete macro actions are shown
too.

    python benchmarks/env_bench.py [--opponent SpinBot] [--turns 3000] [--repeats 5]
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np

from arena import BattleSettings
from bots import create_battle
from envs import env as aec_env
from envs import parallel_env

SETTINGS = BattleSettings(num_rounds=1000, turn_time_limit=None)


def engine_seconds_per_turn(opponent: str, turns: int) -> float:
    """Seconds per turn of ``Battle.step`` for SittingDuck against ``opponent``, while both are alive.

    The turns after a death (Robocode's victory lap) are played but not timed: an env episode ends at a death.
    """
    battle = create_battle(["SittingDuck", opponent], SETTINGS, seed=1)
    played = 0
    elapsed = 0.0
    while played < turns:
        battle.start_round()
        while not battle.round_over:
            fighting = played < turns and all(robot.alive for robot in battle.snapshot().robots)
            started = time.perf_counter()
            battle.step()
            if fighting:
                elapsed += time.perf_counter() - started
                played += 1
    return elapsed / played


def parallel_seconds_per_step(opponent: str, turns: int, action_mode: str, policy: str) -> float:
    """Seconds per step of the parallel env (one turn per step) against ``opponent``."""
    env = parallel_env(opponents=[opponent], action_mode=action_mode, settings=SETTINGS, max_cycles=None)
    space = env.action_space("agent_0")
    space.seed(1)
    zero = 0 if action_mode == "discrete" else np.zeros(space.shape, dtype=np.float32)
    env.reset(seed=1)
    played = 0
    elapsed = 0.0
    while played < turns:
        if not env.agents:
            env.reset()
        actions = {"agent_0": space.sample() if policy == "random" else zero}
        started = time.perf_counter()
        env.step(actions)
        elapsed += time.perf_counter() - started
        played += 1
    return elapsed / played


def aec_seconds_per_step(opponent: str, turns: int) -> float:
    """Seconds per cycle (``last()`` and ``step()``) of the wrapped AEC env holding the zero action."""
    env = aec_env(opponents=[opponent], settings=SETTINGS, max_cycles=None)
    zero = np.zeros(env.action_space("agent_0").shape, dtype=np.float32)
    env.reset(seed=1)
    played = 0
    elapsed = 0.0
    while played < turns:
        if not env.agents:
            env.reset()
        started = time.perf_counter()
        _, _, terminated, truncated, _ = env.last()
        env.step(None if terminated or truncated else zero)
        elapsed += time.perf_counter() - started
        played += not (terminated or truncated)
    return elapsed / played


def best(repeats: int, measure: Callable[[], float]) -> float:
    """The smallest of ``repeats`` measurements."""
    return min(measure() for _ in range(repeats))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--opponent", default="SpinBot")
    parser.add_argument("--turns", type=int, default=3000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    opponent, turns = args.opponent, args.turns
    rows: dict[str, float] = dict.fromkeys(
        ("engine", "parallel, zero action", "parallel, random continuous", "parallel, discrete macro",
         "AEC (wrapped), zero action"), float("inf"))
    for _ in range(args.repeats):
        rows["engine"] = min(rows["engine"], engine_seconds_per_turn(opponent, turns))
        rows["parallel, zero action"] = min(rows["parallel, zero action"],
                                            parallel_seconds_per_step(opponent, turns, "continuous", "zero"))
        rows["parallel, random continuous"] = min(
            rows["parallel, random continuous"], parallel_seconds_per_step(opponent, turns, "continuous",
            "random"))
        rows["parallel, discrete macro"] = min(rows["parallel, discrete macro"],
                                               parallel_seconds_per_step(opponent, turns, "discrete", "zero"))
        rows["AEC (wrapped), zero action"] = min(rows["AEC (wrapped), zero action"],
                                                 aec_seconds_per_step(opponent, turns))
    engine = rows["engine"]
    print(f"opponent {opponent}, {turns} turns per measurement, best of {args.repeats}")
    print(f"{'':32} {'per second':>11} {'us each':>9} {'x engine':>9}")
    for name, seconds in rows.items():
        unit = "turns/s" if name == "engine" else "steps/s"
        print(f"{name:32} {1 / seconds:8.0f} {unit[:-2]:<2} {seconds * 1e6:9.1f} {seconds / engine:9.2f}")
    ratio = rows["parallel, zero action"] / engine
    verdict = "meets" if ratio < 1.5 else "misses"
    print(f"overhead ratio (parallel env, same battle): {ratio:.2f}x the engine's time per turn "
          f"({verdict} the 1.5x target)")


if __name__ == "__main__":
    main()
