"""Record the real Robocode 1.9.3.9's results of sampleteam.MyFirstTeam against samples, beside tankarena's.

`python benchmarks/team_reference.py --rounds 30 --batches 10 --java` plays each opponent in `--batches` battles
of `--rounds` rounds in each engine (Robocode cannot be seeded on this JVM, so its battles differ; tankarena's
are seeded `--ours-seed` + batch). A Robocode battle in which a robot skipped too many turns (a busy machine can
do that: Robocode gives a robot about 3 ms a turn here) is played again; `--cpu-constant-ms` plays in a working
folder of its own with another `robocode.cpu.constant`, but Robocode then also waits up to 300 times as long (10 s
at most) at each round's start for a robot thread that does not start, which makes long battles very slow (see
docs/robocode.md). It prints both engines' share of 1sts
(Wilson 95% interval over all rounds) and the team's share of the score (mean of the batches' shares, 95% t
interval), for the Python port (`team:MyFirstTeam`) and, with `--java`, the compiled sample team in tankarena's engine
(`team:java:sampleteam.MyFirstTeam` against `java:sample.<opponent>`). It writes
tests/fixtures/win_shares/teams.json: every batch's rows of both engines, which the tests compare tankarena's team
against.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import statistics
import tempfile
import time
from pathlib import Path

from robocode_ref import battle_file_text, parse_results, run_robocode

from arena import BattleSettings
from arena.scoring import SCORE_COLUMNS
from bots import create_battle

FIXTURE = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "win_shares" / "teams.json"
OPPONENTS = ("Walls", "SpinBot", "Crazy")
TEAM = "sampleteam.MyFirstTeam (1)"
_ROBOCODE_COLUMNS = {"survival": "survival", "last_survivor_bonus": "survival_bonus",
                     "bullet_damage": "bullet_damage", "bullet_kill_bonus": "bullet_bonus",
                     "ram_damage": "ram_damage", "ram_kill_bonus": "ram_bonus"}
_T_975 = {1: 12.71, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
          11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 19: 2.093, 24: 2.064, 29: 2.045}
"""Student's t, 97.5% quantile, by degrees of freedom."""


def _row(firsts: int, score: float, columns: dict[str, float]) -> dict[str, float]:
    return {"firsts": firsts, "score": round(score, 2), **{c: round(v, 2) for c, v in columns.items()}}


def patient_robocode_home(folder: Path, cpu_constant_ms: float) -> Path:
    """A Robocode working folder (a copy of the usual one, if there is one) giving robots ``cpu_constant_ms`` per
    turn."""
    usual = Path.home() / ".local" / "share" / "robocode" / "1.9.3.9"
    home = folder / "robocode"
    if usual.is_dir():
        shutil.copytree(usual, home)
        (home / "robots" / "robot.database").unlink(missing_ok=True)  # it holds the usual folder's paths
    properties = home / "config" / "robocode.properties"
    properties.parent.mkdir(parents=True, exist_ok=True)
    text = properties.read_text() if properties.is_file() else ""
    text = re.sub(r"^robocode\.cpu\.constant=.*\n?", "", text, flags=re.MULTILINE)
    properties.write_text(f"{text}robocode.cpu.constant={int(cpu_constant_ms * 1e6)}\n")
    return home


def robocode_batch(opponent: str, rounds: int, home: Path | None) -> dict[str, dict[str, float]]:
    """One battle in the real engine: the team's and the opponent's 1sts, score and score columns (played again
    while a robot skips turns in it)."""
    with tempfile.TemporaryDirectory(prefix="team_ref_") as tmp:
        battle = Path(tmp) / "team.battle"
        battle.write_text(battle_file_text(["sampleteam.MyFirstTeam", f"sample.{opponent}"], rounds))
        results = Path(tmp) / "results.txt"
        for _ in range(5):
            run = run_robocode(battle, results, seed=None, robocode_home=home)
            if not run.warnings:
                break
            print(f"  Robocode vs {opponent}: {run.warnings[0]}; played again")
        else:
            raise RuntimeError(f"Robocode's robots skipped turns in five battles against {opponent}")
        rows = {r["name"]: r for r in parse_results(results.read_text())}
    return {side: _row(row["firsts"], row["total_score"], {c: row[k] for c, k in _ROBOCODE_COLUMNS.items()})
            for side, row in (("team", rows[TEAM]), ("opponent", rows[f"sample.{opponent}"]))}


