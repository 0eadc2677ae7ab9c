"""Matches in worker processes on this machine, each worker isolated from the others and from the tournament.

Each worker is a fresh ("spawn") process with its own pipe; it plays one match at a time in its main thread,
so the engine's hang watchdog works. It runs under an address-space limit (``RLIMIT_AS``), so a bot that
allocates without bound meets a ``MemoryError`` instead of the machine's OOM killer. The parent watches every
worker: one that dies (a crash, a kill, memory) or overruns the match time limit costs only its current match,
which is recorded as failed with the reason, and a new worker takes its place.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import resource
import signal
import time
from collections import deque
from collections.abc import Generator, Sequence
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess

from bots.sandbox.confine import die_with_parent
from tournaments.config import TournamentConfig
from tournaments.match import BotCache, failed_record, play_match
from tournaments.record import MatchRecord
from tournaments.schedule import Match


class ProcessBackend:
    """A pool of ``workers`` processes that survives the death of any of them."""

    def __init__(self, workers: int, memory_limit_mb: int | None = 2048, match_timeout: float | None = 600.0,
                 poll_interval: float = 0.5, sandbox: bool = True) -> None:
        if workers < 1:
            raise ValueError(f"--workers must be at least 1, not {workers}")
        self.workers = workers
        self.memory_limit_mb = memory_limit_mb
        self.match_timeout = match_timeout
        self.poll_interval = poll_interval
        self.sandbox = sandbox

    def run(self, config: TournamentConfig, matches: Sequence[Match]) -> Generator[MatchRecord, None, None]:
        """Play ``matches`` on the pool; yields records as matches finish."""
        pending = deque(matches)
        context = multiprocessing.get_context("spawn")
        config_data = config.to_dict()
        pool: list[_Worker] = []
        try:
            for _ in range(min(self.workers, len(pending))):
                worker = _Worker(context, config_data, self.memory_limit_mb, self.sandbox)
                worker.give(pending.popleft())
                pool.append(worker)
            while any(w.match is not None for w in pool):
                busy = [w for w in pool if w.match is not None]
                handles = [w.conn for w in busy] + [w.process.sentinel for w in busy]
                ready = set(wait(handles, self.poll_interval))
                for slot, worker in enumerate(pool):
                    if worker.match is None:
                        continue
                    record, healthy = self._collect(config, worker, ready)
                    if record is None:
                        continue
                    yield record
                    if not pending:
                        continue
                    if not healthy:
                        worker.stop()
                        worker = pool[slot] = _Worker(context, config_data, self.memory_limit_mb, self.sandbox)
                    worker.give(pending.popleft())
        finally:
            for worker in pool:
                worker.stop()

    def _collect(self, config: TournamentConfig, worker: _Worker,
                 ready: set[object]) -> tuple[MatchRecord | None, bool]:
        """The worker's finished record, if any, and whether the worker can go on."""
        match = worker.match
        assert match is not None
        if worker.conn in ready or worker.process.sentinel in ready:
            record: MatchRecord | None = None
            with contextlib.suppress(EOFError, OSError):
                if worker.conn.poll():
                    record = worker.conn.recv()
            worker.match = None
            if record is not None:
                return record, not record.memory_exhausted
            worker.process.join(5)
            reason = _death_reason(worker.process.exitcode, self.memory_limit_mb)
            return failed_record(config, match, reason, time.monotonic() - worker.started), False
        elapsed = time.monotonic() - worker.started
        if self.match_timeout is not None and elapsed > self.match_timeout:
            worker.kill()
            worker.match = None
            reason = (f"timed out: the match ran for more than {self.match_timeout:g} s (a bot stuck where "
                      f"the hang watchdog cannot interrupt it); its worker was killed")
            return failed_record(config, match, reason, elapsed), False
        return None, True


class _Worker:
    """One worker process and the parent's end of its pipe."""

    def __init__(self, context: multiprocessing.context.SpawnContext, config_data: dict,
                 memory_limit_mb: int | None, sandbox: bool) -> None:
        self.conn, child_conn = context.Pipe()
        self.process: BaseProcess = context.Process(target=_worker_main, args=(child_conn, config_data,
                                                                                memory_limit_mb, sandbox),
                                                    daemon=True)
        self.process.start()
        child_conn.close()
        self.match: Match | None = None
        self.started = 0.0

    def give(self, match: Match) -> None:
        """Send the worker its next match."""
        self.match = match
        self.started = time.monotonic()
        with contextlib.suppress(OSError):  # a dead worker: its sentinel reports it
            self.conn.send(match)

    def stop(self) -> None:
        """Ask the worker to finish; kill it if it is busy or does not go."""
        if self.process.is_alive() and self.match is None:
            with contextlib.suppress(OSError):
                self.conn.send(None)
            self.process.join(2)
        self.kill()

    def kill(self) -> None:
        """End the worker now."""
        if self.process.is_alive():
            self.process.kill()
        self.process.join()
        self.conn.close()


def _worker_main(conn: Connection, config_data: dict, memory_limit_mb: int | None, sandbox: bool) -> None:
    """A worker's loop: receive a match, play it in the main thread, send back its record; None ends it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    die_with_parent()  # the tournament process dies, even by SIGKILL: so does this worker
    if memory_limit_mb is not None:
        _, hard = resource.getrlimit(resource.RLIMIT_AS)
        limit = memory_limit_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit if hard == resource.RLIM_INFINITY else min(limit, hard),
                                                hard))
    config = TournamentConfig.from_dict(config_data)
    cache = BotCache(sandbox=sandbox)
    while True:
        try:
            match = conn.recv()
        except (EOFError, OSError):
            return
        if match is None:
            return
        record = play_match(config, match, cache)
        try:
            conn.send(record)
        except (BrokenPipeError, OSError):
            return


def _death_reason(exitcode: int | None, memory_limit_mb: int | None) -> str:
    """Why a worker ended without sending its record, for people."""
    if exitcode is not None and exitcode < 0:
        name = signal.Signals(-exitcode).name
        cause = f"killed by {name}"
        if -exitcode == getattr(signal, "SIGVTALRM", None):
            cause += (" (a bot stuck in C code, where the hang watchdog cannot interrupt it, set off its dead man's "
                      "switch; only a process sandbox can stop such a bot without losing the match)")
        elif -exitcode == signal.SIGKILL:
            cause += " (out of memory, or killed from outside)"
    else:
        cause = f"exited with code {exitcode}"
        if exitcode == 1 and memory_limit_mb is not None:
            cause += f" (an uncaught error, perhaps memory: its limit is {memory_limit_mb} MB)"
    return f"worker died: {cause}; the match was lost and a new worker took over"
