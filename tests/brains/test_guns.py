"""The gun is a setting: head-on, linear and circular aiming, fixed or by-distance power, and the baselines.

The hit-rate tests play scripted battles in the real engine: a shooter that never moves (radar lock, tracking and
aiming from ``envs.macro``, power 3 whenever the gun is cool and on target) against a target that drives a
long straight line back and forth, or a circle. Every start is fixed, so every number is deterministic.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest

from arena import Battle, BattleSettings, Commands, InitialPosition, RobotKind, RobotStatics, rules
from arena.events import (
    BulletHitBulletEvent,
    BulletHitEvent,
    BulletMissedEvent,
    Event,
    RobotStatus,
    ScannedRobotEvent,
)
from bots import AdvancedRobot
from bots.battle import make_controllers
from brains.baselines import BASELINES, FIXED, RandomBrain, baseline_brain
from brains.lut import LookupTableBrain
from brains.pilot import STUDY_LAYOUT, Pilot, PilotSettings
from brains.specs import trained_pilot
from brains.train import TrainSettings, evaluate, train_lut
from envs import macro

# --- head-on aims where the target was seen ----------------------------------------------------------------------

MOVING = macro.EnemyTrack(x=500.0, y=400.0, heading=2.5, velocity=8.0, energy=80.0, time=40, turn_rate=0.05)
"""A target seen at (500, 400) from (100, 100), driving across the line of fire at full speed and turning."""


@pytest.mark.parametrize("now", [40, 41, 43])
def test_head_on_aims_at_the_last_scanned_position_of_a_moving_target(now: int) -> None:
    scanned = macro.bearing_to(100.0, 100.0, MOVING.x, MOVING.y)
    for power in (0.1, 2.0, 3.0):
        assert macro.aim(100.0, 100.0, MOVING, power, now, 800.0, 600.0, method="head-on") == scanned
    # the other guns lead the same target: the head-on gun is not merely what they all do
    for method in ("linear", "circular"):
        lead = macro.aim(100.0, 100.0, MOVING, 3.0, now, 800.0, 600.0, method=method)
        assert abs(rules.normal_relative_angle(lead - scanned)) > math.radians(3)


def test_the_default_fire_rule_turns_the_gun_to_the_scanned_point_and_fires_when_on_it() -> None:
    rule = macro.FireRule()
    assert rule.aim == "head-on"
    scanned = macro.bearing_to(100.0, 100.0, MOVING.x, MOVING.y)
    off = macro.orders(macro.Action.CLOCKWISE, 100.0, 100.0, 0.3, 0.0, 0.0, 0.0, 100.0, MOVING, MOVING.time,
                       800.0, 600.0, rule)
    assert off.gun_turn == pytest.approx(rules.normal_relative_angle(scanned - 0.0), abs=1e-12)
    assert off.fire_power is None  # cool gun, fresh scan, but pointing 53 degrees away
    on = macro.orders(macro.Action.CLOCKWISE, 100.0, 100.0, 0.3, scanned, 0.0, 0.0, 100.0, MOVING, MOVING.time,
                      800.0, 600.0, rule)
    assert on.gun_turn == pytest.approx(0.0, abs=1e-12)
    assert on.fire_power == 2.0  # 500 px away: beyond 300 px the power is 2
    hot = macro.orders(macro.Action.CLOCKWISE, 100.0, 100.0, 0.3, scanned, 0.0, 0.4, 100.0, MOVING, MOVING.time,
                       800.0, 600.0, rule)
    assert hot.fire_power is None
    leading = macro.orders(macro.Action.CLOCKWISE, 100.0, 100.0, 0.3, scanned, 0.0, 0.0, 100.0, MOVING,
                           MOVING.time, 800.0, 600.0, macro.FireRule(aim="linear"))
    assert abs(leading.gun_turn) > math.radians(3)  # the linear gun still has to lead


# --- hit rates in the real engine --------------------------------------------------------------------------------

SHOTS = 6
"""Shots per battle: 6 hits of power 3 (16 damage each) leave the 100-energy target alive, so every shot is fired."""


class Shooter:
    """A tank that never moves: radar locked, the gun aimed by ``method``, power 3 whenever cool and on target."""

    kind = RobotKind.ADVANCED

    def __init__(self, method: str, shots: int = SHOTS) -> None:
        self.method = method
        self.shots = shots
        self.name = f"Shooter-{method}"
        self.failure: str | None = None
        self.fired = self.hits = self.misses = 0
        self.enemy: macro.EnemyTrack | None = None
        self._commands = Commands()
        self._width = self._height = 1.0

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        self._commands = commands
        commands.adjust_gun_for_body_turn = True
        commands.adjust_radar_for_gun_turn = True
        commands.adjust_radar_for_body_turn = True
        commands.adjust_radar_for_body_turn_set = True
        self._width, self._height = statics.battle_field_width, statics.battle_field_height
        self.enemy = None
        self._order(status)

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        self._take(status, events)
        self._order(status)

    def round_over(self, events: Sequence[Event]) -> None:
        self._take(None, events)

    def _take(self, status: RobotStatus | None, events: Sequence[Event]) -> None:
        for event in events:
            if isinstance(event, ScannedRobotEvent) and status is not None:
                self.enemy = macro.track_enemy(self.enemy, status.x, status.y, status.heading_radians,
                                               event.bearing_radians, event.distance, event.heading_radians,
                                               event.velocity, event.energy, event.time)
            elif isinstance(event, BulletHitEvent):
                self.hits += 1
            elif isinstance(event, BulletMissedEvent | BulletHitBulletEvent):
                self.misses += 1

    def _order(self, status: RobotStatus) -> None:
        c, enemy = self._commands, self.enemy
        c.radar_turn_remaining = macro.radar_turn(status.x, status.y, status.radar_heading_radians, enemy,
                                                  status.time)
        c.fire_power = None
        if enemy is None:
            return
        target = macro.aim(status.x, status.y, enemy, 3.0, status.time, self._width, self._height, self.method)
        c.gun_turn_remaining = rules.normal_relative_angle(target - status.gun_heading_radians)
        if (self.fired < self.shots and status.gun_heat == 0 and status.time - enemy.time <= 1
                and macro.on_target(status.x, status.y, status.gun_heading_radians, target, enemy, 0.5)):
            c.fire_power = 3.0
            self.fired += 1


class LineTarget(AdvancedRobot):
    """Drives 1300 px straight ahead, then 1300 px back, and again: a long line across a 1600 px field."""

    def run(self) -> None:
        while True:
            self.ahead(1300)
            self.back(1300)


class CircleTarget(AdvancedRobot):
    """Drives a circle at full speed (4 degrees a turn: radius 115 px), like SpinBot without a gun."""

    def run(self) -> None:
        while True:
            self.set_turn_right(10000)
            self.ahead(10000)


LINE_STARTS: list[tuple[InitialPosition, InitialPosition]] = [
    ((800, 80, 0), (120, 450, 90)), ((800, 80, 0), (1480, 450, 270)), ((500, 120, 0), (120, 520, 90)),
    ((1100, 60, 0), (1480, 380, 270)), ((800, 540, 180), (120, 150, 90)), ((600, 500, 180), (1480, 100, 270)),
]
"""(shooter, target) starts on a 1600 x 600 field; the target's line runs across it, 270-450 px from the shooter."""
CIRCLE_STARTS: list[tuple[InitialPosition, InitialPosition]] = [
    ((400, 80, 0), (380, 330, 0)), ((120, 500, 90), (500, 200, 180)), ((700, 300, 0), (250, 250, 0)),
    ((100, 80, 0), (400, 400, 90)), ((700, 520, 180), (300, 200, 270)), ((150, 300, 90), (500, 250, 0)),
]
"""(shooter, target) starts on an 800 x 600 field; every circle stays clear of the walls and of the shooter."""


