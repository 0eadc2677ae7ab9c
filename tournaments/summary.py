"""From match records to what people read: per-bot rows (APS, win share, survival, score, win rate, rating)
and the pairing matrix, in one pass over the records, so a tournament of millions of rounds fits in memory.

APS is RoboRumble's: a bot's percentage of the score in each pairing, averaged over its pairings. In a melee
every two bots of a battle form a pairing, as in RoboRumble's melee. Survival is the share of a pairing's
rounds the bot won (was the last survivor), averaged over its pairings; win rate is the same pooled over all
its rounds, with a 95% Wilson interval.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from typing import Any

from arena.scoring import SCORE_COLUMNS
from tournaments.config import TournamentConfig
from tournaments.ratings import Ratings
from tournaments.record import TOTALS_COLUMNS, MatchRecord
from tournaments.schedule import schedule
from tournaments.stats import average_percentage_score, pairing_win, percentage_score, wilson_interval

DIGITS = 6
"""Floats in the summary are rounded to this many decimals."""


@dataclass(frozen=True, slots=True)
class BotRow:
    """One bot's line of the ranking."""

    rank: int
    bot: str
    aps: float
    """Average percentage score over pairings (0-100)."""
    win_share: float
    """Share of pairings won on percentage score (a drawn pairing counts half), 0-100."""
    survival: float
    """Share of rounds won (last survivor), per pairing, averaged over pairings (0-100)."""
    rating: float
    """openskill ordinal (mu - 3 sigma), the conservative skill estimate."""
    rating_mu: float
    rating_sigma: float
    rounds: int
    wins: int
    win_rate: float
    win_low: float
    """Lower end of the 95% Wilson interval of the win rate."""
    win_high: float
    score: float
    """Total Robocode score over the tournament; the components follow."""
    survival_score: float
    last_survivor_bonus: float
    bullet_damage: float
    bullet_kill_bonus: float
    ram_damage: float
    ram_kill_bonus: float
    firsts: int
    seconds: int
    thirds: int
    skipped_turns: int
    """Turns the bot skipped for thinking longer than the turn time limit (its CPU time), over all its matches."""
    pairings: int
    faults: dict[str, int]
    """Faults of this bot by reason ('exception', 'hang', 'skipped-turns')."""
    failed_matches: int


@dataclass(frozen=True, slots=True)
class PairingCell:
    """How ``bot`` fared against ``opponent`` (the matrix has both directions)."""

    bot: str
    opponent: str
    rounds: int
    percent: float
    """``bot``'s percentage of the pair's score."""
    wins: int
    losses: int
    """Rounds ``opponent`` won (in a melee: rounds won by the opponent while both played)."""
    win_low: float
    win_high: float
    """95% Wilson interval of ``bot``'s round-win rate against ``opponent``."""


@dataclass(frozen=True, slots=True)
class Failure:
    """A match that could not be played, and why."""

    match: int
    bots: tuple[str, ...]
    error: str


@dataclass(frozen=True, slots=True)
class Summary:
    """The results of a tournament (complete or not)."""

    config: TournamentConfig
    scheduled_matches: int
    played_matches: int
    failures: tuple[Failure, ...]
    scheduled_rounds: int
    played_rounds: int
    rows: tuple[BotRow, ...]
    cells: tuple[PairingCell, ...]
    match_seconds: float = field(default=0.0, compare=False)
    """Seconds spent in matches (the sum over workers): the only part that depends on the machine."""
    _by_pair: dict[tuple[str, str], PairingCell] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_by_pair", {(c.bot, c.opponent): c for c in self.cells})

    @property
    def complete(self) -> bool:
        """Every scheduled match has a record."""
        return self.played_matches + len(self.failures) == self.scheduled_matches

    def cell(self, bot: str, opponent: str) -> PairingCell | None:
        """``bot`` against ``opponent``, or None if they never met."""
        return self._by_pair.get((bot, opponent))

    def to_dict(self) -> dict[str, Any]:
        """summary.json's content: deterministic except for ``timing``."""
        return {
            "tournament": self.config.to_dict(),
            "matches": {"scheduled": self.scheduled_matches, "played": self.played_matches,
                        "failed": len(self.failures),
                        "missing": self.scheduled_matches - self.played_matches - len(self.failures)},
            "rounds": {"scheduled": self.scheduled_rounds, "played": self.played_rounds},
            "ranking": [_rounded(asdict(row)) for row in self.rows],
            "pairings": [_rounded(asdict(cell)) for cell in self.cells],
            "failures": [{"match": f.match, "bots": list(f.bots), "error": f.error} for f in self.failures],
            "timing": {"match_seconds": round(self.match_seconds, 3)},
        }


class _BotTally:
    def __init__(self) -> None:
        self.totals = dict.fromkeys(TOTALS_COLUMNS, 0.0)
        self.rounds = 0
        self.wins = 0
        self.faults: dict[str, int] = {}
        self.failed_matches = 0


