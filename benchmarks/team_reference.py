"""Record the real Robocode 1.9.3.9's results of sampleteam.MyFirstTeam against samples, beside tankarena's.

`python benchmarks/team_reference.py --rounds 100` writes tests/fixtures/win_shares/teams.json (the real engine's
rows, which the tests compare tankarena's team against) and prints both engines' 1sts and score shares.
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from robocode_ref import battle_file_text, parse_results, run_robocode

from arena import BattleSettings
from bots import create_battle

FIXTURE = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "win_shares" / "teams.json"
OPPONENTS = ("Walls", "SpinBot", "Crazy")
TEAM = "sampleteam.MyFirstTeam (1)"


def robocode_rows(opponent: str, rounds: int, seed: int | None) -> dict[str, float]:
    """The real engine's 1sts and scores of the team and of `opponent`."""
    with tempfile.TemporaryDirectory(prefix="team_ref_") as tmp:
        battle = Path(tmp) / "team.battle"
        battle.write_text(battle_file_text(["sampleteam.MyFirstTeam", f"sample.{opponent}"], rounds))
        results = Path(tmp) / "results.txt"
        run_robocode(battle, results, seed=seed)
        rows = {r["name"]: r for r in parse_results(results.read_text())}
    team, other = rows[TEAM], rows[f"sample.{opponent}"]
    return {"rounds": rounds, "robocode_team_firsts": team["firsts"], "robocode_opponent_firsts": other["firsts"],
            "robocode_team_score": team["total_score"], "robocode_opponent_score": other["total_score"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=100)
    parser.add_argument("--seed", type=int, default=None, help="Robocode's RANDOMSEED (default: none)")
    parser.add_argument("--ours-seed", type=int, default=14)
    args = parser.parse_args()
    battles = {}
    for opponent in OPPONENTS:
        theirs = battles[opponent] = robocode_rows(opponent, args.rounds, args.seed)
        ours = {r.name: r for r in create_battle(["team:MyFirstTeam", opponent], BattleSettings(
            num_rounds=args.rounds, turn_time_limit=None), seed=args.ours_seed).run().robots}
        team, other = ours["MyFirstTeam (1)"], ours[opponent]
        their_share = theirs["robocode_team_score"] / (theirs["robocode_team_score"]
                                                       + theirs["robocode_opponent_score"])
        print(f"vs {opponent}: team 1sts {team.firsts / args.rounds:.0%} here, "
              f"{theirs['robocode_team_firsts'] / args.rounds:.0%} in Robocode; score share "
              f"{team.total_score / (team.total_score + other.total_score):.0%} here, "
              f"{their_share:.0%} in Robocode")
    FIXTURE.write_text(json.dumps({
        "source": f"real Robocode 1.9.3.9 (Debian), sampleteam.MyFirstTeam vs sample.<opponent>, {args.rounds} rounds, "
                  f"800x600, RANDOMSEED {args.seed}; regenerate by hand with benchmarks/team_reference.py",
        "rounds_here": 40, "battles": battles}, indent=1) + "\n")


if __name__ == "__main__":
    main()