def hit_rate(method: str, target: type[AdvancedRobot], starts: list[tuple[InitialPosition, InitialPosition]],
             width: int) -> float:
    """Share of the ``SHOTS`` shots of each start that hit, over one single-round battle per start."""
    hits = 0
    for shooter_at, target_at in starts:
        shooter = Shooter(method)
        settings = BattleSettings(width=width, height=600, num_rounds=1, turn_time_limit=None,
                                  victory_lap_turns=0, max_turns_per_round=300)
        battle = Battle(settings, [shooter, *make_controllers([target], seed=1)], seed=1,
                        positions=[shooter_at, target_at])
        results = battle.run()
        assert not results.faults
        assert results.rounds[0].winner is None  # nobody died: the round ran to the cap
        assert shooter.fired == SHOTS, f"{method} from {shooter_at} fired {shooter.fired} shots"
        assert shooter.hits + shooter.misses == SHOTS  # every bullet hit or missed before the round ended
        hits += shooter.hits
    return hits / (SHOTS * len(starts))


def test_the_linear_gun_hits_a_tank_driving_a_straight_line_far_more_often_than_head_on() -> None:
    head_on = hit_rate("head-on", LineTarget, LINE_STARTS, 1600)
    linear = hit_rate("linear", LineTarget, LINE_STARTS, 1600)
    # measured: head-on 0/36, linear 29/36 (its misses are shots still in flight when the target turns back)
    assert head_on <= 0.15
    assert linear >= 0.65
    assert linear - head_on >= 0.5


