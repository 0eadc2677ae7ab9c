"""A bot that raises, loops forever, allocates without bound, kills its worker or hangs in C is recorded with
the reason, and the rest of the tournament completes."""

from __future__ import annotations

from pathlib import Path

from tournament_helpers import small_config, spec

from tournaments import RunOptions, run_tournament
from tournaments.store import ResultStore

BROKEN = ("Raiser", "Looper", "Hog", "Crasher", "Stuck")


def test_sandboxed_broken_bots_are_faults_and_every_match_completes(tmp_path: Path) -> None:
    config = small_config("SpinBot", *(spec(name) for name in BROKEN), "Fire", mode="gauntlet", rounds=1)
    options = RunOptions(backend="process", workers=2, memory_limit_mb=2048, match_timeout=20.0)
    summary = run_tournament(config, tmp_path, options)

    records = {r.bots[1].rsplit(":", 1)[-1]: r for r in ResultStore.open(tmp_path).records()}
    assert len(records) == 6 and summary.complete and not summary.failures
    assert all(record.ok for record in records.values())
    assert "this bot is broken" in records["Raiser"].faults[0].detail
    assert records["Looper"].faults[0].reason == "hang"
    assert "MemoryError" in records["Hog"].faults[0].detail
    assert "killed by SIGKILL" in records["Crasher"].faults[0].detail  # its own process, not the worker
    assert records["Stuck"].faults[0].reason == "hang", "a loop in C is stopped with the bot's process"
    assert not records["Fire"].faults


def test_unsandboxed_broken_bots_cost_only_their_match(tmp_path: Path) -> None:
    config = small_config("SpinBot", *(spec(name) for name in BROKEN), "Fire", mode="gauntlet", rounds=1)
    # a generous match timeout: under load a Python loop must still meet the watchdog (1 s of CPU) first
    options = RunOptions(backend="process", workers=2, memory_limit_mb=1024, match_timeout=30.0, sandbox=False)
    summary = run_tournament(config, tmp_path, options)

    records = {r.bots[1].rsplit(":", 1)[-1]: r for r in ResultStore.open(tmp_path).records()}
    assert len(records) == 6 and summary.complete
    raised = records["Raiser"]
    assert raised.ok and raised.faults[0].reason == "exception"
    assert "this bot is broken" in raised.faults[0].detail
    assert records["Looper"].ok and records["Looper"].faults[0].reason == "hang"
    assert records["Hog"].ok and "MemoryError" in records["Hog"].faults[0].detail
    assert not records["Crasher"].ok and "worker died: killed by SIGKILL" in (records["Crasher"].error or "")
    # a loop in C: the dead man's switch ends the worker (or, on a slow machine, the match timeout does)
    assert not records["Stuck"].ok and ("SIGVTALRM" in (records["Stuck"].error or "")
                                         or "timed out" in (records["Stuck"].error or ""))
    assert records["Fire"].ok and not records["Fire"].faults       # workers were replaced and went on
    assert {f.match for f in summary.failures} == {records["Crasher"].match, records["Stuck"].match}
    rows = {row.bot: row for row in summary.rows}
    assert rows[spec("Looper")].faults == {"hang": 1}
    assert rows[spec("Crasher")].failed_matches == 1 and rows[spec("Crasher")].rounds == 0
    assert rows["SpinBot"].rounds == 4


def test_the_serial_backend_records_a_raising_bot(tmp_path: Path) -> None:
    summary = run_tournament(small_config(spec("Raiser"), "Fire", rounds=1), tmp_path,
                             RunOptions(backend="serial"))
    assert summary.complete and not summary.failures
    assert summary.rows[0].bot == "Fire"
    assert summary.rows[1].faults["exception"] >= 1


def test_the_ranking_keeps_every_column_and_the_faults_in_80_columns(tmp_path: Path) -> None:
    from rich.console import Console

    from tournaments.tables import ranking_table

    summary = run_tournament(small_config(spec("Raiser"), "SmoothSpinBot", "Walls", "Crazy", "Tracker", "Fire",
                                          rounds=1, mode="melee"), tmp_path, RunOptions(backend="serial"))
    console = Console(width=80, record=True)
    console.print(ranking_table(summary))
    lines = console.export_text().splitlines()
    assert all(len(line.rstrip()) <= 80 for line in lines)
    assert lines[1].split() == ["#", "Bot", "APS", "PWIN", "Surv", "Rating", "Win%", "[95%", "CI]", "Score", "Faults"]
    raiser = next(line for line in lines if "Raiser" in line)
    assert raiser.split()[-1] == "exception"  # its faults, in the last column
    assert any(line.split()[1:2] == ["SmoothSpinBot"] for line in lines)  # a long name is not broken
