"""The whole LUT vs NN study with the default settings, timed phase by phase.

    python benchmarks/learning_study.py [OUT_DIR] [--seed S] [--opponent NAME]

Runs ``tankarena train lut``, ``tankarena train nn`` and ``tankarena compare`` (each with its default settings)
and prints, per phase, the wall time, the CPU time of the process (on a shared machine the difference is time
spent waiting for a core) and the rounds per second. The report lands in ``OUT_DIR/report``.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path


def _run(label: str, args: list[str]) -> tuple[float, float]:
    """Run one ``tankarena`` command; its wall and CPU seconds."""
    tankarena = shutil.which("tankarena") or str(Path(sys.executable).with_name("tankarena"))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    print(f"$ tankarena {' '.join(args)}", flush=True)
    subprocess.run([tankarena, *args], check=True)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    print(f"  {label}: {wall:.0f} s wall, {cpu:.0f} s CPU", flush=True)
    return wall, cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=Path, default=Path("study"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--opponent", default="SmoothSpinBot")
    options = parser.parse_args()
    out: Path = options.out
    out.mkdir(parents=True, exist_ok=True)
    seed, opponent = str(options.seed), options.opponent
    table, model = out / "table.npz", out / "model.pt"
    phases = [
        ("train lut", ["train", "lut", "--opponent", opponent, "--seed", seed, "--out", str(table)]),
        ("train nn (cross-validation + refinement)",
         ["train", "nn", "--from-lut", str(table), "--opponent", opponent, "--seed", seed, "--out", str(model)]),
        ("compare (1000 greedy rounds per bot, 4 bots)",
         ["compare", f"lut:{table}", f"nn:{model}", f"nn:{model.with_suffix('.pretrained.pt')}",
          "--opponent", opponent, "--rounds", "1000", "--seed", str(options.seed + 1000),
          "--report", str(out / "report")]),
    ]
    load = os.getloadavg()[0]
    totals = [_run(label, args) for label, args in phases]
    wall = sum(t[0] for t in totals)
    cpu = sum(t[1] for t in totals)
    print(f"whole study: {wall / 60:.1f} min wall, {cpu / 60:.1f} min CPU "
          f"(load average {load:.1f} at the start, {os.getloadavg()[0]:.1f} at the end, {os.cpu_count()} cores)")


if __name__ == "__main__":
    main()
