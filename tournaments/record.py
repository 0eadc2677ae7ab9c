"""One finished (or failed) match as stored: one JSON line in ``matches.jsonl``."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

from arena import RobotResult
from arena.scoring import SCORE_COLUMNS

Status = Literal["ok", "failed"]

MAX_DETAIL_CHARS = 2000
"""A fault's traceback is cut to its end: enough to see the cause, small enough for millions of lines."""


TOTALS_COLUMNS = ("total_score", *SCORE_COLUMNS, "firsts", "seconds", "thirds", "skipped_turns")
"""The summed columns of the engine's per-bot results (``arena.RobotResult``)."""


@dataclass(frozen=True, slots=True)
class Fault:
    """A bot that raised, hung or skipped too many turns in a match (the match itself went on)."""

    bot: int
    """Index into the match's bots."""
    round: int
    """Round within the match."""
    time: int
    reason: str
    """'exception', 'hang' or 'skipped-turns', as the engine reports it."""
    detail: str


@dataclass(frozen=True, slots=True)
class MatchRecord:
    """One match's outcome: per-round winners, scores and turns, per-bot totals, faults, or why it failed."""

    match: int
    bots: tuple[str, ...]
    """The match's bots (specs), in battle order."""
    seed: int
    first_round: int
    rounds: int
    status: Status
    error: str | None = None
    """Why the match failed: a bot that cannot load, a worker out of memory, killed, or over its time."""
    winners: tuple[int | None, ...] = ()
    """Per round: index of the last survivor in ``bots``, or None when the last robots died together."""
    turns: tuple[int, ...] = ()
    scores: tuple[tuple[float, ...], ...] = ()
    """Per round, each bot's round score in ``bots`` order."""
    totals: tuple[RobotResult, ...] = ()
    """Each bot's results row for the match (score components and placings), in ``bots`` order."""
    faults: tuple[Fault, ...] = ()
    elapsed: float = 0.0
    """Seconds the match took (the only field that differs between two runs of the same tournament)."""

    @property
    def ok(self) -> bool:
        """The match was played to its end."""
        return self.status == "ok"

    @property
    def memory_exhausted(self) -> bool:
        """Something in the match ran out of memory: the worker that ran it should be replaced."""
        texts = [self.error or "", *(f.detail for f in self.faults)]
        return any("MemoryError" in text or "out of memory" in text for text in texts)

    def to_json(self) -> dict[str, Any]:
        """The record as plain JSON data (compact: totals and faults as lists)."""
        return {
            "match": self.match, "bots": list(self.bots), "seed": self.seed, "first_round": self.first_round,
            "rounds": self.rounds, "status": self.status, "error": self.error, "winners": list(self.winners),
            "turns": list(self.turns), "scores": [list(s) for s in self.scores],
            "totals": [t.to_dict() for t in self.totals],
            "faults": [{"bot": f.bot, "round": f.round, "time": f.time, "reason": f.reason,
                        "detail": f.detail} for f in self.faults],
            "elapsed": round(self.elapsed, 4),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> MatchRecord:
        """A record from :meth:`to_json` data."""
        return cls(
            match=data["match"], bots=tuple(data["bots"]), seed=data["seed"], first_round=data["first_round"],
            rounds=data["rounds"], status=data["status"], error=data["error"], winners=tuple(data["winners"]),
            turns=tuple(data["turns"]), scores=tuple(tuple(s) for s in data["scores"]),
            totals=tuple(RobotResult(**t) for t in data["totals"]),  # records before skipped_turns: 0
            faults=tuple(Fault(**f) for f in data["faults"]), elapsed=data.get("elapsed", 0.0))


def trim_detail(text: str) -> str:
    """The end of a long traceback."""
    text = text.strip()
    return text if len(text) <= MAX_DETAIL_CHARS else "..." + text[-MAX_DETAIL_CHARS:]
