"""The engine's turn pipeline against the specification's numbers, with tiny purpose-made bots."""

from __future__ import annotations

import math
import time

import pytest

from arena import Battle, BattleSettings, rules
from arena.scoring import RobotStatistics, placement, rank_results
from bots import AdvancedRobot, BotController, Robot, create_battle
from tests.arena.helpers import Duck, RobotDuck, run_turns


class Ahead100(Robot):
    def run(self):
        self.ahead(100)


class GunSpin(Robot):
    def run(self):
        self.turn_gun_right(360)
        type(self).done_at = self.get_time()


class Spin(AdvancedRobot):
    def run(self):
        self.set_turn_right(10000)
        self.set_max_velocity(5)
        self.ahead(10000)


class FireAlways(AdvancedRobot):
    def run(self):
        while True:
            self.set_fire(3)
            self.execute()


class WallCrasher(AdvancedRobot):
    def run(self):
        self.ahead(1000)


class RobotWallCrasher(Robot):
    def run(self):
        self.ahead(1000)


def velocities(snaps, index=0):
    return [s.robots[index].velocity for s in snaps[1:]]


def test_ahead_100_profile_in_the_engine():
    snaps = run_turns([Ahead100, Duck], [(100, 100, 90), (600, 400, 0)], 20)
    assert velocities(snaps)[:18] == [1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8, 8, 8, 8, 7, 5, 3, 1]
    assert snaps[18].robots[0].x == pytest.approx(200.0)


def test_turn_gun_right_360_takes_19_turns():
    snaps = run_turns([GunSpin, Duck], [(100, 100, 0), (600, 400, 0)], 25)
    headings = [math.degrees(s.robots[0].gun_heading) for s in snaps]
    assert headings[1] == pytest.approx(20.0)
    steps = [s.time for s in snaps if s.time > 0 and snaps[s.time - 1].robots[0].gun_heading
             != s.robots[0].gun_heading]
    assert len(steps) == 19


def test_spinbot_turn_rate_uses_the_previous_velocity():
    snaps = run_turns([Spin, Duck], [(300, 300, 90), (700, 500, 0)], 10)
    headings = [s.robots[0].heading for s in snaps]
    deltas = [round(math.degrees(b - a), 6) for a, b in zip(headings, headings[1:], strict=False)]
    assert deltas[:7] == [10.0, 9.25, 8.5, 7.75, 7.0, 6.25, 6.25]


def test_first_shot_at_turn_31_and_heat_timing():
    snaps = run_turns([FireAlways, Duck], [(100, 300, 90), (700, 300, 0)], 50)
    energies = [s.robots[0].energy for s in snaps]
    first = next(i for i, e in enumerate(energies) if e < 100)
    assert first == 31
    assert energies[31] == pytest.approx(97.0)
    assert snaps[30].robots[0].gun_heat == 0.0
    assert snaps[31].robots[0].gun_heat == pytest.approx(1.5)
    bullet = snaps[31].bullets[0]
    assert bullet.x - 100 == pytest.approx(11.0)


def test_power_3_hit_gives_shooter_9_and_costs_victim_16():
    snaps = run_turns([FireAlways, Duck], [(100, 300, 90), (250, 300, 0)], 60)
    hit_turn = next(s.time for s in snaps if s.robots[1].energy < 100)
    assert snaps[hit_turn].robots[1].energy == pytest.approx(84.0)
    assert snaps[hit_turn].robots[0].energy == pytest.approx(100 - 3 + 9)


def test_advanced_robot_takes_wall_damage_and_robot_does_not():
    snaps = run_turns([WallCrasher, RobotWallCrasher], [(400, 300, 0), (200, 300, 180)], 60)
    assert snaps[-1].robots[0].energy == pytest.approx(97.0)
    assert snaps[-1].robots[0].y == 600 - 18
    assert snaps[-1].robots[1].energy == 100.0
    assert snaps[-1].robots[1].y == 18


class Rammer(Robot):
    def run(self):
        while True:
            self.ahead(100)


def test_ramming_costs_both_0_6_and_reverts_the_rammer():
    battle = create_battle([Rammer, Duck], BattleSettings(num_rounds=1, turn_time_limit=None), seed=3,
                           positions=[(200, 300, 90), (300, 300, 0)])
    snaps = []
    battle.add_observer(snaps.append)
    battle.start_round()
    while battle.time < 40:
        battle.step()
    hits = [s for s in snaps if s.robots[1].energy < 100]
    first = hits[0]
    assert first.robots[1].energy == pytest.approx(99.4)
    assert first.robots[0].energy == pytest.approx(99.4)
    assert first.robots[0].x < 300 - 36 + 1e-9
    assert battle.robots[0].stats.ram_damage == pytest.approx(1.2 * len({s.robots[1].energy for s in hits}))


