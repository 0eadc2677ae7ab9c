"""Run the Java probe robots in the real Robocode 1.9.3.9 and record what happened (run by hand).

    python tests/conformance/record_probes.py [--cases scan,run] [--keep DIR]

The probes (tests/fixtures/robocode/probes/probe/*.java) throw from their handlers, from run(), while a
blocking call waits, from onDeath/onWin, from a Condition; each is compiled with javac against Robocode's
robocode.jar, put on the robot path of a private Robocode home and run with fixed starts and -DRANDOMSEED. From
the -recordXML trace the script keeps, per round, the probe's console lines (stack-trace lines dropped, the
``SYSTEM:`` lines and the probe's own prints kept), its count of handler exceptions, the turn its energy first
read 0 and the turn it died; and the results table. tests/fixtures/robocode/probes/outcomes.json is the result,
which tests/bots/test_handler_exceptions.py compares with the Python twins (tests/bots/probe_bots.py).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from arena.robocode_xml import read_robocode_xml  # noqa: E402
from benchmarks.robocode_ref import (  # noqa: E402
    Position,
    battle_file_text,
    is_robocode_installed,
    parse_results,
    run_robocode,
)

PROBE_DIR = ROOT / "tests" / "fixtures" / "robocode" / "probes"
OUTCOMES = PROBE_DIR / "outcomes.json"
SEED = 42
MAX_LINES = 60
"""Console lines kept per round (the counts are always complete)."""


@dataclass(frozen=True)
class Case:
    """One probe battle: the probe (first robot) against an opponent, fixed starts, some rounds."""

    name: str
    probe: str
    opponent: str
    rounds: int
    description: str
    positions: tuple[Position, Position] = (Position(100, 100, 0), Position(500, 400, 90))
    battles: int = 1
    """Battles played in a row, the probe's data files kept between them (its data directory starts empty)."""


CASES = (
    Case("scan", "ThrowInScan", "sample.SittingDuck", 3, "onScannedRobot fires, then throws, every time"),
    Case("run", "ThrowInRun", "sample.TrackFire", 2, "run() throws after 20 turns"),
    Case("blocked", "ThrowWhileBlocked", "sample.SittingDuck", 1,
         "handlers throw while run() waits in ahead()/back(), and after a blocking call inside a handler"),
    Case("deathwin", "ThrowInDeathWin", "sample.TrackFire", 4,
         "onDeath, onWin, onRoundEnded and onBattleEnded throw"),
    Case("error", "ErrorInScan", "sample.SittingDuck", 2, "a StackOverflowError (a java.lang.Error) in a handler"),
    Case("condition", "ThrowInCondition", "sample.SittingDuck", 2, "a custom event's Condition.test() throws"),
    Case("quota", "DataQuota", "sample.SittingDuck", 1,
         "writes its data files past the 200000-byte quota, in two battles in a row", battles=2),
)


def compile_probes(classes: Path) -> None:
    """javac the probe sources against Robocode's robot API jar."""
    jar = subprocess.run(["dpkg", "-L", "robocode"], capture_output=True, text=True, check=True).stdout
    api = next(line for line in jar.splitlines() if line.endswith("/robocode.jar"))
    sources = sorted(str(p) for p in (PROBE_DIR / "probe").glob("*.java"))
    subprocess.run(["javac", "-d", str(classes), "-cp", api, *sources], check=True)


def console_lines(text: str) -> list[str]:
    """A robot's console text without stack-trace lines and Robocode's round banners."""
    lines = []
    for line in text.splitlines():
        if not line or line[0].isspace() or line.startswith("=====") or line.startswith("Round "):
            continue
        lines.append(line)
    return lines


