"""Progress of a running tournament: rounds done, rounds per second, time left, failed matches."""

from __future__ import annotations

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