def tankarena_batch(team: str, opponent: str, rounds: int, seed: int) -> dict[str, dict[str, float]]:
    """One battle in tankarena's engine, as :func:`robocode_batch`."""
    results = create_battle([team, opponent], BattleSettings(num_rounds=rounds, turn_time_limit=None),
                            seed=seed).run()
    team_row = next(r for r in results.robots if r.name in results.teams)
    other = next(r for r in results.robots if r.name not in results.teams)
    return {side: _row(row.firsts, row.total_score, {c: getattr(row, c) for c in SCORE_COLUMNS})
            for side, row in (("team", team_row), ("opponent", other))}


def score_shares(batches: list[dict[str, dict[str, float]]]) -> list[float]:
    """The team's share of each batch's score."""
    return [b["team"]["score"] / (b["team"]["score"] + b["opponent"]["score"]) for b in batches]


def mean_and_interval(values: list[float]) -> tuple[float, float]:
    """The mean and the half-width of its 95% t interval."""
    mean = statistics.fmean(values)
    if len(values) < 2:
        return mean, math.nan
    df = len(values) - 1
    t = _T_975.get(df, _T_975[max(k for k in _T_975 if k <= df)])
    return mean, t * statistics.stdev(values) / math.sqrt(len(values))


def wilson(successes: int, trials: int) -> tuple[float, float]:
    """Wilson's 95% interval of a share."""
    z = 1.959964
    p = successes / trials
    centre = (p + z * z / (2 * trials)) / (1 + z * z / trials)
    spread = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / (1 + z * z / trials)
    return max(0.0, centre - spread), min(1.0, centre + spread)


def describe(label: str, batches: list[dict[str, dict[str, float]]], rounds: int) -> str:
    firsts = sum(b["team"]["firsts"] for b in batches)
    total = rounds * len(batches)
    low, high = wilson(firsts, total)
    share, half = mean_and_interval(score_shares(batches))
    survival = sum(b["team"]["survival"] for b in batches) / total
    damage = sum(b["opponent"]["bullet_damage"] for b in batches) / total
    return (f"  {label:<22} 1sts {firsts / total:6.1%} [{low:.1%}, {high:.1%}]   score share {share:6.1%} "
            f"+- {half:.1%}   per round: team survival {survival:.0f}, opponent's bullet damage {damage:.0f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=30, help="rounds per battle (batch)")
    parser.add_argument("--batches", type=int, default=10, help="battles per engine and opponent")
    parser.add_argument("--ours-seed", type=int, default=100, help="tankarena's seed of the first batch")
    parser.add_argument("--java", action="store_true", help="also play the compiled sample team in tankarena")
    parser.add_argument("--opponents", nargs="*", default=list(OPPONENTS))
    parser.add_argument("--cpu-constant-ms", type=float, default=None,
                        help="Robocode's time per robot and turn (default: its own calibration)")
    parser.add_argument("--fixture", type=Path, default=FIXTURE, help="where to write the rows (JSON)")
    args = parser.parse_args()
    battles = {}
    workspace = tempfile.TemporaryDirectory(prefix="team_ref_home_")
    home = None if args.cpu_constant_ms is None else patient_robocode_home(Path(workspace.name),
                                                                            args.cpu_constant_ms)
    for opponent in args.opponents:
        started = time.perf_counter()
        entry = battles[opponent] = {
            "robocode": [robocode_batch(opponent, args.rounds, home) for _ in range(args.batches)],
            "tankarena": [tankarena_batch("team:MyFirstTeam", opponent, args.rounds, args.ours_seed + k)
                          for k in range(args.batches)],
        }
        if args.java:
            entry["tankarena_java"] = [tankarena_batch("team:java:sampleteam.MyFirstTeam", f"java:sample.{opponent}",
                                                       args.rounds, args.ours_seed + k) for k in range(args.batches)]
        print(f"vs {opponent} ({args.batches} x {args.rounds} rounds, {time.perf_counter() - started:.0f} s):")
        for key, label in (("robocode", "Robocode 1.9.3.9"), ("tankarena", "tankarena, Python port"),
                           ("tankarena_java", "tankarena, Java team")):
            if key in entry:
                print(describe(label, entry[key], args.rounds))
    workspace.cleanup()
    args.fixture.write_text(json.dumps({
        "source": f"sampleteam.MyFirstTeam vs sample.<opponent>, 800x600, {args.batches} battles of {args.rounds} "
                  "rounds per engine: the real Robocode 1.9.3.9 (Debian, unseeded; a battle where a robot "
                  "skipped too many turns played again), "
                  "tankarena seeded "
                  f"{args.ours_seed} + battle (the Python port, and the compiled team if 'tankarena_java'); "
                  "regenerate by hand with benchmarks/team_reference.py",
        "rounds": args.rounds, "ours_seed": args.ours_seed, "rounds_here": 40, "battles": battles}, indent=1) + "\n")


if __name__ == "__main__":
    main()
