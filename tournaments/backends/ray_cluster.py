"""Matches on a Ray cluster (the ``ray`` extra): a local one by default, or the one at an address.

The config and the source of every file bot are put in Ray's object store once and shared by every task, so
a bot's file need not exist on the other machines. Each task plays a batch of consecutive matches (many rounds
per task keep Ray's overhead small) and returns their records. A batch that fails (a worker killed, out of
memory, over its time) is split and its matches tried one by one, so only the culprit is recorded as failed.
Ray runs a task in its worker's main thread, so the engine's hang watchdog works there too.
"""

from __future__ import annotations

import hashlib
import math
import tempfile
import time
from collections import deque
from collections.abc import Generator, Sequence
from pathlib import Path
from typing import Any

from tournaments.config import TournamentConfig
from tournaments.match import BotCache, failed_record, play_match
from tournaments.record import MatchRecord
from tournaments.schedule import Match

ROUNDS_PER_TASK = 50
"""Rounds batched into one Ray task, at most."""


class RayBackend:
    """Runs batches of matches as Ray tasks."""

    def __init__(self, address: str | None = None, cpus: int | None = None,
                 match_timeout: float | None = 600.0, rounds_per_task: int = ROUNDS_PER_TASK,
                 sandbox: bool = True) -> None:
        self.address = address
        self.cpus = cpus
        self.match_timeout = match_timeout
        self.rounds_per_task = rounds_per_task
        self.sandbox = sandbox

    def run(self, config: TournamentConfig, matches: Sequence[Match]) -> Generator[MatchRecord, None, None]:
        """Play ``matches`` on the cluster; yields records batch by batch as batches finish."""
        import ray

        started_here = not ray.is_initialized()
        if started_here:
            ray.init(address=self.address, num_cpus=None if self.address else self.cpus,
                     include_dashboard=False, log_to_driver=False, configure_logging=False)
        in_flight: dict[Any, tuple[list[Match], float]] = {}
        try:
            slots = max(1, int(ray.cluster_resources().get("CPU", 1)))
            bundle = ray.put({"config": config.to_dict(), "sources": _sources(config), "sandbox": self.sandbox})
            play = ray.remote(num_cpus=1, max_retries=0)(_play_batch)
            queue = deque(_batches(matches, self.rounds_per_task, slots))
            while queue or in_flight:
                while queue and len(in_flight) < slots:
                    batch = queue.popleft()
                    in_flight[play.remote(bundle, batch)] = (batch, time.monotonic())
                done, _ = ray.wait(list(in_flight), num_returns=1, timeout=1.0)
                for ref in done:
                    batch, _ = in_flight.pop(ref)
                    try:
                        records = ray.get(ref)
                    except Exception as exc:  # noqa: BLE001 - any task failure costs only its matches
                        yield from self._split_or_fail(config, batch, _reason(exc), queue)
                    else:
                        yield from records
                for ref, (batch, started) in list(in_flight.items()):
                    if self.match_timeout is not None and time.monotonic() - started > \
                            self.match_timeout * len(batch):
                        ray.cancel(ref, force=True)
                        del in_flight[ref]
                        reason = f"timed out: the match ran for more than {self.match_timeout:g} s"
                        yield from self._split_or_fail(config, batch, reason, queue)
        finally:
            for ref in in_flight:
                ray.cancel(ref, force=True)
            if started_here:
                ray.shutdown()

    @staticmethod
    def _split_or_fail(config: TournamentConfig, batch: list[Match], reason: str,
                       queue: deque[list[Match]]) -> Generator[MatchRecord, None, None]:
        """Retry a failed batch's matches one by one; a single match that failed is recorded as failed."""
        if len(batch) > 1:
            queue.extendleft([match] for match in reversed(batch))
            return
        yield failed_record(config, batch[0], reason)


def _batches(matches: Sequence[Match], rounds_per_task: int, slots: int) -> list[list[Match]]:
    """Consecutive matches in tasks of about ``rounds_per_task`` rounds, and at least 4 tasks per CPU."""
    total = sum(m.rounds for m in matches)
    target = max(1, min(rounds_per_task, math.ceil(total / (4 * slots))))
    batches: list[list[Match]] = []
    current: list[Match] = []
    rounds = 0
    for match in matches:
        current.append(match)
        rounds += match.rounds
        if rounds >= target:
            batches.append(current)
            current, rounds = [], 0
    if current:
        batches.append(current)
    return batches


def _sources(config: TournamentConfig) -> dict[str, str]:
    """The text of each file bot, by spec, to be shipped to the cluster once."""
    sources: dict[str, str] = {}
    for spec in config.bots:
        parts = _split_file_spec(spec)
        if parts is not None and Path(parts[0]).is_file():
            sources[spec] = Path(parts[0]).read_text()
    return sources


def _split_file_spec(spec: str) -> tuple[str, str] | None:
    """('path/to/file.py', ':Class') or ('path/to/file.py', '') for a file spec; None for other specs."""
    path, colon, name = spec.rpartition(":")
    if colon and path.endswith(".py"):
        return path, f":{name}"
    if spec.endswith(".py"):
        return spec, ""
    return None


def _play_batch(bundle: dict[str, Any], batch: list[Match]) -> list[MatchRecord]:
    """A Ray task: play ``batch`` with the shipped config and bot files."""
    config = TournamentConfig.from_dict(bundle["config"])
    aliases: dict[str, str] = {}
    for spec, source in bundle["sources"].items():
        path, class_part = _split_file_spec(spec) or (spec, "")
        digest = hashlib.sha256(source.encode()).hexdigest()[:16]
        local = Path(tempfile.gettempdir()) / "tankarena-bots" / digest / Path(path).name
        if not local.exists():
            local.parent.mkdir(parents=True, exist_ok=True)
            partial = local.with_suffix(f".{time.monotonic_ns()}.part")
            partial.write_text(source)
            partial.replace(local)
        aliases[spec] = f"{local}{class_part}"
    cache = BotCache(aliases, sandbox=bundle.get("sandbox", True))
    return [play_match(config, match, cache) for match in batch]


def _reason(exc: BaseException) -> str:
    """A Ray task failure, for people."""
    lines = str(exc).strip().splitlines()
    return f"ray task failed: {type(exc).__name__}: {lines[0] if lines else ''}".strip()
