"""JuniorRobot and sentry robots (BorderSentry): their own rules, and win shares against the real Robocode's.

The turn-by-turn checks against the real engine are the trace fixtures ``MyFirstJuniorRobot``,
``MyFirstJuniorRobotVsFire`` and ``BorderGuard`` in ``tests/fixtures/robocode`` (tests/conformance).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from arena import BattleSettings
from bots import AdvancedRobot, BorderSentry, JuniorRobot, create_battle

SHARES = json.loads((Path(__file__).resolve().parents[1] / "fixtures" / "win_shares" /
                     "junior_and_sentry.json").read_text())


class Sitter(AdvancedRobot):
    def run(self) -> None:
        while True:
            self.execute()


class Sentry(BorderSentry, AdvancedRobot):
    """Sits in the border and fires power 3 east, every time the gun is cool."""

    def run(self) -> None:
        while True:
            self.set_fire(3)
            self.execute()


class Fields(JuniorRobot):
    seen: list = []

    def run(self) -> None:
        self.turn_gun_to(90)
        type(self).seen.append((self.energy, self.robot_x, self.robot_y, self.heading, self.gun_heading,
                                self.gun_bearing, self.field_width, self.others))
        self.do_nothing(3)

    def on_scanned_robot(self) -> None:
        type(self).seen.append(("scan", self.scanned_distance, self.scanned_angle, self.scanned_bearing))


def play(bots: list, positions: list, turns: int = 200, **settings: object):
    battle = create_battle(bots, BattleSettings(num_rounds=1, turn_time_limit=None, max_turns_per_round=turns,
                                                **settings), seed=3, positions=positions)
    return battle, battle.run()


def test_junior_fields_are_whole_numbers_rounded_as_java_and_scans_fill_the_scan_fields() -> None:
    battle, _ = play([Fields, Sitter], [(100.4, 200.6, 0), (500, 200, 0)], turns=40)
    seen = battle.robots[0].controller._round_class.seen
    energy, x, y, heading, gun_heading, gun_bearing, width, others = seen[1] if seen[0][0] == "scan" else seen[0]
    assert (energy, x, y, heading, gun_heading, width, others) == (100, 100, 201, 0, 90, 800, 1)
    assert gun_bearing == 2  # Robocode normalises 90 - 0 degrees with the radian function: 90 - 14 * 2 pi
    scans = [s for s in seen if s[0] == "scan"]
    assert scans and scans[0][1:] == (400, 90, 90)


def test_a_sentry_starts_with_500_energy_scores_nothing_and_hurts_only_in_the_border() -> None:
    battle, results = play([Sentry, Sitter], [(50, 300, 90), (400, 300, 0)], turns=150)
    sentry, sitter = battle.robots
    assert sentry.sentry and not sitter.sentry
    assert sitter.energy == 100  # the sitter is in the safe zone: the sentry's hits do no damage there
    by_name = {r.name: r for r in results.robots}
    assert by_name["Sentry"].total_score == 0
    battle, results = play([Sentry, Sitter], [(50, 300, 90), (150, 300, 0)], turns=150, sentry_border_size=200)
    assert battle.robots[1].energy < 100  # in a 200-pixel border the same shots hurt
    assert {r.name: r for r in results.robots}["Sentry"].total_score == 0


def test_a_sentry_cannot_enter_the_safe_zone_and_others_see_it_as_one() -> None:
    class Driver(BorderSentry, AdvancedRobot):
        def run(self) -> None:
            self.ahead(500)

    battle, _ = play([Driver, Sitter], [(50, 300, 90), (400, 500, 0)], turns=100)
    assert battle.robots[0].x == 100 - 18  # stopped with its box at the border's inner edge (RobotPeer's minX)
    assert battle.robots[0].alive and battle.round_results[0].winner == "Sitter"  # one ordinary robot: it wins


@pytest.mark.parametrize("battle_name", sorted(SHARES["battles"]))
def test_win_shares_match_the_real_robocode(battle_name: str) -> None:
    reference = SHARES["battles"][battle_name]
    rounds = reference["rounds"]
    battle = create_battle(reference["robots"], BattleSettings(num_rounds=rounds, turn_time_limit=None), seed=5)
    firsts = {r.name: r.firsts for r in battle.run().robots}
    for name, theirs in reference["robocode_firsts"].items():
        share = theirs / rounds
        sigma = math.sqrt(max(share * (1 - share), 0.01) / rounds)
        assert abs(firsts[name] / rounds - share) <= 3 * sigma + 0.02, (name, firsts[name], theirs)
