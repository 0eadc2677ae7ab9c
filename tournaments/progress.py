"""Progress of a running tournament: rounds done, rounds per second, time left, failed matches."""

from __future__ import annotations

import sys
import time
from typing import Protocol

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    ProgressColumn,
    Task,
    TextColumn,
    TimeRemainingColumn,
)
from rich.text import Text

from tournaments.record import MatchRecord


class ProgressListener(Protocol):
    """Told when the tournament starts, as each match is stored, and when it stops."""

    def start(self, total_rounds: int, done_rounds: int) -> None:
        """The tournament has ``total_rounds``, ``done_rounds`` of them already stored."""
        ...

    def advance(self, record: MatchRecord) -> None:
        """A match was stored."""
        ...

    def stop(self) -> None:
        """No more matches will come."""
        ...


class NoProgress:
    """Shows nothing."""

    def start(self, total_rounds: int, done_rounds: int) -> None:
        """Nothing to show."""

    def advance(self, record: MatchRecord) -> None:
        """Nothing to show."""

    def stop(self) -> None:
        """Nothing to show."""


class ProgressLines:
    """A plain line on stderr every ``every`` seconds and at the end: for logs, where a bar cannot redraw."""

    def __init__(self, every: float = 30.0) -> None:
        self.every = every
        self.total = self.done = self.failed = 0
        self._started = self._last = 0.0
        self._done_at_start = 0

    def start(self, total_rounds: int, done_rounds: int) -> None:
        """Remember where the tournament starts from."""
        self.total, self.done, self._done_at_start = total_rounds, done_rounds, done_rounds
        self._started = self._last = time.monotonic()

    def advance(self, record: MatchRecord) -> None:
        """Count a stored match; print a line if it is time."""
        self.done += record.rounds
        self.failed += 0 if record.ok else 1
        if time.monotonic() - self._last >= self.every:
            self._print()

    def stop(self) -> None:
        """The last line."""
        if self.done > self._done_at_start:
            self._print()

    def _print(self) -> None:
        self._last = time.monotonic()
        elapsed = self._last - self._started
        rate = (self.done - self._done_at_start) / elapsed if elapsed > 0 else 0.0
        left = f", {(self.total - self.done) / rate:.0f} s left" if rate > 0 and self.done < self.total else ""
        failed = f", {self.failed} failed matches" if self.failed else ""
        print(f"rounds {self.done}/{self.total}, {rate:.1f} rounds/s{left}{failed}", file=sys.stderr, flush=True)


class ProgressBar:
    """A rich progress bar on stderr."""

    def __init__(self) -> None:
        self.failed = 0
        self._progress = Progress(TextColumn("rounds"), BarColumn(), MofNCompleteColumn(), _RateColumn(),
                                  TextColumn("left"), TimeRemainingColumn(),
                                  TextColumn("{task.fields[failed]}"), console=Console(stderr=True),
                                  speed_estimate_period=60.0)
        self._task = self._progress.add_task("tournament", total=None, failed="", start=False)

    def start(self, total_rounds: int, done_rounds: int) -> None:
        """Show the bar, already filled with the stored rounds."""
        self._progress.update(self._task, total=total_rounds, completed=done_rounds)
        self._progress.start_task(self._task)
        self._progress.start()

    def advance(self, record: MatchRecord) -> None:
        """Add a stored match's rounds."""
        if not record.ok:
            self.failed += 1
        self._progress.update(self._task, advance=record.rounds,
                              failed=f"{self.failed} failed" if self.failed else "")

    def stop(self) -> None:
        """Leave the bar as it ended."""
        self._progress.stop()


class _RateColumn(ProgressColumn):
    """Rounds per second over the last minute."""

    def render(self, task: Task) -> Text:
        speed = task.speed
        return Text("- rounds/s" if speed is None else f"{speed:.1f} rounds/s")