def record_case(case: Case, home: Path, work: Path) -> dict:
    """Run one case in Robocode and extract its outcome (the first battle's; ``later_battles`` the others')."""
    for data in home.rglob(f"{case.probe}.data"):
        shutil.rmtree(data)
    battles = [record_battle(case, home, work, f"{case.name}{i or ''}") for i in range(case.battles)]
    outcome = {
        "description": case.description,
        "probe": case.probe,
        "opponent": case.opponent,
        "positions": [[p.x, p.y, p.heading] for p in case.positions],
        "seed": SEED,
        **battles[0],
    }
    if battles[1:]:
        outcome["later_battles"] = battles[1:]
    return outcome


def record_battle(case: Case, home: Path, work: Path, name: str) -> dict:
    """Run one battle of a case in Robocode: per round what the probe did, and the results."""
    probe = f"probe.{case.probe}*"
    battle = work / f"{name}.battle"
    battle.write_text(battle_file_text([probe, case.opponent], case.rounds, initial_positions=case.positions))
    xml = work / f"{name}.xml"
    results = work / f"{name}.txt"
    run_robocode(battle, results, seed=SEED, record_xml=xml, robocode_home=home)
    recording = read_robocode_xml(xml)
    rounds = []
    for rnd in recording.rounds:
        lines: list[str] = []
        energy_zero_at = dead_at = None
        for turn in rnd.turns:
            robot = turn.robots[0]
            if robot.output:
                lines += console_lines(robot.output)
            if energy_zero_at is None and robot.energy == 0:
                energy_zero_at = turn.turn
            if dead_at is None and robot.state == "DEAD":
                dead_at = turn.turn
        rounds.append({
            "turns": len(rnd.turns),
            "handler_exceptions": sum(" occurred on " in line for line in lines),
            "energy_zero_at": energy_zero_at,
            "dead_at": dead_at,
            "winner": _winner(rnd.turns[-1]),
            "lines": lines[:MAX_LINES],
            "line_count": len(lines),
        })
    return {"rounds": rounds, "results": parse_results(results.read_text())}


def _winner(last_turn) -> str | None:
    """The short name of the only robot not dead at the round's last turn, if there is one."""
    alive = [r.short_name for r in last_turn.robots if r.state != "DEAD"]
    return alive[0].rstrip("*") if len(alive) == 1 else None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", help="comma-separated case names (default: all)")
    parser.add_argument("--keep", type=Path, help="keep the battle files, traces and results here")
    args = parser.parse_args(argv)
    if not is_robocode_installed():
        print("Robocode is not installed: apt-get install robocode (see docs/robocode.md)", file=sys.stderr)
        return 2
    wanted = set(args.cases.split(",")) if args.cases else {c.name for c in CASES}
    outcomes = json.loads(OUTCOMES.read_text()) if OUTCOMES.is_file() else {}
    with tempfile.TemporaryDirectory(prefix="robocode_probes_") as tmp_name:
        tmp = Path(tmp_name)
        work = args.keep or tmp
        work.mkdir(parents=True, exist_ok=True)
        home = tmp / "home"
        run_robocode(_empty_battle(tmp), tmp / "warmup.txt", robocode_home=home)  # copies Robocode's data
        compile_probes(home / "robots")
        for case in CASES:
            if case.name in wanted:
                outcomes[case.name] = record_case(case, home, work)
                print(f"{case.name}: {[r['handler_exceptions'] for r in outcomes[case.name]['rounds']]} "
                      f"handler exceptions per round")
    OUTCOMES.write_text(json.dumps(outcomes, indent=1) + "\n")
    print(f"wrote {OUTCOMES.relative_to(ROOT)}")
    return 0


def _empty_battle(tmp: Path) -> Path:
    """A one-round sample battle, run once so that Robocode sets up its private home."""
    battle = tmp / "warmup.battle"
    battle.write_text(battle_file_text(["sample.SittingDuck", "sample.SittingDuck"], 1))
    return battle


if __name__ == "__main__":
    shutil.which("javac") or sys.exit("javac not found: install a JDK")
    sys.exit(main())
