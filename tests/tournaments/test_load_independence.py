"""A seeded tournament's records do not depend on the machine's load, on stalls of its workers, on the backend or
on the number of workers: limits count CPU time, and every match loads its bots afresh."""

from __future__ import annotations

import multiprocessing
import os
import signal
import subprocess
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from tournament_helpers import small_config, spec

from tournaments import RunOptions, run_tournament
from tournaments.store import ResultStore

BOTS = ("SpinBot", "Fire", spec("Napper"), spec("Counter"))


def records(out: Path, bots: tuple[str, ...] = BOTS, rounds: int = 4, **options: object) -> list[dict]:
    """Play the tournament into ``out``; its match lines without the one machine-dependent field (elapsed)."""
    config = small_config(*bots, turn_time_limit=0.02, rounds=rounds)
    run_tournament(config, out, RunOptions(**options))  # type: ignore[arg-type]
    lines = [record.to_json() for record in ResultStore.open(out).records()]
    return [{key: value for key, value in line.items() if key != "elapsed"} for line in lines]


@contextmanager
def cpu_hog() -> Iterator[None]:
    """Two spinning processes per CPU."""
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2 * (os.cpu_count() or 1))]
    try:
        yield
    finally:
        for hog in hogs:
            hog.kill()
            hog.wait()


@contextmanager
def stalls() -> Iterator[list[int]]:
    """Stop every worker process for 40 ms out of every 100 ms (SIGSTOP, SIGCONT); yields the count of stops."""
    done = threading.Event()
    stops = [0]

    def stall() -> None:
        while not done.wait(0.06):
            workers = [p.pid for p in multiprocessing.active_children() if p.pid is not None]
            for pid in workers:
                os.kill(pid, signal.SIGSTOP)
            stops[0] += len(workers)
            done.wait(0.04)
            for pid in workers:
                os.kill(pid, signal.SIGCONT)

    thread = threading.Thread(target=stall, daemon=True)
    thread.start()
    try:
        yield stops
    finally:
        done.set()
        thread.join()


def test_load_stalls_backends_and_workers_do_not_change_a_seeded_tournament(tmp_path: Path) -> None:
    idle = records(tmp_path / "idle", rounds=2, backend="serial")
    with cpu_hog():
        hogged = records(tmp_path / "hog", rounds=2, backend="process", workers=2)
    with stalls() as stops:
        stalled = records(tmp_path / "stalled", rounds=2, backend="process", workers=1)
    assert stops[0] > 0
    assert idle == hogged == stalled
    assert all(line["status"] == "ok" and not line["faults"] for line in idle)
    # the Napper's 30 ms sleeps are over the 20 ms limit in wall time, not in CPU time: no turn skipped
    assert all(total["skipped_turns"] == 0 for line in idle for total in line["totals"])


def test_a_bot_with_module_level_state_gives_the_same_results_on_one_and_two_workers(tmp_path: Path) -> None:
    bots = ("SpinBot", spec("Counter"))
    serial = records(tmp_path / "serial", bots, backend="serial")
    one = records(tmp_path / "one", bots, backend="process", workers=1)
    two = records(tmp_path / "two", bots, backend="process", workers=2)
    assert serial == one == two
