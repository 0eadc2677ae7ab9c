"""The same seed gives the same summary whatever the backend and the number of workers."""

from __future__ import annotations

import json
from pathlib import Path

from tournament_helpers import HEALTHY, comparable, small_config

from tournaments import RunOptions, run_tournament
from tournaments.report import REPORT_MD, SUMMARY_CSV, SUMMARY_JSON


def _summary(out: Path, **options: object) -> dict:
    config = small_config(*HEALTHY)
    run_tournament(config, out, RunOptions(**options))  # type: ignore[arg-type]
    return comparable(json.loads((out / SUMMARY_JSON).read_text()))


def test_serial_one_worker_and_two_workers_agree(tmp_path: Path) -> None:
    serial = _summary(tmp_path / "serial", backend="serial")
    one = _summary(tmp_path / "one", backend="process", workers=1)
    two = _summary(tmp_path / "two", backend="process", workers=2)
    assert serial == one == two
    assert serial["matches"] == {"scheduled": 6, "played": 6, "failed": 0, "missing": 0}
    assert sum(row["rounds"] for row in serial["ranking"]) == 2 * 6
    for name in (SUMMARY_CSV, REPORT_MD, "pairings.png"):
        assert (tmp_path / "two" / name).stat().st_size > 0


def test_another_seed_gives_other_results(tmp_path: Path) -> None:
    first = run_tournament(small_config("SpinBot", "Fire", seed=1, rounds=3), tmp_path / "a",
                           RunOptions(backend="serial"))
    second = run_tournament(small_config("SpinBot", "Fire", seed=2, rounds=3), tmp_path / "b",
                            RunOptions(backend="serial"))
    assert first.rows != second.rows


def test_a_melee_puts_every_bot_in_every_battle(tmp_path: Path) -> None:
    summary = run_tournament(small_config(*HEALTHY, mode="melee"), tmp_path,
                             RunOptions(backend="serial"))
    assert summary.played_matches == 2 and summary.played_rounds == 2
    assert [row.rounds for row in summary.rows] == [2, 2, 2]
    assert len(summary.cells) == 6 and all(cell.rounds == 2 for cell in summary.cells)
    assert sum(row.wins for row in summary.rows) <= 2


def test_a_team_plays_as_one_participant(tmp_path: Path) -> None:
    run_tournament(small_config("team:MyFirstTeam", "team:Duo=Walls,SpinBot", "Crazy", rounds=2), tmp_path,
                   RunOptions(backend="serial"))
    saved = comparable(json.loads((tmp_path / SUMMARY_JSON).read_text()))
    assert saved["matches"] == {"scheduled": 6, "played": 6, "failed": 0, "missing": 0}
    assert sum(row["rounds"] for row in saved["ranking"]) == 2 * 6
