"""``tankarena tournament`` and ``tankarena report`` as people use them: one-line errors, rebuilt reports."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tankarena.cli import app
from tournaments.progress import ProgressLines
from tournaments.record import MatchRecord
from tournaments.report import REPORT_MD, SUMMARY_CSV, SUMMARY_JSON

runner = CliRunner()
SMALL = ["--rounds", "2", "--rounds-per-match", "1", "--width", "400", "--height", "400", "--seed", "3",
         "--turn-time-limit", "0"]


def _run(*args: str) -> tuple[int, str]:
    result = runner.invoke(app, list(args))
    return result.exit_code, result.output


@pytest.mark.parametrize(("args", "message"), [
    (["tournament", "NoSuchBot", "Fire"], "NoSuchBot"),
    (["tournament", "SpinBot", "Fire", "--mode", "ladder"], "unknown mode 'ladder'"),
    (["tournament", "SpinBot", "Fire", "--backend", "gpu"], "unknown backend 'gpu'"),
    (["tournament", "SpinBot", "Fire", "--width", "50"], "width must be between"),
    (["tournament", "SpinBot"], "at least 2 bots"),
    (["tournament", "--resume"], "--resume needs the --out"),
    (["tournament", "--resume", "--out", "/nonexistent/missing"], "/nonexistent/missing holds no tournament"),
    (["tournament", "SpinBot", "Fire", "--match-timeout", "-1"], "the match timeout is a number of seconds above 0"),
    (["tournament", "SpinBot", "Fire", "--match-timeout", "nan"], "the match timeout is a number of seconds"),
    (["tournament", "SpinBot", "Fire", "--memory-limit", "-5"], "the memory limit is a number of MB above 0"),
    (["tournament", "SpinBot", "Fire", "--workers", "0"], "workers must be at least 1"),
    (["report", "/nonexistent/dir"], "holds no tournament"),
])
def test_mistakes_get_one_line_and_a_non_zero_exit(args: list[str], message: str, tmp_path: Path) -> None:
    code, output = _run(*args, *(["--out", str(tmp_path / "out")] if args[0] == "tournament" and
                                 "--resume" not in args else []))
    assert code == 2
    assert message in output
    assert output.strip().startswith("error:") and len(output.strip().splitlines()) == 1


def test_report_rebuilds_the_summary_from_the_match_lines(tmp_path: Path) -> None:
    out = tmp_path / "t"
    code, output = _run("tournament", "SpinBot", "Fire", *SMALL, "--backend", "serial",
                        "--out", str(out))
    assert code == 0, output
    assert "SpinBot" in output and "APS" in output
    original = (out / SUMMARY_JSON).read_text()
    for name in (SUMMARY_JSON, SUMMARY_CSV, REPORT_MD):
        (out / name).unlink()
    code, output = _run("report", str(out))
    assert code == 0, output
    assert (out / SUMMARY_JSON).read_text() == original
    assert "## Ranking" in (out / REPORT_MD).read_text()
    assert (out / SUMMARY_CSV).read_text().startswith("rank,bot,aps,")


def test_resume_keeps_the_stored_settings_and_refuses_changed_ones(tmp_path: Path) -> None:
    out = tmp_path / "t"
    assert _run("tournament", "SpinBot", "Fire", *SMALL, "--backend", "serial",
                "--out", str(out))[0] == 0
    lines = (out / "matches.jsonl").read_text()
    code, output = _run("tournament", "--resume", "--out", str(out), "--backend", "serial")
    assert code == 0, output
    assert (out / "matches.jsonl").read_text() == lines                 # complete: nothing played again
    code, output = _run("tournament", "--resume", "--out", str(out), "--rounds", "5")
    assert code == 2 and "rounds: 5 here, 2 there" in output
    code, output = _run("tournament", "SpinBot", "Fire", *SMALL, "--out", str(out))
    assert code == 2 and "already holds a tournament" in output
    assert json.loads((out / SUMMARY_JSON).read_text())["matches"]["played"] == 2


def test_importing_tournaments_loads_no_heavy_library() -> None:
    code = ("import sys, tournaments, tankarena.cli; "
            "print([m for m in ('matplotlib', 'torch', 'ray', 'pygame') if m in sys.modules])")
    found = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert found.stdout.strip() == "[]"


def test_progress_lines_for_logs_show_rounds_rate_and_time_left(capsys: pytest.CaptureFixture[str]) -> None:
    progress = ProgressLines(every=0.0)
    progress.start(total_rounds=30, done_rounds=10)
    progress.advance(MatchRecord(0, ("A", "B"), 1, 0, 10, "ok"))
    progress.advance(MatchRecord(1, ("A", "B"), 1, 10, 10, "failed", "worker died"))
    lines = capsys.readouterr().err.splitlines()
    assert lines[0].startswith("rounds 20/30, ") and "s left" in lines[0]
    assert lines[1].startswith("rounds 30/30, ") and lines[1].endswith("1 failed matches")
