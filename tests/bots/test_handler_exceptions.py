"""Exceptions in bot code, as the real Robocode 1.9.3.9 treats them, measured there with Java probe robots.

The probes (tests/fixtures/robocode/probes/probe/*.java) and what Robocode did with them
(tests/fixtures/robocode/probes/outcomes.json, re-recorded by tests/conformance/record_probes.py) are fixtures;
their Python twins (tests/bots/probe_bots.py) play the same battles here, and their outcomes are compared.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from arena import BattleSettings
from bots import AdvancedRobot, create_battle
from tests.bots.probe_bots import PROBES

OUTCOMES = json.loads((Path(__file__).parents[1] / "fixtures" / "robocode" / "probes" / "outcomes.json").read_text())
JAVA_NAMES = {"java.lang.IllegalStateException": "RuntimeError", "java.lang.StackOverflowError": "RecursionError"}


def java_line(line: str) -> str:
    """A Robocode console line in Python's terms: Java class names as the twins' exceptions and events."""
    for java, python in JAVA_NAMES.items():
        line = line.replace(java, python)
    return line.replace("robocode.", "")


def own_lines(lines: list[str]) -> list[str]:
    """Console lines of the probe itself and of the exception logging, without Robocode's own announcements."""
    return [line for line in lines
            if not line[:1].isspace() and not re.match(r"SYSTEM: (?!\w+ occurred on )", line)]


def play(case: str) -> tuple[dict, list[dict]]:
    """Play a probe case in tankarena: its results and, per round, what the fixture records for Robocode."""
    recorded = OUTCOMES[case]
    positions = [tuple(p) for p in recorded["positions"]]
    settings = BattleSettings(num_rounds=len(recorded["rounds"]), turn_time_limit=None)
    battle = create_battle([PROBES[recorded["probe"]], recorded["opponent"].removeprefix("sample.")], settings,
                           seed=recorded["seed"], positions=positions)
    rounds = []
    controller = battle.robots[0].controller
    for _ in range(settings.num_rounds):
        battle.start_round()
        energy_zero_at = dead_at = None
        lines_before = len(controller.output)
        while not battle.round_over:
            battle.step()
            probe = battle.robots[0]
            if energy_zero_at is None and probe.energy == 0:
                energy_zero_at = battle.time
            if dead_at is None and not probe.alive:
                dead_at = battle.time
        lines = [line.split("] ", 1)[1] for line in controller.output[lines_before:]]
        rounds.append({"energy_zero_at": energy_zero_at, "dead_at": dead_at, "lines": lines,
                       "winner": battle.round_results[-1].winner})
    results = battle.finish().to_dict()
    return results, rounds


def robocode_rounds(case: str) -> list[dict]:
    return OUTCOMES[case]["rounds"]


def robocode_lines(lines: list[str]) -> list[str]:
    return own_lines([java_line(line) for line in lines])


def count_of(results: dict, name: str) -> int:
    return next(r["handler_exceptions"] for r in results["robots"] if r["name"] == name)


def test_a_bot_throwing_in_every_on_scanned_robot_goes_on_and_wins_as_in_robocode():
    results, rounds = play("scan")
    assert results["robots"][0]["name"] == "ThrowInScan" and results["robots"][0]["firsts"] == 3  # Robocode: 3/3
    assert results["faults"] == []
    assert count_of(results, "ThrowInScan") == sum(r["handler_exceptions"] for r in robocode_rounds("scan")) == 333
    assert len(results["errors"]) == 100  # the first 100 kept in full
    first = results["errors"][0]
    assert (first["name"], first["event"], first["exception"]) == (
        "ThrowInScan", "ScannedRobotEvent", "RuntimeError: probe: onScannedRobot")
    for ours, theirs in zip(rounds, robocode_rounds("scan"), strict=True):
        assert own_lines(ours["lines"])[:len(theirs["lines"])] == robocode_lines(theirs["lines"])
        assert ours["energy_zero_at"] is None and ours["winner"] == theirs["winner"] == "ThrowInScan"


def test_handlers_that_raise_while_run_waits_in_a_blocking_call_leave_the_call_going_as_in_robocode():
    results, rounds = play("blocked")
    theirs = robocode_rounds("blocked")[0]
    assert results["faults"] == []
    assert count_of(results, "ThrowWhileBlocked") == theirs["handler_exceptions"] == 145
    assert own_lines(rounds[0]["lines"])[:len(theirs["lines"])] == robocode_lines(theirs["lines"])
    assert "ahead returned at 24" in theirs["lines"] and "back returned at 49" in theirs["lines"]
    assert (rounds[0]["energy_zero_at"], rounds[0]["dead_at"]) == (theirs["energy_zero_at"], theirs["dead_at"])