class _PairTally:
    def __init__(self) -> None:
        self.rounds = 0
        self.score = [0.0, 0.0]
        self.wins = [0, 0]


def summarize(config: TournamentConfig, records: Iterable[MatchRecord]) -> Summary:
    """The summary of ``records`` (the latest record of each match, in match order)."""
    matches = schedule(config)
    bots = config.bots
    position = {bot: i for i, bot in enumerate(bots)}
    tallies = [_BotTally() for _ in bots]
    pairs: dict[tuple[int, int], _PairTally] = {}
    ratings = Ratings(bots)
    failures: list[Failure] = []
    played = played_rounds = 0
    seconds = 0.0
    for record in records:
        if not 0 <= record.match < len(matches) or record.seed != matches[record.match].seed:
            raise ValueError(f"match {record.match} (seed {record.seed}) is not a match of this tournament")
        seconds += record.elapsed
        members = [position[b] for b in record.bots]
        if not record.ok:
            failures.append(Failure(record.match, record.bots, record.error or "unknown"))
            for member in members:
                tallies[member].failed_matches += 1
            continue
        played += 1
        played_rounds += len(record.winners)
        for slot, member in enumerate(members):
            tally = tallies[member]
            for column in TOTALS_COLUMNS:
                tally.totals[column] += getattr(record.totals[slot], column)
            tally.rounds += len(record.winners)
            tally.wins += sum(1 for w in record.winners if w == slot)
        for fault in record.faults:
            counts = tallies[members[fault.bot]].faults
            counts[fault.reason] = counts.get(fault.reason, 0) + 1
        for (slot_a, a), (slot_b, b) in itertools.combinations(enumerate(members), 2):
            key, flip = ((a, b), False) if a < b else ((b, a), True)
            pair = pairs.setdefault(key, _PairTally())
            first, second = (slot_b, slot_a) if flip else (slot_a, slot_b)
            pair.rounds += len(record.winners)
            pair.score[0] += record.totals[first].total_score
            pair.score[1] += record.totals[second].total_score
            pair.wins[0] += sum(1 for w in record.winners if w == first)
            pair.wins[1] += sum(1 for w in record.winners if w == second)
        for round_scores in record.scores:
            ratings.play(members, round_scores)
    cells = _cells(bots, pairs)
    rows = _rows(bots, tallies, cells, ratings)
    return Summary(config, len(matches), played, tuple(failures), sum(m.rounds for m in matches),
                   played_rounds, rows, cells, seconds)


def _cells(bots: tuple[str, ...], pairs: dict[tuple[int, int], _PairTally]) -> tuple[PairingCell, ...]:
    cells: list[PairingCell] = []
    for (a, b), pair in sorted(pairs.items()):
        for me, other, side in ((a, b, 0), (b, a, 1)):
            low, high = wilson_interval(pair.wins[side], pair.rounds)
            cells.append(PairingCell(bots[me], bots[other], pair.rounds,
                                     percentage_score(pair.score[side], pair.score[1 - side]),
                                     pair.wins[side], pair.wins[1 - side], low, high))
    return tuple(cells)


def _rows(bots: tuple[str, ...], tallies: list[_BotTally], cells: tuple[PairingCell, ...],
          ratings: Ratings) -> tuple[BotRow, ...]:
    unranked = []
    for index, bot in enumerate(bots):
        tally = tallies[index]
        mine = [c for c in cells if c.bot == bot and c.rounds > 0]
        low, high = wilson_interval(tally.wins, tally.rounds)
        rating = ratings.get(index)
        totals = tally.totals
        unranked.append(dict(
            bot=bot, aps=average_percentage_score(c.percent for c in mine),
            win_share=100 * average_percentage_score(pairing_win(c.percent) for c in mine),
            survival=average_percentage_score(100 * c.wins / c.rounds for c in mine),
            rating=rating.ordinal, rating_mu=rating.mu, rating_sigma=rating.sigma,
            rounds=tally.rounds, wins=tally.wins, win_rate=tally.wins / tally.rounds if tally.rounds else 0.0,
            win_low=low, win_high=high, score=totals["total_score"], survival_score=totals["survival"],
            **{c: totals[c] for c in SCORE_COLUMNS if c != "survival"},
            firsts=int(totals["firsts"]), seconds=int(totals["seconds"]), thirds=int(totals["thirds"]),
            skipped_turns=int(totals["skipped_turns"]), pairings=len(mine), faults=dict(sorted(tally.faults.items())),
            failed_matches=tally.failed_matches))
    unranked.sort(key=lambda row: (row["rounds"] == 0, -row["aps"], -row["rating"], row["bot"]))
    return tuple(BotRow(rank=rank, **row) for rank, row in enumerate(unranked, start=1))


def _rounded(data: dict[str, Any]) -> dict[str, Any]:
    return {key: round(value, DIGITS) if isinstance(value, float) else value for key, value in data.items()}