def test_the_circular_gun_hits_a_tank_driving_a_circle_far_more_often_than_head_on() -> None:
    head_on = hit_rate("head-on", CircleTarget, CIRCLE_STARTS, 800)
    circular = hit_rate("circular", CircleTarget, CIRCLE_STARTS, 800)
    linear = hit_rate("linear", CircleTarget, CIRCLE_STARTS, 800)
    # measured: head-on 3/36, linear 1/36, circular 36/36
    assert head_on <= 0.3 and linear <= 0.3
    assert circular >= 0.8
    assert circular - head_on >= 0.5


# --- bullet power ------------------------------------------------------------------------------------------------


def test_a_fixed_power_is_fired_at_any_distance_and_by_distance_is_3_near_and_2_far() -> None:
    fixed = macro.FireRule(fixed_power=1.5)
    for distance in (0.0, 50.0, 300.0, 300.5, 1000.0, 5000.0):
        assert fixed.power(distance, 100.0) == 1.5
    assert fixed.describe() == "head-on, power 1.5"
    by_distance = macro.FireRule()
    assert by_distance.fixed_power is None
    for distance in (0.0, 150.0, 300.0):
        assert by_distance.power(distance, 100.0) == 3.0
    for distance in (300.5, 600.0, 1500.0):
        assert by_distance.power(distance, 100.0) == 2.0
    assert by_distance.describe() == "head-on, power 3 up to 300 px, else 2"
    assert macro.FireRule(aim="circular", fixed_power=3.0).describe() == "circular, power 3"
    # the energy reserve still applies to a fixed power
    assert fixed.power(100.0, 1.5) == pytest.approx(1.0)
    assert fixed.power(100.0, 0.55) == 0.0


@pytest.mark.parametrize("kwargs", [
    {"aim": "predictive"}, {"aim": "Linear"}, {"aim": ""},
    {"fixed_power": 0.05}, {"fixed_power": 3.5}, {"fixed_power": 0.0}, {"fixed_power": -1.0},
    {"near_power": 4.0}, {"far_power": 0.0},
])
def test_an_unknown_aim_or_a_power_outside_0_1_to_3_is_refused(kwargs: dict) -> None:
    with pytest.raises(ValueError):
        macro.FireRule(**kwargs)


def test_every_valid_gun_can_be_made() -> None:
    for aim in macro.AIMS:
        for power in (None, 0.1, 1.5, 3.0):
            rule = macro.FireRule(aim=aim, fixed_power=power)
            assert rule.aim == aim and rule.fixed_power == power


# --- baselines ---------------------------------------------------------------------------------------------------


