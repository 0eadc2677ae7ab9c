"""Run a tournament: schedule it, play the matches not yet stored, append each record, write the reports."""

from __future__ import annotations

import contextlib
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

from tournaments.backends import Backend, BackendName
from tournaments.config import TournamentConfig
from tournaments.progress import NoProgress, ProgressListener
from tournaments.report import write_reports
from tournaments.schedule import schedule
from tournaments.store import CONFIG_FILE, ResultStore, StoreError
from tournaments.summary import Summary, summarize


@dataclass(frozen=True, slots=True)
class RunOptions:
    """How to run a tournament; none of this changes its results."""

    backend: BackendName = "process"
    """serial (in this process), process (worker processes on this machine) or ray (a Ray cluster)."""
    workers: int = field(default_factory=lambda: os.cpu_count() or 1)
    """Worker processes (process backend) or CPUs to ask a local Ray for."""
    memory_limit_mb: int | None = 2048
    """Address-space limit of each worker process; a bot that allocates past it gets a MemoryError."""
    match_timeout: float | None = 600.0
    """Seconds after which a match's worker is killed and the match recorded as failed."""
    ray_address: str | None = None
    """The Ray cluster to join; None starts a local one."""
    sandbox: bool = True
    """Play bots from files and modules each in a confined process (``bots.sandbox``), not in the worker."""

    def __post_init__(self) -> None:
        if self.backend not in ("serial", "process", "ray"):
            raise ValueError(f"unknown backend {self.backend!r}; choose serial, process or ray")
        if self.workers < 1:
            raise ValueError(f"workers must be at least 1, not {self.workers}")
        if self.memory_limit_mb is not None and not self.memory_limit_mb > 0:
            raise ValueError(f"the memory limit is a number of MB above 0 (0 on the command line: none), "
                             f"not {self.memory_limit_mb}")
        if self.match_timeout is not None and not (math.isfinite(self.match_timeout) and self.match_timeout > 0):
            raise ValueError(f"the match timeout is a number of seconds above 0 (0 on the command line: none), "
                             f"not {self.match_timeout}")


def make_backend(options: RunOptions) -> Backend:
    """The backend ``options`` ask for."""
    if options.backend == "serial":
        from tournaments.backends.serial import SerialBackend

        return SerialBackend(options.sandbox)
    if options.backend == "process":
        from tournaments.backends.process import ProcessBackend

        return ProcessBackend(options.workers, options.memory_limit_mb, options.match_timeout,
                              sandbox=options.sandbox)
    if options.backend == "ray":
        from tournaments.backends.ray_cluster import RayBackend

        return RayBackend(options.ray_address, options.workers, options.match_timeout, sandbox=options.sandbox)
    raise ValueError(f"unknown backend {options.backend!r}; choose serial, process or ray")


def open_store(out: Path, config: TournamentConfig | None, resume: bool) -> ResultStore:
    """The results directory: a new one, or with ``resume`` the existing one (whose config must match)."""
    if resume and (out / CONFIG_FILE).exists():
        store = ResultStore.open(out)
        if config is not None:
            differences = config.differences(store.config)
            if differences:
                raise StoreError(f"the tournament in {out} was started with other settings "
                                 f"({'; '.join(differences)}); resume it without changing them")
        return store
    if config is None:
        raise StoreError(f"{out} holds no tournament to resume; name the bots to start one")
    return ResultStore.create(out, config)


def check_bots(config: TournamentConfig, sandbox: bool = True) -> None:
    """Load every bot once, so that a wrong name fails at once (``BotLoadError``), not in every match.

    With ``sandbox``, a file or module bot is loaded in a sandbox, never in this process: its module body runs
    only where it will play, under the same limits.
    """
    from bots.loader import is_code_spec, load_bot_class
    from bots.sandbox import check_bot
    from bots.team import is_team_spec, parse_team_spec

    for participant in config.bots:
        for spec in parse_team_spec(participant).members if is_team_spec(participant) else (participant,):
            if sandbox and is_code_spec(spec):
                check_bot(spec)
            else:
                load_bot_class(spec)


def run_tournament(config: TournamentConfig | None, out: Path, options: RunOptions | None = None,
                   resume: bool = False, retry_failed: bool = False,
                   progress: ProgressListener | None = None) -> Summary:
    """Play the tournament's missing matches into ``out`` and write its summary and report.

    With ``resume``, matches already stored are not played again (with ``retry_failed``, failed ones are);
    ``config`` may then be None to take it from ``out``. Interrupting (Ctrl-C) keeps every finished match.
    """
    options = options or RunOptions()
    progress = progress or NoProgress()
    if config is not None:
        check_bots(config, options.sandbox)
    store = open_store(out, config, resume)
    if config is None:
        config = store.config
        check_bots(config, options.sandbox)
    backend = make_backend(options)
    with store.lock():
        store.repair()
        stored = store.index()
        matches = schedule(config)
        todo = [m for m in matches
                if m.index not in stored or (retry_failed and stored[m.index][1] == "failed")]
        todo_indices = {m.index for m in todo}
        progress.start(sum(m.rounds for m in matches),
                       sum(m.rounds for m in matches if m.index not in todo_indices))
        try:
            with contextlib.closing(backend.run(config, todo)) as records:
                for record in records:
                    store.append(record)
                    progress.advance(record)
        finally:
            progress.stop()
        summary = summarize(config, store.records())
        write_reports(out, summary)
    return summary
