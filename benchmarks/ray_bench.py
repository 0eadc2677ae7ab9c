"""Ray against the process backend: rounds per second of one tournament on this machine, same workers.

    python benchmarks/ray_bench.py                        # 4 bots round-robin, 40 rounds per pairing, 2 workers
    python benchmarks/ray_bench.py --rounds 100 --workers 4
    python benchmarks/ray_bench.py --ray-address auto     # an existing cluster instead of a local Ray

Needs the ``ray`` extra. A local Ray's start (printed apart) is not in its rate; both runs must give the same
summary, which the script checks. On a shared machine compare the ratio, not the absolute rates.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from tournaments import RunOptions, TournamentConfig, run_tournament

BOTS = ("SpinBot", "Walls", "Crazy", "Tracker")


def _rate(config: TournamentConfig, options: RunOptions, out: Path) -> tuple[float, dict]:
    """Rounds per second of one tournament, and its summary without the timing."""
    started = time.perf_counter()
    summary = run_tournament(config, out, options).to_dict()
    seconds = time.perf_counter() - started
    return summary["rounds"]["played"] / seconds, {k: v for k, v in summary.items() if k != "timing"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=40, help="rounds per pairing")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--ray-address", default=None)
    args = parser.parse_args()
    import ray

    config = TournamentConfig(BOTS, rounds=args.rounds, rounds_per_match=10, seed=1, turn_time_limit=None)
    started = time.perf_counter()
    ray.init(address=args.ray_address, num_cpus=None if args.ray_address else args.workers,
             include_dashboard=False, log_to_driver=False, configure_logging=False)
    print(f"ray start: {time.perf_counter() - started:.1f} s "
          f"({int(ray.cluster_resources().get('CPU', 0))} CPUs)")
    with tempfile.TemporaryDirectory() as scratch:
        ray_rate, on_ray = _rate(config, RunOptions(backend="ray", workers=args.workers), Path(scratch) / "ray")
        ray.shutdown()
        process_rate, on_processes = _rate(config, RunOptions(backend="process", workers=args.workers),
                                           Path(scratch) / "process")
    rounds = on_ray["rounds"]["played"]
    print(f"{len(BOTS)} bots, {rounds} rounds, {args.workers} workers")
    print(f"process backend: {process_rate:7.1f} rounds/s")
    print(f"ray backend:     {ray_rate:7.1f} rounds/s  ({ray_rate / process_rate:.2f}x the process backend)")
    print("same summary: " + ("yes" if json.dumps(on_ray, sort_keys=True) == json.dumps(on_processes,
                                                                                          sort_keys=True) else "NO"))


if __name__ == "__main__":
    main()
