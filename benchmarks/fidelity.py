"""Share of 1sts of each sample bot against SpinBot, in tankarena and in the real Robocode, side by side.

Robocode's figures come from ``benchmarks/robocode_reference.json`` (made by ``robocode_ref.py``; same battles,
``-DRANDOMSEED=1``) or, with ``--live``, from running Robocode now. Usage:
``python benchmarks/fidelity.py [--rounds 100] [--seed 1] [--live]``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from robocode_ref import is_robocode_installed, run_battle, shares  # noqa: E402

SAMPLES = ("Walls", "Tracker", "TrackFire", "Crazy", "Fire", "RamFire", "Corners", "SittingDuck", "MyFirstRobot",
           "VelociRobot", "Target")
REFERENCE = Path(__file__).resolve().parent / "robocode_reference.json"


def tankarena_share(bot: str, rounds: int, seed: int) -> tuple[float, float]:
    """(SpinBot's share of 1sts, the opponent's) over ``rounds`` rounds in tankarena, as Robocode's shares."""
    from arena import BattleSettings
    from bots import create_battle

    results = create_battle(["SpinBot", bot], BattleSettings(num_rounds=rounds), seed=seed).run()
    firsts = {r.name: r.firsts for r in results.robots}
    total = sum(firsts.values()) or 1
    return firsts["SpinBot"] / total, firsts[bot] / total


def robocode_share(bot: str, rounds: int, seed: int, live: bool, reference: dict) -> float | None:
    """The opponent's share of 1sts in Robocode, from the reference file or a live run."""
    if live and is_robocode_installed():
        run = run_battle(["sample.SpinBot", f"sample.{bot}"], rounds, seed=seed, count_turns=False)
        return shares(run.results, f"sample.{bot}")[0]
    entry = reference.get(bot) or reference.get(f"sample.{bot}")
    return None if entry is None else float(entry["firsts_share"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--live", action="store_true", help="run Robocode now instead of reading the reference")
    args = parser.parse_args()
    reference = json.loads(REFERENCE.read_text()) if REFERENCE.is_file() else {}
    reference = reference.get("bots", reference)
    print(f"Share of 1sts against SpinBot, {args.rounds} rounds")
    print(f"{'bot':<14}{'tankarena':>10}{'Robocode':>10}{'gap':>8}")
    gaps = []
    for bot in SAMPLES:
        ours = tankarena_share(bot, args.rounds, args.seed)[1]
        theirs = robocode_share(bot, args.rounds, args.seed, args.live, reference)
        gap = None if theirs is None else ours - theirs
        if gap is not None:
            gaps.append((abs(gap), bot))
        print(f"{bot:<14}{ours:>10.0%}{'' if theirs is None else format(theirs, '.0%'):>10}"
              f"{'' if gap is None else format(gap, '+.0%'):>8}", flush=True)
    if gaps:
        largest, bot = max(gaps)
        print(f"largest gap: {largest:.0%} ({bot})")


if __name__ == "__main__":
    main()