def test_run_raising_disables_the_bot_and_no_handler_runs_after_as_in_robocode():
    results, rounds = play("run")
    assert [f["reason"] for f in results["faults"]] == ["exception", "exception"]
    assert "RuntimeError: probe: run" in results["faults"][0]["detail"]
    for ours, theirs in zip(rounds, robocode_rounds("run"), strict=True):
        assert ours["energy_zero_at"] == theirs["energy_zero_at"] == 20
        assert ours["dead_at"] == theirs["dead_at"] and ours["winner"] == theirs["winner"] == "TrackFire"
        # no onDeath, no onRoundEnded: Robocode prints only the exception (tankarena puts it in the fault)
        assert theirs["lines"][:2] == ["scanned at 6", "java.lang.IllegalStateException: probe: run"]
        assert own_lines(ours["lines"]) == ["scanned at 6"]


def test_last_handlers_that_raise_are_logged_and_the_next_round_runs_as_in_robocode():
    results, rounds = play("deathwin")
    assert results["faults"] == []
    recorded = robocode_rounds("deathwin")
    for ours, theirs in zip(rounds[:3], recorded[:3], strict=True):
        assert own_lines(ours["lines"]) == robocode_lines(theirs["lines"])
    assert any("onWin round 0" in line for line in rounds[0]["lines"])
    # Robocode also calls onBattleEnded of a robot that died in the last round; tankarena does not (yet)
    last = [line for line in robocode_lines(recorded[3]["lines"]) if "BattleEnded" not in line]
    assert own_lines(rounds[3]["lines"]) == last
    assert count_of(results, "ThrowInDeathWin") == sum(r["handler_exceptions"] for r in recorded) - 1 == 10


def test_a_java_error_in_a_handler_disables_the_bot_as_in_robocode():
    results, rounds = play("error")
    assert [f["name"] for f in results["faults"]] == ["ErrorInScan", "ErrorInScan"]
    assert "RecursionError" in results["faults"][0]["detail"]
    for ours, theirs in zip(rounds, robocode_rounds("error"), strict=True):
        assert ours["energy_zero_at"] == theirs["energy_zero_at"] == 2
        assert ours["dead_at"] == theirs["dead_at"] and ours["winner"] == theirs["winner"] == "SittingDuck"
        assert theirs["handler_exceptions"] == 0 and not any(" occurred on " in line for line in ours["lines"])
        assert theirs["lines"][0] == "java.lang.StackOverflowError" and own_lines(ours["lines"]) == []


def test_a_condition_that_raises_disables_the_bot_as_in_robocode():
    results, rounds = play("condition")
    assert [f["name"] for f in results["faults"]] == ["ThrowInCondition", "ThrowInCondition"]
    recorded = robocode_rounds("condition")
    for ours, theirs in zip(rounds, recorded, strict=True):
        assert ours["energy_zero_at"] == theirs["energy_zero_at"] == 30
        assert ours["dead_at"] == theirs["dead_at"] and ours["winner"] == theirs["winner"] == "SittingDuck"
    # round 1 (round 0 had a skipped turn in the JVM's warm-up); Robocode prints the exception a round late
    assert own_lines(rounds[1]["lines"]) == [line for line in recorded[1]["lines"] if line.startswith("scanned")]


class Quiet(AdvancedRobot):
    def run(self):
        while True:
            self.set_turn_radar_right(45)
            self.execute()


def test_results_count_no_handler_exceptions_for_bots_that_raise_none():
    results = create_battle([Quiet, "SittingDuck"], BattleSettings(num_rounds=1, turn_time_limit=None),
                            seed=1).run().to_dict()
    assert [r["handler_exceptions"] for r in results["robots"]] == [0, 0]
    assert results["errors"] == []


@pytest.mark.parametrize("case", sorted(OUTCOMES))
def test_every_probe_has_a_java_source_and_a_python_twin(case):
    probes = Path(__file__).parents[1] / "fixtures" / "robocode" / "probes" / "probe"
    source = probes / f"{OUTCOMES[case]['probe']}.java"
    assert source.is_file() and OUTCOMES[case]["probe"] in PROBES
