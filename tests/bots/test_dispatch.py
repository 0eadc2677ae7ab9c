"""Robocode's event dispatch rules in the bot API: priorities, nesting, interruptible handlers, fire assist."""

from __future__ import annotations

import math

import pytest

from arena import BattleSettings
from bots import AdvancedRobot, Condition, Robot, create_battle
from tests.arena.helpers import Duck

LOG: dict[str, list] = {}
"""What the bots below record; class attributes would not do, as every battle gets a fresh bot class."""


def play(bots, positions, turns):
    battle = create_battle(bots, BattleSettings(num_rounds=1, turn_time_limit=None), seed=1, positions=positions)
    snaps = []
    battle.add_observer(snaps.append)
    battle.start_round()
    while battle.time < turns and not battle.round_over:
        battle.step()
    return battle, snaps


class Logger(Robot):
    """Looks along its radar line; on_scanned_robot calls scan(), which restarts it while the target is there."""

    def run(self):
        self.scan()
        while True:
            self.do_nothing()

    def on_scanned_robot(self, event):
        log = LOG.setdefault("logger", [])
        log.append(("scan-start", self.get_time()))
        self.scan()                  # the target is still on the line: the handler restarts, this one is cut
        log.append(("scan-end", self.get_time()))

    def on_status(self, event):
        if event.status.time in (1, 2):
            LOG.setdefault("logger", []).append(("status", event.status.time))


def test_scan_inside_on_scanned_robot_restarts_the_handler():
    LOG.clear()
    play([Logger, Duck], [(300, 300, 90), (500, 300, 0)], 12)
    kinds = [k for k, _ in LOG["logger"]]
    assert ("status", 1) in LOG["logger"] and ("status", 2) in LOG["logger"]
    assert [t for k, t in LOG["logger"] if k == "scan-start"] == list(range(1, 13))
    assert "scan-end" not in kinds  # each restart aborts the old handler before its last line


class Priorities(AdvancedRobot):
    def run(self):
        self.order = LOG.setdefault("order", [])
        self.add_custom_event(Condition("always", priority=80, test=lambda: self.get_time() == 3))
        while True:
            self.set_turn_radar_right(45)
            self.execute()

    def on_custom_event(self, event):
        LOG["order"].append(("custom", event.condition.name, self.get_time()))

    def on_scanned_robot(self, event):
        LOG["order"].append(("scanned", event.name, self.get_time()))

    def on_status(self, event):
        if event.status.time == 3:
            LOG.setdefault("order", []).append(("status", None, 3))


def test_higher_priority_first_within_a_turn():
    LOG.clear()
    play([Priorities, Duck], [(300, 300, 90), (500, 300, 0)], 6)
    at_three = [kind for kind, _, time in LOG["order"] if time == 3]
    assert at_three[:2] == ["status", "custom"]  # status 99 before custom 80 before scanned 10


class Nested(AdvancedRobot):
    def run(self):
        self.trace = LOG.setdefault("trace", [])
        self.set_turn_radar_right(1e9)
        self.ahead(10_000)

    def on_scanned_robot(self, event):
        self.trace.append("scan-in")
        self.ahead(50)               # while this runs, a higher-priority HitWallEvent nests inside
        self.trace.append("scan-out")

    def on_hit_wall(self, event):
        self.trace.append("wall")


def test_a_higher_priority_event_nests_inside_a_running_handler():
    LOG.clear()
    play([Nested, Duck], [(100, 560, 0), (100, 300, 0)], 60)
    trace = LOG["trace"]
    assert "wall" in trace
    first_wall = trace.index("wall")
    assert trace[first_wall - 1] == "scan-in"   # it arrived while on_scanned_robot was blocked in ahead(50)


class Assisted(Robot):
    def run(self):
        while True:
            self.turn_gun_right(10)

    def on_scanned_robot(self, event):
        self.fire(3)


def test_fire_assist_aims_a_robot_bullet_at_the_scanned_centre():
    _, snaps = play([Assisted, Duck], [(300, 300, 0), (500, 420, 0)], 80)
    fired = [b for s in snaps for b in s.bullets if b.owner == 0]
    assert fired
    exact = math.atan2(500 - 300, 420 - 300)
    assert fired[0].heading == pytest.approx(exact, abs=1e-9)


class FireAt(AdvancedRobot):
    def run(self):
        while True:
            self.set_fire(1)
            self.execute()


def test_bullets_that_meet_destroy_each_other():
    # two shots cross at right angles; head-on shots on one line pass each other, as in Robocode
    _, snaps = play([FireAt, FireAt], [(200, 300, 90), (400, 100, 0)], 60)
    states = {b.state for s in snaps for b in s.bullets}
    assert "hit_bullet" in states
    assert snaps[-1].robots[0].energy == snaps[-1].robots[1].energy  # nobody was hit
