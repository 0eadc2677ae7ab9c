"""The seed study's macro actions, radar lock, gun rule and quantisation (pure functions)."""

from __future__ import annotations

import math

import pytest

from envs import macro
from envs.macro import Action, EnemyTrack

NORTH_ENEMY = (400.0, 500.0)  # seen from (400, 300): straight north, 200 px


@pytest.mark.parametrize(("action", "turn", "distance"), [
    (Action.TOWARDS, 0.0, macro.MOVE_DISTANCE),
    (Action.AWAY, 0.0, -macro.MOVE_DISTANCE),  # backwards rather than turning round
    (Action.CLOCKWISE, -math.pi / 2, macro.MOVE_DISTANCE),  # heading west: the enemy on the right
    (Action.ANTICLOCKWISE, math.pi / 2, macro.MOVE_DISTANCE),
])
def test_steering_relative_to_the_enemy(action: Action, turn: float, distance: float) -> None:
    assert macro.steer(action, 400.0, 300.0, 0.0, *NORTH_ENEMY) == pytest.approx((turn, distance))


def test_circling_clockwise_goes_round_the_enemy_clockwise() -> None:
    x, y, heading = 400.0, 300.0, 0.0
    bearings = []
    for _ in range(60):
        turn, distance = macro.steer(Action.CLOCKWISE, x, y, heading, *NORTH_ENEMY)
        heading += max(-0.1, min(0.1, turn))
        step = math.copysign(8.0, distance)
        x, y = x + step * math.sin(heading), y + step * math.cos(heading)
        bearings.append(macro.bearing_to(*NORTH_ENEMY, x, y))  # where we are, seen from the enemy
    assert all(0 < (b - a) % (2 * math.pi) < math.pi for a, b in zip(bearings, bearings[1:], strict=False))


def test_radar_locks_on_a_fresh_scan_and_spins_otherwise() -> None:
    enemy = EnemyTrack(*NORTH_ENEMY, heading=0.0, velocity=0.0, energy=100.0, time=10)
    assert macro.radar_turn(400.0, 300.0, math.radians(10), enemy, 11) == pytest.approx(-2 * math.radians(10))
    assert macro.radar_turn(400.0, 300.0, 0.0, enemy, 12) == 2 * math.pi
    assert macro.radar_turn(400.0, 300.0, 0.0, None, 12) == 2 * math.pi


def test_gun_rule_fires_on_target_when_cool() -> None:
    enemy = EnemyTrack(*NORTH_ENEMY, heading=0.0, velocity=0.0, energy=100.0, time=10)
    ready = macro.orders(Action.TOWARDS, 400.0, 300.0, 0.0, 0.0, 0.0, 0.0, 100.0, enemy, 10, 800, 600)
    assert ready.fire_power == 3.0 and ready.gun_turn == pytest.approx(0.0)
    hot = macro.orders(Action.TOWARDS, 400.0, 300.0, 0.0, 0.0, 0.0, 0.5, 100.0, enemy, 10, 800, 600)
    off = macro.orders(Action.TOWARDS, 400.0, 300.0, 0.0, 1.0, 0.0, 0.0, 100.0, enemy, 10, 800, 600)
    poor = macro.orders(Action.TOWARDS, 400.0, 300.0, 0.0, 0.0, 0.0, 0.0, 0.55, enemy, 10, 800, 600)
    assert hot.fire_power is off.fire_power is poor.fire_power is None
    assert off.gun_turn == pytest.approx(-1.0)
    far = EnemyTrack(400.0, 590.0, 0.0, 0.0, 100.0, 10)  # beyond 300 px
    shot = macro.orders(Action.TOWARDS, 400.0, 100.0, 0.0, 0.0, 0.0, 0.0, 100.0, far, 10, 800, 600)
    assert shot.fire_power == 2.0


def test_aim_leads_a_moving_target() -> None:
    crossing = EnemyTrack(*NORTH_ENEMY, heading=math.pi / 2, velocity=8.0, energy=100.0, time=10)
    lead = macro.aim(400.0, 300.0, crossing, 3.0, 10, 800, 600, "linear")
    flight = 200 / math.sqrt(11**2 - 8**2)  # a power-3 bullet (11 px/turn) meets it after this many turns
    assert lead == pytest.approx(math.atan2(8 * flight, 200), abs=0.02)


def test_study_quantisation() -> None:
    assert macro.NUM_STATES == 768
    assert macro.quantise(macro.study_state(0.0, 0.0, 0.0, 100.0, 800, 600)) == (0, 0, 0, 0)
    assert macro.quantise((0.99, 0.99, 5000.0, 2 * math.pi - 1e-9)) == (7, 5, 3, 3)
    assert macro.quantise(macro.study_state(450.0, 350.0, 450.0 + 300.0, 350.0, 800, 600)) == (4, 3, 1, 1)
    assert macro.state_index((0.99, 0.99, 5000.0, 6.28)) == 767
    indices = {macro.state_index((x / 8 + 0.01, y / 6 + 0.01, d * 250.0 + 1, b * math.pi / 2 + 0.01))
               for x in range(8) for y in range(6) for d in range(4) for b in range(4)}
    assert indices == set(range(768))


@pytest.mark.parametrize("rule", [macro.FireRule(), macro.FireRule(aim="linear"), macro.FireRule(aim="circular"),
                                  macro.FireRule(fixed_power=1.5, aim_tolerance=4.0)])
def test_a_gun_gives_the_orders_its_parts_give(rule: macro.FireRule) -> None:
    """Gun.orders (the pilot's) is steer, FireRule.power, aim, on_target and radar_turn, to the last bit."""
    enemy = macro.track_enemy(EnemyTrack(500.0, 380.0, 1.0, 8.0, 90.0, 8), 400.0, 300.0, 0.3, 0.6, 150.0, 1.2,
                              -6.0, 80.0, 10)
    for time, gun_heat, energy, off_target in ((10, 0.0, 50.0, 0.0), (11, 0.0, 2.0, 0.01), (12, 0.0, 0.2, 0.0),
                                               (13, 1.2, 50.0, 0.0), (10, 0.0, 50.0, 1.6)):
        power = rule.power(math.hypot(enemy.x - 400.0, enemy.y - 300.0), energy)
        target = macro.aim(400.0, 300.0, enemy, power, time, 800.0, 600.0, rule.aim)
        gun_heading = target + off_target
        fire = (power > 0 and gun_heat == 0 and time - enemy.time <= rule.max_scan_age
                and macro.on_target(400.0, 300.0, gun_heading, target, enemy, rule.aim_tolerance))
        body_turn, distance = macro.steer(Action.AWAY, 400.0, 300.0, 0.3, enemy.x, enemy.y)
        expected = (distance, body_turn, macro.rules.normal_relative_angle_float(target - gun_heading),
                    macro.radar_turn(400.0, 300.0, 2.0, enemy, time), power if fire else None)
        assert macro.Gun(rule).orders(Action.AWAY, 400.0, 300.0, 0.3, gun_heading, 2.0, gun_heat, energy, enemy,
                                      time, 800.0, 600.0) == expected
        assert macro.orders(Action.AWAY, 400.0, 300.0, 0.3, gun_heading, 2.0, gun_heat, energy, enemy, time,
                            800.0, 600.0, rule) == expected
