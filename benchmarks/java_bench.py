"""Java sample robots in tankarena: win shares against SpinBot beside the real Robocode's, and turns per second.

For each sample, ``java:sample.SpinBot`` against ``java:sample.<Bot>`` (both compiled Robocode robots, run
unchanged through ``bots.java``) is played in tankarena; its share of 1sts is printed beside the real engine's
from ``benchmarks/robocode_reference.json`` (the same pairings, 100 rounds) and beside tankarena's own Python ports.
Then the speed: turns per second of the same Java battle in tankarena and in the real Robocode (with the
``robocode`` package installed), timed in this run: Robocode's time includes its JVM start (about 1.5 s);
tankarena's JVM is already running by then.

Usage: ``python benchmarks/java_bench.py [--rounds 100] [--seed 1] [--bots Walls,Crazy] [--speed-rounds 20]``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fidelity import REFERENCE, SAMPLES  # noqa: E402
from robocode_ref import is_robocode_installed, run_battle  # noqa: E402


def firsts_share(bots: list[str], rounds: int, seed: int) -> tuple[float, int, float]:
    """The second bot's share of 1sts, the total turns, and the wall seconds of the battle in tankarena."""
    from arena import BattleSettings
    from bots import create_battle

    started = time.perf_counter()
    battle = create_battle(bots, BattleSettings(num_rounds=rounds), seed=seed)
    names = battle.names
    results = battle.run()
    seconds = time.perf_counter() - started
    firsts = {r.name: r.firsts for r in results.robots}
    return firsts[names[1]] / (sum(firsts.values()) or 1), results.total_turns, seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--bots", default=",".join(SAMPLES), help="comma-separated samples to play SpinBot")
    parser.add_argument("--speed-rounds", type=int, default=20, help="rounds of the timed Walls-SpinBot battle")
    args = parser.parse_args()
    from bots.java import unavailable_reason

    reason = unavailable_reason()
    if reason is not None:
        sys.exit(f"Java robots cannot play here: {reason}")
    reference = json.loads(REFERENCE.read_text())["bots"] if REFERENCE.is_file() else {}
    print(f"share of 1sts against SpinBot, {args.rounds} rounds, seed {args.seed}")
    print(f"{'sample':<14}{'Java in tankarena':>18}{'Python port':>13}{'real Robocode':>15}")
    for bot in [b.strip() for b in args.bots.split(",") if b.strip()]:
        java_share, _, _ = firsts_share(["java:sample.SpinBot", f"java:sample.{bot}"], args.rounds, args.seed)
        python_share, _, _ = firsts_share(["SpinBot", bot], args.rounds, args.seed)
        entry = reference.get(bot)
        real = "-" if entry is None else f"{entry['firsts_share']:.2f}"
        print(f"{bot:<14}{java_share:>18.2f}{python_share:>13.2f}{real:>15}")

    pair = ["java:sample.SpinBot", "java:sample.Walls"]
    _, turns, seconds = firsts_share(pair, args.speed_rounds, args.seed)
    print(f"\nspeed, sample.SpinBot vs sample.Walls, {args.speed_rounds} rounds (wall time)")
    print(f"tankarena, Java robots:  {turns / seconds:8.0f} turns/s ({turns} turns in {seconds:.2f} s)")
    _, py_turns, py_seconds = firsts_share(["SpinBot", "Walls"], args.speed_rounds, args.seed)
    print(f"tankarena, Python ports: {py_turns / py_seconds:8.0f} turns/s")
    if not is_robocode_installed():
        print("real Robocode: not installed (apt-get install robocode)")
        return
    run = run_battle(["sample.SpinBot", "sample.Walls"], args.speed_rounds, seed=args.seed)
    rate = run.turns_per_second
    if rate is None:
        print("real Robocode: the turns could not be counted")
        return
    print(f"real Robocode:           {rate:8.0f} turns/s ({run.total_turns} turns in {run.wall_seconds:.2f} s)")
    print(f"tankarena (Java robots) / Robocode: {turns / seconds / rate:.2f}x")


if __name__ == "__main__":
    main()
