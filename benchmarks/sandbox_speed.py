"""Turns per second of sandboxed bots: SpinBot vs Walls in process, with one or both bots sandboxed, and (when
installed) in the real Robocode 1.9.3.9, all in the same run.

The sandboxed bots are the sample files themselves (``bots/samples/spin_bot.py``, ``walls.py``), so each plays
exactly as its in-process twin. A sandboxed run's time includes starting the bots' processes; Robocode's includes
starting the JVM, as in ``benchmarks/speed.py``.
Usage: ``python benchmarks/sandbox_speed.py [--rounds 100] [--seed 1] [--repeats 2]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from robocode_ref import is_robocode_installed, run_battle  # noqa: E402

SAMPLES = Path(__file__).resolve().parent.parent / "bots" / "samples"


def tankarena(bots: list[str], rounds: int, seed: int) -> tuple[int, float]:
    """Total turns and wall seconds of one battle, the sandboxes' start-up included."""
    from arena import BattleSettings
    from bots import create_battle

    start = time.perf_counter()
    battle = create_battle(bots, BattleSettings(num_rounds=rounds), seed=seed, sandbox=True)
    results = battle.run()
    return results.total_turns, time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    from bots.sandbox import support

    spin, walls = str(SAMPLES / "spin_bot.py"), str(SAMPLES / "walls.py")
    setups = {"in process": ["SpinBot", "Walls"], "SpinBot sandboxed": [spin, "Walls"],
              "both sandboxed": [spin, walls]}
    totals: dict[str, list[float]] = {name: [0, 0.0] for name in [*setups, "Robocode 1.9.3.9"]}
    robocode = is_robocode_installed()
    for repeat in range(args.repeats):
        seed = args.seed + repeat
        for name, bots in setups.items():
            turns, seconds = tankarena(bots, args.rounds, seed)
            totals[name][0] += turns
            totals[name][1] += seconds
        if robocode:
            run = run_battle(["sample.SpinBot", "sample.Walls"], args.rounds, seed=seed)
            totals["Robocode 1.9.3.9"][0] += run.total_turns or 0
            totals["Robocode 1.9.3.9"][1] += run.wall_seconds
    layers = ", ".join(name for name, available in support().items() if available)
    print(f"SpinBot vs Walls, {args.rounds} rounds x {args.repeats}; sandbox layers available: {layers}")
    print(f"{'setup':<26}{'turns':>9}{'wall s':>9}{'turns/s':>10}")
    for name, (turns, seconds) in totals.items():
        if seconds:
            print(f"{name:<26}{int(turns):>9}{seconds:>9.2f}{turns / seconds:>10.0f}")
    if robocode:
        reference = totals["Robocode 1.9.3.9"][0] / totals["Robocode 1.9.3.9"][1]
        for name in ("SpinBot sandboxed", "both sandboxed"):
            rate = totals[name][0] / totals[name][1]
            print(f"ratio {name} / Robocode: {rate / reference:.2f}x")
    else:
        print("Robocode is not installed (apt-get install robocode): no ratio")


if __name__ == "__main__":
    main()
