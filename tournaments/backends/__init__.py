"""Where matches run: here (serial), in worker processes on this machine, or on a Ray cluster."""

from __future__ import annotations

from collections.abc import Generator, Sequence
from typing import Literal, Protocol

from tournaments.config import TournamentConfig
from tournaments.record import MatchRecord
from tournaments.schedule import Match

BackendName = Literal["serial", "process", "ray"]
BACKENDS: tuple[BackendName, ...] = ("serial", "process", "ray")


class Backend(Protocol):
    """Runs matches and yields each one's record as it finishes, in any order; closing it stops the work."""

    def run(self, config: TournamentConfig, matches: Sequence[Match]) -> Generator[MatchRecord, None, None]:
        """Play ``matches``; each yields exactly one record (a failed one if it could not be played)."""
        ...
