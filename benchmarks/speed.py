"""Turns per second: SpinBot vs Walls, 100 rounds, in tankarena and (when installed) in the real Robocode.

Both engines are timed from outside as whole commands in the same run (interpreter or JVM start included), and
tankarena also in-process. Usage: ``python benchmarks/speed.py [--rounds 100] [--seed 1] [--repeats 2]``.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from robocode_ref import is_robocode_installed, run_battle  # noqa: E402


def tankarena_cli(rounds: int, seed: int) -> tuple[float, int]:
    """Wall seconds and total turns of ``tankarena battle SpinBot Walls`` as a subprocess."""
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-m", "tankarena", "battle", "SpinBot", "Walls", "--rounds", str(rounds),
                          "--seed", str(seed), "--json"], capture_output=True, text=True, check=True).stdout
    return time.perf_counter() - start, json.loads(out)["total_turns"]


def tankarena_in_process(rounds: int, seed: int) -> tuple[float, int]:
    """Seconds and total turns of the same battle run in this process."""
    from arena import BattleSettings
    from bots import create_battle

    battle = create_battle(["SpinBot", "Walls"], BattleSettings(num_rounds=rounds), seed=seed)
    start = time.perf_counter()
    results = battle.run()
    return time.perf_counter() - start, results.total_turns


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    rows = []
    for repeat in range(args.repeats):
        seconds, turns = tankarena_cli(args.rounds, args.seed + repeat)
        rows.append(("tankarena (CLI, start included)", turns, seconds))
        seconds, turns = tankarena_in_process(args.rounds, args.seed + repeat)
        rows.append(("tankarena (in process)", turns, seconds))
        if is_robocode_installed():
            run = run_battle(["sample.SpinBot", "sample.Walls"], args.rounds, seed=args.seed + repeat)
            rows.append(("Robocode 1.9.3.9 (JVM start included)", run.total_turns or 0, run.wall_seconds))
    print(f"SpinBot vs Walls, {args.rounds} rounds, {args.repeats} repeats")
    print(f"{'engine':<40}{'turns':>10}{'seconds':>10}{'turns/s':>10}")
    for name, turns, seconds in rows:
        print(f"{name:<40}{turns:>10}{seconds:>10.2f}{turns / seconds:>10.0f}")

    def rate(prefix: str) -> float:
        picked = [(t, s) for n, t, s in rows if n.startswith(prefix)]
        return sum(t for t, _ in picked) / sum(s for _, s in picked)

    if is_robocode_installed():
        robocode = rate("Robocode")
        print(f"ratio tankarena CLI / Robocode: {rate('tankarena (CLI') / robocode:.2f}x; "
              f"in process / Robocode: {rate('tankarena (in') / robocode:.2f}x")
    else:
        print("Robocode is not installed (apt-get install robocode): no ratio")


if __name__ == "__main__":
    main()
