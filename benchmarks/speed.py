"""Turns per second: SpinBot vs Walls, 100 rounds, in tankarena and (when installed) in the real Robocode.

Both engines are timed from outside as whole commands in the same run (interpreter or JVM start included), and
tankarena also in-process; wall time and CPU time (Robocode runs the engine and each robot on threads of their own,
tankarena everything on one core) are both reported.
Usage: ``python benchmarks/speed.py [--rounds 100] [--seed 1] [--repeats 2]``. It prints which modules ran compiled
(setup.py's Cython build); ``TANKARENA_PURE_PYTHON=1 python benchmarks/speed.py`` measures the pure-Python engine.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from robocode_ref import is_robocode_installed, run_battle  # noqa: E402


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def tankarena_cli(rounds: int, seed: int) -> tuple[float, float, int]:
    """Wall and CPU seconds and total turns of ``tankarena battle SpinBot Walls`` as a subprocess."""
    start, cpu = time.perf_counter(), _children_cpu()
    out = subprocess.run([sys.executable, "-m", "tankarena", "battle", "SpinBot", "Walls", "--rounds", str(rounds),
                          "--seed", str(seed), "--json"], capture_output=True, text=True, check=True).stdout
    return time.perf_counter() - start, _children_cpu() - cpu, json.loads(out)["total_turns"]


def tankarena_in_process(rounds: int, seed: int) -> tuple[float, float, int]:
    """Wall and CPU seconds and total turns of the same battle run in this process."""
    from arena import BattleSettings
    from bots import create_battle

    battle = create_battle(["SpinBot", "Walls"], BattleSettings(num_rounds=rounds), seed=seed)
    start, cpu = time.perf_counter(), time.process_time()
    results = battle.run()
    return time.perf_counter() - start, time.process_time() - cpu, results.total_turns


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    rows = []
    for repeat in range(args.repeats):
        seconds, cpu, turns = tankarena_cli(args.rounds, args.seed + repeat)
        rows.append(("tankarena (CLI, start included)", turns, seconds, cpu))
        seconds, cpu, turns = tankarena_in_process(args.rounds, args.seed + repeat)
        rows.append(("tankarena (in process)", turns, seconds, cpu))
        if is_robocode_installed():
            run = run_battle(["sample.SpinBot", "sample.Walls"], args.rounds, seed=args.seed + repeat)
            rows.append(("Robocode 1.9.3.9 (JVM start included)", run.total_turns or 0, run.wall_seconds,
                         run.cpu_seconds))
    from arena import compiled_modules

    build = ", ".join(compiled_modules()) or "none (pure Python: TANKARENA_PURE_PYTHON set, or no compiler)"
    print(f"SpinBot vs Walls, {args.rounds} rounds, {args.repeats} repeats; compiled modules: {build}")
    print(f"{'engine':<40}{'turns':>9}{'wall s':>8}{'turns/s':>9}{'CPU s':>8}{'turns/CPU s':>12}")
    for name, turns, seconds, cpu in rows:
        print(f"{name:<40}{turns:>9}{seconds:>8.2f}{turns / seconds:>9.0f}{cpu:>8.2f}{turns / cpu:>12.0f}")

    def rate(prefix: str, column: int) -> float:
        picked = [row for row in rows if row[0].startswith(prefix)]
        return sum(row[1] for row in picked) / sum(row[column] for row in picked)

    if is_robocode_installed():
        for label, column in (("wall time", 2), ("CPU time", 3)):
            robocode = rate("Robocode", column)
            print(f"ratio by {label}: tankarena CLI / Robocode {rate('tankarena (CLI', column) / robocode:.2f}x, "
                  f"in process / Robocode {rate('tankarena (in', column) / robocode:.2f}x")
    else:
        print("Robocode is not installed (apt-get install robocode): no ratio")


if __name__ == "__main__":
    main()
