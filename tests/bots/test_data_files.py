"""Robot data files and their quota, as the real Robocode 1.9.3.9 applies them, measured there with a probe robot.

``probe.DataQuota`` (tests/fixtures/robocode/probes/probe/DataQuota.java) writes past the 200000-byte quota in two
battles in a row; what Robocode printed is recorded in tests/fixtures/robocode/probes/outcomes.json ("quota", by
tests/conformance/record_probes.py). Its Python twin (tests/bots/probe_bots.py) and the compiled probe itself, in
the Java host, must print the same.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from arena import BattleSettings
from bots import AdvancedRobot, create_battle
from bots.data_files import DATA_QUOTA
from bots.java import unavailable_reason
from tests.bots.probe_bots import DataQuota

PROBES = Path(__file__).parents[1] / "fixtures" / "robocode" / "probes"
RECORDED = json.loads((PROBES / "outcomes.json").read_text())["quota"]
QUOTA_MESSAGE = "You have reached your filesystem quota of: 200000 bytes."


def robocode_lines(battle: dict) -> list[str]:
    """What the probe printed in the real Robocode, without its death notice."""
    return [line for line in battle["rounds"][0]["lines"] if not re.match(r"SYSTEM: .* has died", line)]


def play_probe(bot: object, data_dir: Path, sandbox: bool = False) -> list[str]:
    """One battle of the quota case in tankarena: the probe's console lines as the recording keeps them (its name
    taken off, a message's indented second line dropped)."""
    settings = BattleSettings(num_rounds=1, turn_time_limit=None)
    battle = create_battle([bot, "SittingDuck"], settings, seed=RECORDED["seed"],
                           positions=[tuple(p) for p in RECORDED["positions"]], data_dir=data_dir, sandbox=sandbox)
    results = battle.run()
    assert not results.faults  # the quota's errors disable nothing: the probe plays on, as in Robocode
    # a sandboxed bot's lines come back named twice ("[DataQuota] [DataQuota] ...")
    text = "\n".join(re.sub(r"^(\[DataQuota\] |\[probe.DataQuota\] )+", "", line)
                     for line in battle.robots[0].controller.output)
    return [line for line in text.splitlines() if line[:1].strip() and "has died" not in line]


def test_a_bot_past_its_quota_gets_what_robocode_gives_in_two_battles_in_a_row(tmp_path: Path) -> None:
    for recorded in (RECORDED, *RECORDED["later_battles"]):
        assert play_probe(DataQuota, tmp_path) == robocode_lines(recorded)


def test_a_sandboxed_bot_gets_the_same(tmp_path: Path) -> None:
    spec = f"{Path(__file__).with_name('probe_bots.py')}:DataQuota"
    for recorded in (RECORDED, *RECORDED["later_battles"]):
        assert play_probe(spec, tmp_path, sandbox=True) == robocode_lines(recorded)


@pytest.mark.skipif(unavailable_reason() is not None, reason=f"Java robots cannot play here: {unavailable_reason()}")
def test_the_java_probe_gets_what_robocode_gives_in_two_battles_in_a_row(tmp_path: Path) -> None:
    for recorded in (RECORDED, *RECORDED["later_battles"]):
        assert play_probe(f"java:{PROBES}:probe.DataQuota", tmp_path) == robocode_lines(recorded)


class Writer(AdvancedRobot):
    """Writes one text file of a given size, in one go, in its first turn."""

    size = 0

    def run(self) -> None:
        self.out.print(f"available {self.get_data_quota_available()}")
        self.get_data_file("notes.txt").write_text("é" * (self.size // 2))  # two bytes each in UTF-8
        self.out.print(f"wrote, available {self.get_data_quota_available()}")
        while True:
            self.turn_radar_right(45)


def run_writer(size: int, data_dir: Path) -> tuple[list[str], list[str]]:
    """A battle of a Writer of ``size`` bytes: its console lines and the details of its faults."""
    bot = type("Writer", (Writer,), {"size": size})
    battle = create_battle([bot, "SittingDuck"], BattleSettings(num_rounds=1, turn_time_limit=None), seed=1,
                           data_dir=data_dir)
    results = battle.run()
    lines = [line.split("] ", 1)[1] for line in battle.robots[0].controller.output]
    return lines, [f.detail for f in results.faults if f.name == "Writer"]


def test_a_bot_under_its_quota_writes_and_the_next_battle_counts_its_files(tmp_path: Path) -> None:
    lines, faults = run_writer(150_000, tmp_path)
    assert lines[:2] == [f"available {DATA_QUOTA}", f"wrote, available {DATA_QUOTA - 150_000}"]
    assert not faults
    assert (tmp_path / "Writer" / "notes.txt").stat().st_size == 150_000
    lines, _ = run_writer(100, tmp_path)  # rewriting the file gives its 150000 bytes back first
    assert lines[:2] == [f"available {DATA_QUOTA - 150_000}", f"wrote, available {DATA_QUOTA - 100}"]


def test_a_bot_that_does_not_catch_the_quota_error_is_disabled_as_any_exception_out_of_run(tmp_path: Path) -> None:
    (tmp_path / "Writer").mkdir()
    (tmp_path / "Writer" / "old.dat").write_bytes(bytes(150_000))  # counted as the battle starts
    lines, faults = run_writer(60_000, tmp_path)
    assert lines[:2] == [f"available {DATA_QUOTA - 150_000}", f"SYSTEM: {QUOTA_MESSAGE}"]
    assert len(faults) == 1 and f"OSError: {QUOTA_MESSAGE}" in faults[0]
    assert (tmp_path / "Writer" / "notes.txt").stat().st_size == 0  # opened (emptied), nothing written