def test_spinbot_beats_sitting_duck_with_robocode_score():
    results = create_battle([Spin, FireAlways], BattleSettings(num_rounds=1), seed=5).run()
    assert results.rounds[0].winner is not None
    duck = create_battle([FireAlways, Duck], BattleSettings(num_rounds=2), seed=2,
                         positions=[(100, 300, 90), (400, 300, 0)]).run()
    top = duck.robots[0]
    assert top.name == "FireAlways"
    # per round: 50 survival + 10 last survivor + 100 bullet damage + 20 kill bonus
    assert (top.survival, top.last_survivor_bonus, top.bullet_damage, top.bullet_kill_bonus) == (
        100, 20, pytest.approx(200), pytest.approx(40))
    assert top.firsts == 2 and duck.robots[1].seconds == 2


def test_same_seed_same_battle_turn_for_turn():
    def trace(seed):
        battle = create_battle([Spin, FireAlways, Rammer], BattleSettings(num_rounds=2, turn_time_limit=None),
                               seed=seed)
        snaps = []
        battle.add_observer(snaps.append)
        battle.run()
        return snaps
    first, second, other = trace(11), trace(11), trace(12)
    assert first == second
    assert first != other


def test_ties_take_the_last_place_of_the_tie():
    a, b, c = RobotStatistics("a", 3), RobotStatistics("b", 3), RobotStatistics("c", 3)
    a.totals["survival"] = b.totals["survival"] = 100
    c.totals["survival"] = 50
    ranked = rank_results([a, b, c])
    assert [r.rank for r in ranked] == [2, 2, 3]
    assert [placement(n) for n in (1, 2, 3, 4, 11, 12, 21, 22)] == [
        "1st", "2nd", "3rd", "4th", "11th", "12th", "21st", "22nd"]


def test_results_table_format():
    results = create_battle([FireAlways, Duck], BattleSettings(num_rounds=1), seed=2,
                            positions=[(100, 300, 90), (400, 300, 0)]).run()
    lines = results.table().splitlines()
    assert lines[0] == "Results for 1 round"  # as Robocode words it
    assert lines[2] == "1st: FireAlways\t180 (100%)\t50\t10\t100\t20\t0\t0\t1\t0\t0\t"
    assert lines[3].startswith("2nd: Duck\t0 (0%)\t")


class Raiser(AdvancedRobot):
    def run(self):
        self.ahead(50)
        raise RuntimeError("boom")


class Looper(AdvancedRobot):
    def run(self):
        self.execute()
        while True:
            pass


class Thinker(AdvancedRobot):
    """Uses 50 ms of CPU time every turn."""

    def run(self):
        while True:
            start = time.thread_time()
            while time.thread_time() - start < 0.05:
                pass
            self.execute()


def test_an_exception_disables_the_bot_and_the_battle_goes_on():
    results = create_battle([Raiser, Duck], BattleSettings(num_rounds=2), seed=1).run()
    assert len(results.rounds) == 2
    assert [f.reason for f in results.faults] == ["exception", "exception"]
    assert "RuntimeError: boom" in results.faults[0].detail
    # disabled at energy 0, the raiser is killed by the first inactivity zap
    assert [r.winner for r in results.rounds] == ["Duck", "Duck"]


def test_an_endless_loop_is_stopped_within_about_a_second():
    start = time.process_time()  # CPU time: the watchdog counts the bot's CPU time, so a busy machine changes nothing
    results = create_battle([Looper, Duck], BattleSettings(num_rounds=1, hang_timeout=0.3), seed=1).run()
    assert time.process_time() - start < 3
    assert results.faults[0].reason == "hang"
    assert results.rounds[0].winner == "Duck"


def test_a_slow_bot_skips_turns_and_is_halted_after_30():
    battle = create_battle([Thinker, Duck], BattleSettings(num_rounds=1, turn_time_limit=0.01), seed=1)
    results = battle.run()
    assert [f.reason for f in results.faults] == ["skipped-turns"]
    assert results.robots[0].name == "Duck"
    thinker = next(r for r in results.robots if r.name == "Thinker")
    assert thinker.skipped_turns > rules.MAX_SKIPPED_TURNS
    assert results.to_dict()["robots"][1]["skipped_turns"] == thinker.skipped_turns
    assert results.skipped_turns_line() == f"Skipped turns: Thinker {thinker.skipped_turns}"
    assert "Skipped" not in results.table()  # Robocode's results file keeps its columns


class NaNBot(AdvancedRobot):
    def run(self):
        while True:
            self.set_ahead(float("nan"))
            self.set_max_velocity(float("nan"))
            self.set_turn_right(float("nan"))
            self.set_fire(float("nan"))
            self.execute()


