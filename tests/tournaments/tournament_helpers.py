"""Helpers for the tournament tests: bot specs, a small and fast config, summaries to compare."""

from __future__ import annotations

from pathlib import Path

from tournaments import TournamentConfig

BOTS_FILE = Path(__file__).with_name("tournament_bots.py")


HEALTHY = ("SpinBot", "Fire", "TrackFire")
"""Built-in bots whose rounds on a small field are short."""


def spec(name: str) -> str:
    """The path spec of a broken test bot."""
    return f"{BOTS_FILE}:{name}"


def small_config(*bots: str, **overrides: object) -> TournamentConfig:
    """A quick tournament: a small field, one round per match, results independent of machine load."""
    settings: dict = {"rounds": 2, "rounds_per_match": 1, "seed": 7, "width": 400, "height": 400,
                      "turn_time_limit": None, **overrides}
    return TournamentConfig(bots, **settings)


def comparable(summary: dict) -> dict:
    """A summary.json without its timing, the only part that depends on the machine."""
    return {key: value for key, value in summary.items() if key != "timing"}
