"""Resume after a real kill: SIGKILL a running tournament, then --resume; nothing done twice, nothing lost."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from tournament_helpers import comparable, small_config, spec

from tournaments import RunOptions, run_tournament
from tournaments.match import failed_record
from tournaments.report import SUMMARY_JSON
from tournaments.schedule import schedule
from tournaments.store import MATCHES_FILE, ResultStore

ROUNDS = 20
# a third bot that takes 50 ms per round off the CPU: two thirds of the 60 matches last at least that long, so a
# kill always lands while the tournament runs (the engine alone plays such a match in a few milliseconds)
BOTS = ("SpinBot", "Fire", spec("Dawdler"))


def _command(out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "tankarena", "tournament", *BOTS,
            "--rounds", str(ROUNDS), "--rounds-per-match", "1", "--seed", "7", "--width", "400", "--height",
            "400", "--turn-time-limit", "0", "--workers", "2", "--out", str(out), *extra]


def _complete_lines(path: Path) -> list[bytes]:
    return [line for line in path.read_bytes().splitlines(keepends=True) if line.endswith(b"\n")]


def test_sigkill_then_resume_plays_only_the_missing_matches(tmp_path: Path) -> None:
    out = tmp_path / "killed"
    matches = out / MATCHES_FILE
    running = subprocess.Popen(_command(out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (not matches.exists() or len(_complete_lines(matches)) < 4):
        time.sleep(0.01)
    os.kill(running.pid, signal.SIGKILL)
    running.wait()
    before = _complete_lines(matches)
    assert 4 <= len(before) < 3 * ROUNDS, "the tournament must be killed while it runs"

    resumed = subprocess.run(_command(out, "--resume"), capture_output=True, text=True, timeout=120)
    assert resumed.returncode == 0, resumed.stderr

    after = _complete_lines(matches)
    assert after[:len(before)] == before                                  # nothing lost
    indices = [json.loads(line)["match"] for line in after]
    assert sorted(indices) == list(range(3 * ROUNDS))                     # nothing twice, nothing missing
    clean = run_tournament(small_config(*BOTS, rounds=ROUNDS), tmp_path / "clean",
                           RunOptions(backend="serial"))
    assert comparable(json.loads((out / SUMMARY_JSON).read_text())) == comparable(clean.to_dict())


def test_ctrl_c_keeps_every_finished_match_and_says_how_to_resume(tmp_path: Path) -> None:
    out = tmp_path / "interrupted"
    matches = out / MATCHES_FILE
    # Ctrl-C as a terminal sends it; SIGINT restored to its default first, since a shell starts background jobs
    # (a CI runner's, say) with it ignored, and an ignored SIGINT stays ignored in every child
    running = subprocess.Popen(_command(out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                               start_new_session=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (not matches.exists() or len(_complete_lines(matches)) < 2):
        time.sleep(0.01)
    os.killpg(running.pid, signal.SIGINT)                                # Ctrl-C reaches the whole group
    _, errors = running.communicate(timeout=60)
    assert running.returncode == 130, errors
    assert f"tankarena tournament --resume --out {out}" in errors
    assert "Traceback" not in errors
    assert matches.read_bytes().endswith(b"\n")


def test_retry_failed_plays_failed_matches_again(tmp_path: Path) -> None:
    config = small_config("SpinBot", "Fire")
    run_tournament(config, tmp_path, RunOptions(backend="serial"))
    ResultStore.open(tmp_path).append(failed_record(config, schedule(config)[0], "worker died: killed"))
    resumed = run_tournament(None, tmp_path, RunOptions(backend="serial"), resume=True)
    assert [f.match for f in resumed.failures] == [0]                   # --resume alone keeps the failure
    retried = run_tournament(None, tmp_path, RunOptions(backend="serial"), resume=True, retry_failed=True)
    assert not retried.failures and retried.played_matches == 2
    assert len(_complete_lines(tmp_path / MATCHES_FILE)) == 4             # appended, never rewritten