def test_nan_commands_are_ignored():
    snaps = run_turns([NaNBot, Duck], [(300, 300, 0), (600, 300, 0)], 40)
    assert all(s.robots[0].x == 300 and s.robots[0].energy == 100 for s in snaps)


def test_bad_settings_are_refused_with_a_message():
    with pytest.raises(ValueError, match="width must be between 400 and 5000"):
        BattleSettings(width=300)
    with pytest.raises(ValueError, match="at least one round"):
        BattleSettings(num_rounds=0)
    with pytest.raises(ValueError, match="at least one robot"):
        Battle(BattleSettings(), [])
    for bad in (float("nan"), -1.0, 0.0, float("inf")):
        with pytest.raises(ValueError, match="hang timeout must be a positive number"):
            BattleSettings(hang_timeout=bad)
        with pytest.raises(ValueError, match="turn time limit must be a positive number"):
            BattleSettings(turn_time_limit=bad)
    with pytest.raises(ValueError, match="at least one turn"):
        BattleSettings(max_turns_per_round=0)


def test_melee_of_five_gives_placements_and_survival():
    results = create_battle([FireAlways, Spin, Rammer, Duck, RobotDuck], BattleSettings(num_rounds=2), seed=4).run()
    assert len(results.robots) == 5
    # FireAlways empties its own energy first and the inactivity zap then kills the rest; robots that die
    # in the same turn as the last others each count a 1st, as in Robocode
    by_name = {r.name: r for r in results.robots}
    assert by_name["FireAlways"].firsts == 0 and by_name["FireAlways"].survival == 0
    assert sum(r.firsts for r in results.robots) >= 2
    assert all(r.survival % 50 == 0 for r in results.robots)
    assert all(r.winner is None for r in results.rounds)


def test_duplicate_names_get_robocode_suffixes():
    battle = Battle(BattleSettings(num_rounds=1), [BotController(Duck), BotController(Duck)])
    assert battle.names == ["Duck (1)", "Duck (2)"]


class Driver(AdvancedRobot):
    def run(self):
        self.ahead(400)


def test_obstacles_stop_robots_bullets_and_radar():
    wall = [(380.0, 200.0), (420.0, 200.0), (420.0, 400.0), (380.0, 400.0)]
    battle = create_battle([Driver, FireAlways], BattleSettings(num_rounds=1, turn_time_limit=None), seed=1,
                           positions=[(200, 300, 90), (600, 300, 270)], obstacles=[wall])
    snaps = []
    battle.add_observer(snaps.append)
    battle.start_round()
    while battle.time < 80:
        battle.step()
    driver, shooter = snaps[-1].robots
    assert driver.x <= 380 - 18 + 8  # stopped in front of the obstacle, not through it
    assert driver.velocity == 0
    assert shooter.energy < 100  # the shooter fired ...
    assert driver.energy < 100  # ... and the driver, an AdvancedRobot, took damage from the obstacle
    assert all(b.x >= 420 - 1e-6 for s in snaps for b in s.bullets)  # no bullet got past the obstacle
    assert snaps[-1].obstacles == (tuple(wall),)


def test_the_victory_lap_can_be_skipped_for_training():
    full = create_battle([FireAlways, Duck], BattleSettings(num_rounds=1), seed=2,
                         positions=[(100, 300, 90), (250, 300, 0)]).run()
    short = create_battle([FireAlways, Duck], BattleSettings(num_rounds=1, victory_lap_turns=0), seed=2,
                          positions=[(100, 300, 90), (250, 300, 0)]).run()
    assert full.rounds[0].turns == short.rounds[0].turns + rules.TURNS_AFTER_ROUND_END
    assert full.robots == short.robots  # the same scores and placings
    with pytest.raises(ValueError, match="victory lap"):
        BattleSettings(victory_lap_turns=200)


class _Spray(AdvancedRobot):
    """Fires the weakest bullet every turn its gun allows, sweeping the gun."""

    def run(self) -> None:
        while True:
            self.set_turn_gun_right(7)
            self.set_fire(0.1)
            self.execute()


def test_more_than_1024_bullets_in_flight_are_handled():
    settings = BattleSettings(width=5000, height=5000, num_rounds=1, gun_cooling_rate=10.0, turn_time_limit=None,
                              max_turns_per_round=40)
    battle = create_battle([_Spray] * 30, settings, seed=5)
    in_flight: list[int] = []
    battle.add_observer(lambda snapshot: in_flight.append(len(snapshot.bullets)))
    results = battle.run()
    assert not results.faults and results.rounds[0].turns == 40
    assert max(in_flight) > 1024
