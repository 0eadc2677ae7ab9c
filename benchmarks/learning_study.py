"""The whole LUT vs NN study, end to end and timed: ``tankarena study`` with its progress bar, then the figures.

    python benchmarks/learning_study.py [--out DIR] [any tankarena study option...]

Runs ``tankarena study`` (by default at the seed study's scale: 5 training seeds, LUT 100,000 rounds and NN
150,000 rounds each, on every core) and prints its wall time and CPU time, the load average, and per job the
rounds played per second, from which the time of other scales follows. The target: under 30 minutes on a
2-core machine.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("study"))
    options, rest = parser.parse_known_args()
    tankarena = shutil.which("tankarena") or str(Path(sys.executable).with_name("tankarena"))
    args = [tankarena, "study", "--out", str(options.out), *rest]
    load = os.getloadavg()[0]
    print("$ " + " ".join(["tankarena", *args[1:]]), flush=True)
    started = time.perf_counter()
    code = subprocess.run(args).returncode
    wall = time.perf_counter() - started
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = usage.ru_utime + usage.ru_stime
    print(f"\nwhole study: {wall / 60:.1f} min wall, {cpu / 60:.1f} min CPU on {os.cpu_count()} cores "
          f"(load average {load:.1f} at the start, {os.getloadavg()[0]:.1f} at the end); target: under 30 min")
    results = options.out / "results"
    config = json.loads((options.out / "study.json").read_text()) if (options.out / "study.json").is_file() else {}
    for path in sorted(results.glob("*.json")) if results.is_dir() else []:
        data = json.loads(path.read_text())
        if "seconds" in data:
            kind = "lut" if path.stem.startswith("lut") else "nn"
            rounds = config.get("seed_reward_rounds" if "seed-rewards" in path.stem else f"{kind}_rounds", 0)
            rate = f", {rounds / data['seconds']:.0f} rounds/s" if data["seconds"] > 0 and rounds else ""
            print(f"  {path.stem}: {data['seconds'] / 60:.1f} min in its worker{rate}")
    sys.exit(code)


if __name__ == "__main__":
    main()
