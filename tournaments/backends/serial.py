"""Every match in this process, one after another: simplest to debug, but a bot that exhausts memory or
crashes the interpreter takes the tournament with it (the process backend isolates them)."""

from __future__ import annotations

from collections.abc import Generator, Sequence

from tournaments.config import TournamentConfig
from tournaments.match import BotCache, play_match
from tournaments.record import MatchRecord
from tournaments.schedule import Match


class SerialBackend:
    """Plays the matches in the calling (main) thread."""

    def __init__(self, sandbox: bool = True) -> None:
        self.sandbox = sandbox

    def run(self, config: TournamentConfig, matches: Sequence[Match]) -> Generator[MatchRecord, None, None]:
        """Play each match in turn."""
        cache = BotCache(sandbox=self.sandbox)
        for match in matches:
            yield play_match(config, match, cache)
