"""Tournament benchmark: rounds per second with 1 and 2 workers, and peak memory as a tournament grows.

    python benchmarks/tournament_bench.py                 # both parts (the memory part plays 14,000 rounds)
    python benchmarks/tournament_bench.py --part speed    # throughput only
    python benchmarks/tournament_bench.py --part memory --sizes 1000 3000 10000

Each measurement runs in a fresh process, so its peak resident set sizes (the tournament process's and its
largest worker's) and its workers' CPU time, from getrusage, belong to that tournament alone. On a shared
machine the speed-up is bounded by the cores the workers actually got, which the speed part prints too.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from tournaments import RunOptions, TournamentConfig, run_tournament

SPEED_BOTS = ("SpinBot", "Walls", "Crazy", "Tracker")
MEMORY_BOTS = ("SpinBot", "SittingDuck")


def _tournament(bots: tuple[str, ...], rounds: int, workers: int, out: Path, small: bool) -> float:
    """Run one tournament; returns its wall time in seconds."""
    field = {"width": 400, "height": 400} if small else {}
    config = TournamentConfig(bots, rounds=rounds, seed=1, turn_time_limit=None, **field)
    started = time.perf_counter()
    run_tournament(config, out, RunOptions(backend="process", workers=workers))
    return time.perf_counter() - started


def _measure(bots: tuple[str, ...], rounds: int, workers: int, small: bool) -> dict[str, float]:
    """One tournament in a fresh process: wall time, peak memory, and the CPU time its workers got."""
    with tempfile.TemporaryDirectory() as out:
        child = subprocess.run([sys.executable, __file__, "--child", ",".join(bots), str(rounds), str(workers),
                                str(int(small)), out], capture_output=True, text=True, check=True)
    return json.loads(child.stdout.strip().splitlines()[-1])


def speed(rounds: int) -> None:
    """Rounds per second of the same round-robin with 1 and 2 workers."""
    pairings = len(SPEED_BOTS) * (len(SPEED_BOTS) - 1) // 2
    total = pairings * rounds
    print(f"speed: round-robin of {', '.join(SPEED_BOTS)}, {rounds} rounds per pairing = {total} rounds, "
          f"800x600")
    rates = {}
    for workers in (1, 2):
        figures = _measure(SPEED_BOTS, rounds, workers, small=False)
        rates[workers] = total / figures["wall"]
        print(f"  {workers} worker(s): {figures['wall']:7.1f} s  {rates[workers]:6.2f} rounds/s  "
              f"workers' CPU {figures['worker_cpu']:6.1f} s = {figures['worker_cpu'] / figures['wall']:.2f} "
              f"cores busy")
    print(f"  speed-up with 2 workers: {rates[2] / rates[1]:.2f}x (bounded by the cores the machine could give)")


def memory(sizes: list[int], workers: int) -> None:
    """Peak memory of tournaments of growing size, each in a fresh process."""
    print(f"memory: {' vs '.join(MEMORY_BOTS)}, 400x400, {workers} workers, matches of 10 rounds")
    print(f"  {'rounds':>7} {'wall s':>8} {'rounds/s':>9} {'parent MB':>10} {'worker MB':>10} "
          f"{'jsonl KB':>9}")
    for size in sizes:
        figures = _measure(MEMORY_BOTS, size, workers, small=True)
        print(f"  {size:>7} {figures['wall']:>8.1f} {size / figures['wall']:>9.1f} "
              f"{figures['parent_mb']:>10.1f} {figures['worker_mb']:>10.1f} {figures['jsonl_kb']:>9.0f}")


def _child(bots: str, rounds: int, workers: int, small: bool, out: str) -> None:
    """One measurement (run by :func:`_measure` in a fresh process); prints its figures as JSON."""
    directory = Path(out) / "t"
    wall = _tournament(tuple(bots.split(",")), rounds, workers, directory, small)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(json.dumps({
        "wall": wall,
        "parent_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "worker_mb": children.ru_maxrss / 1024,
        "worker_cpu": children.ru_utime + children.ru_stime,
        "jsonl_kb": (directory / "matches.jsonl").stat().st_size / 1024,
    }))


def main() -> None:
    """Parse the arguments and run the chosen parts."""
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--part", choices=("speed", "memory", "all"), default="all")
    parser.add_argument("--speed-rounds", type=int, default=10, help="rounds per pairing of the speed part")
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 3000, 10000],
                        help="tournament sizes in rounds for the memory part")
    parser.add_argument("--workers", type=int, default=2, help="workers of the memory part")
    parser.add_argument("--child", nargs=5, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        bots, rounds, workers, small, out = args.child
        _child(bots, int(rounds), int(workers), small == "1", out)
        return
    if args.part in ("speed", "all"):
        speed(args.speed_rounds)
    if args.part in ("memory", "all"):
        memory(args.sizes, args.workers)


if __name__ == "__main__":
    main()
