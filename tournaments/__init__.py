"""Tournaments: thousands of headless rounds, in parallel, resumable, summarised and rated.

>>> from tournaments import TournamentConfig, run_tournament                          # doctest: +SKIP
>>> summary = run_tournament(TournamentConfig(("SpinBot", "Walls"), rounds=20), Path("out"))  # doctest: +SKIP
"""

from tournaments.config import MODES, TournamentConfig
from tournaments.runner import RunOptions, run_tournament
from tournaments.summary import Summary, summarize

__all__ = ["MODES", "RunOptions", "Summary", "TournamentConfig", "run_tournament", "summarize"]