def _states(count: int = 500) -> list[np.ndarray]:
    """Raw study states spread over the whole layout (x, y fractions; distance px; bearing rad)."""
    rng = np.random.default_rng(7)
    lows, highs = np.array(macro.STUDY_RANGES).T
    return list(rng.uniform(lows, highs, size=(count, len(lows))))


def test_fixed_baselines_always_pick_their_action_and_zero_always_circles_clockwise() -> None:
    states = _states()
    assert FIXED == ("clockwise", "anticlockwise", "towards", "away")
    towards = baseline_brain("towards")
    assert {towards.act(s) for s in states} == {int(macro.Action.TOWARDS)} == {2}
    assert {baseline_brain("zero").act(s) for s in states} == {0}
    for index, name in enumerate(FIXED):
        assert {baseline_brain(name).act(s) for s in states} == {index}


def test_the_random_baseline_picks_every_action_and_its_seed_fixes_the_sequence() -> None:
    states = _states(200)
    brain = baseline_brain("random", seed=3)
    assert isinstance(brain, RandomBrain)
    first = [brain.act(s) for s in states]
    assert set(first) == {0, 1, 2, 3}
    again = baseline_brain("random", seed=3)
    assert [again.act(s) for s in states] == first
    other = baseline_brain("random", seed=4)
    assert [other.act(s) for s in states] != first


def test_an_unknown_baseline_is_refused_with_the_names() -> None:
    with pytest.raises(ValueError) as caught:
        baseline_brain("sideways")
    message = str(caught.value)
    assert "sideways" in message
    for name in BASELINES:
        assert name in message


def test_the_towards_baseline_beats_a_sitting_duck_every_round() -> None:
    result = evaluate(baseline_brain("towards"), "SittingDuck", rounds=3, seed=5, max_turns_per_round=2000)
    assert result.rounds == 3 and result.wins == 3


# --- a trained table keeps its gun -------------------------------------------------------------------------------


def test_a_table_trained_with_a_linear_fixed_power_gun_plays_with_that_gun(tmp_path) -> None:
    pilot = PilotSettings(turns_per_action=5, fire=macro.FireRule(aim="linear", fixed_power=2.0))
    settings = TrainSettings(opponent="SittingDuck", rounds=4, seed=1, checkpoint_every=2,
                             max_turns_per_round=300, pilot=pilot)
    train_lut(settings, tmp_path / "t.npz")
    loaded = LookupTableBrain.load(tmp_path / "t.npz", layout=STUDY_LAYOUT)
    assert loaded.rounds_trained == 4
    assert loaded.training["pilot"]["fire"]["aim"] == "linear"
    played = trained_pilot(loaded)
    assert played == pilot
    assert played.fire.aim == "linear" and played.fire.fixed_power == 2.0
    assert played.fire.describe() == "linear, power 2"


def test_a_pilot_saved_before_the_gun_was_a_setting_loads_with_the_circular_gun() -> None:
    old = PilotSettings(turns_per_action=7).to_dict()
    del old["fire"]["aim"], old["fire"]["fixed_power"]  # what files saved before these fields hold
    loaded = PilotSettings.from_dict(old)
    assert loaded.fire.aim == "circular" and loaded.fire.fixed_power is None
    assert loaded.turns_per_action == 7 and loaded.fire.power(100.0, 100.0) == 3.0
    brain = LookupTableBrain(STUDY_LAYOUT, 4)
    brain.training = {"pilot": old}
    assert trained_pilot(brain).fire.aim == "circular"
    # and a file without pilot settings at all plays the defaults, the head-on gun
    assert trained_pilot(LookupTableBrain(STUDY_LAYOUT, 4)).fire == macro.FireRule()


def test_a_pilot_given_new_settings_flies_by_them() -> None:
    """The pilot keeps its gun rule and hold time read from its settings: new settings replace them."""
    pilot = Pilot(LookupTableBrain(STUDY_LAYOUT, 4), PilotSettings())
    pilot.settings = PilotSettings(turns_per_action=3, fire=macro.FireRule(aim="circular", fixed_power=1.0))
    assert (pilot._gun.aim_code, pilot._gun.fixed_power, pilot._turns_per_action) == (2, 1.0, 3)
