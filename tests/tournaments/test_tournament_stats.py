"""APS, win share, survival and Wilson intervals against hand-computed examples."""

from __future__ import annotations

import pytest

from arena import RobotResult
from tournaments import TournamentConfig, summarize
from tournaments.record import MatchRecord
from tournaments.schedule import schedule
from tournaments.stats import pairing_win, percentage_score, wilson_interval


def test_wilson_interval_matches_hand_computed_values() -> None:
    # 8 of 10, z = 1.959964: centre 0.992073, spread 0.313617, denominator 1.384146
    low, high = wilson_interval(8, 10)
    assert low == pytest.approx(0.490162, abs=1e-6)
    assert high == pytest.approx(0.943318, abs=1e-6)
    # none of 10: the upper end is 2 * (z^2 / 20) / (1 + z^2 / 10)
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.277533), abs=1e-6)
    assert wilson_interval(10, 10) == pytest.approx((0.722467, 1.0), abs=1e-6)
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_wilson_interval_refuses_impossible_counts() -> None:
    with pytest.raises(ValueError, match="cannot come from"):
        wilson_interval(11, 10)


def test_percentage_score_and_pairing_wins() -> None:
    assert percentage_score(300, 100) == 75.0
    assert percentage_score(0, 0) == 50.0
    assert [pairing_win(p) for p in (75.0, 50.0, 25.0)] == [1.0, 0.5, 0.0]


def _record(config: TournamentConfig, index: int, scores: list[float],
            winners: list[int | None]) -> MatchRecord:
    match = schedule(config)[index]
    totals = tuple(RobotResult(0, config.bots[b], s, 0, 0, s, 0, 0, 0, winners.count(i), 0, 0)
                   for i, (b, s) in enumerate(zip(match.bots, scores, strict=True)))
    per_round = tuple(tuple(s / len(winners) for s in scores) for _ in winners)
    return MatchRecord(index, tuple(config.bots[i] for i in match.bots), match.seed, match.first_round,
                       match.rounds, "ok", winners=tuple(winners), turns=(100,) * len(winners),
                       scores=per_round, totals=totals)


def test_round_robin_aps_win_share_and_survival_by_hand() -> None:
    config = TournamentConfig(("A", "B", "C"), rounds=4, rounds_per_match=4)
    # the pairings are (A, B), (A, C), (B, C), one match each
    records = [_record(config, 0, [300, 100], [0, 0, 0, 1]),      # A 75% of A-B, wins 3 of 4
               _record(config, 1, [100, 300], [1, 1, 1, None]),   # A 25% of A-C, C wins 3, one draw
               _record(config, 2, [200, 200], [0, 1, 0, 1])]      # B-C drawn, 2 rounds each
    rows = {row.bot: row for row in summarize(config, records).rows}
    assert [rows[b].aps for b in "ABC"] == [50.0, 37.5, 62.5]         # (75+25)/2, (25+50)/2, (75+50)/2
    assert [rows[b].win_share for b in "ABC"] == [50.0, 25.0, 75.0]   # pairings won, a draw counts half
    assert [rows[b].survival for b in "ABC"] == [37.5, 37.5, 62.5]    # (3/4+0/4)/2, (1/4+2/4)/2, (3/4+2/4)/2
    assert rows["A"].wins == 3 and rows["A"].rounds == 8
    assert (rows["A"].win_low, rows["A"].win_high) == pytest.approx(wilson_interval(3, 8))
    assert [row.bot for row in summarize(config, records).rows] == ["C", "A", "B"]


def test_melee_aps_counts_every_two_bots_of_a_battle_as_a_pairing() -> None:
    config = TournamentConfig(("A", "B", "C"), mode="melee", rounds=2, rounds_per_match=2)
    summary = summarize(config, [_record(config, 0, [300, 100, 100], [0, 1])])
    rows = {row.bot: row for row in summary.rows}
    assert [rows[b].aps for b in "ABC"] == [75.0, 37.5, 37.5]     # A-B 75, A-C 75, B-C 50
    assert summary.cell("B", "A").wins == 1 and summary.cell("B", "A").losses == 1


def test_summary_refuses_records_of_another_tournament() -> None:
    config = TournamentConfig(("A", "B"), rounds=2)
    other = TournamentConfig(("A", "B"), rounds=2, seed=99)
    with pytest.raises(ValueError, match="not a match of this tournament"):
        summarize(config, [_record(other, 0, [1, 1], [0, 1])])
