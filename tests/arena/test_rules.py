"""The rules module against the numbers of the specification (docs/robocode-rules.md)."""

import math

import numpy as np
import pytest

from arena import rules


def velocity_profile(distance: float, velocity: float = 0.0, max_velocity: float = 8.0) -> list[float]:
    out = []
    while len(out) < 100:
        velocity = rules.new_velocity(velocity, distance, max_velocity)
        if velocity == 0 and distance == 0:
            break
        distance -= velocity
        out.append(velocity)
    return out


def test_ahead_100_ends_exactly_on_100_in_18_turns():
    profile = velocity_profile(100.0)
    assert profile == [1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8, 8, 8, 8, 7, 5, 3, 1]
    assert sum(profile) == 100


def test_ahead_10_profile():
    assert velocity_profile(10.0) == [1, 2, 3, 3, 1]


def test_reversing_from_full_speed_brakes_at_2_then_accelerates_at_1():
    velocity, seen = 8.0, []
    for _ in range(6):
        velocity = rules.new_velocity(velocity, -math.inf)
        seen.append(velocity)
    assert seen == [6, 4, 2, 0, -1, -2]


def test_reversing_through_zero_splits_the_turn():
    assert rules.new_velocity(1.0, -math.inf) == -0.5


def test_max_velocity_below_speed_brakes_gradually():
    assert rules.new_velocity(8.0, math.inf, 5.0) == 6.0


@pytest.mark.parametrize(("speed", "distance"), [(1, 0), (2, 0), (3, 1), (4, 2), (5, 4), (6, 6), (7, 9), (8, 12)])
def test_stopping_distance(speed, distance):
    assert rules.stopping_distance(speed) == distance


def test_turn_rates():
    assert math.degrees(rules.turn_rate(0.0)) == pytest.approx(10.0)
    assert math.degrees(rules.turn_rate(5.0)) == pytest.approx(6.25)
    assert math.degrees(rules.turn_rate(-8.0)) == pytest.approx(4.0)
    assert rules.turn_rate_degrees(5.0) == 6.25
    assert math.degrees(rules.GUN_TURN_RATE) == pytest.approx(20)
    assert math.degrees(rules.RADAR_TURN_RATE) == pytest.approx(45)


@pytest.mark.parametrize(("power", "damage", "speed", "heat"),
                         [(0.1, 0.4, 19.7, 1.02), (1.0, 4.0, 17.0, 1.2), (2.0, 10.0, 14.0, 1.4),
                          (3.0, 16.0, 11.0, 1.6)])
def test_bullet_numbers(power, damage, speed, heat):
    assert rules.bullet_damage(power) == pytest.approx(damage)
    assert rules.bullet_speed(power) == pytest.approx(speed)
    assert rules.gun_heat(power) == pytest.approx(heat)
    assert rules.bullet_hit_bonus(power) == pytest.approx(3 * power)


def test_formulas_work_on_numpy_arrays():
    powers = np.array([0.1, 1.0, 3.0])
    np.testing.assert_allclose(rules.bullet_damage(powers), [0.4, 4.0, 16.0])
    np.testing.assert_allclose(rules.wall_hit_damage(np.array([2.0, 5.0, -8.0])), [0.0, 1.5, 3.0])
    np.testing.assert_allclose(rules.turn_rate_degrees(np.array([0.0, 8.0])), [10.0, 4.0])
    np.testing.assert_allclose(rules.normal_relative_angle(np.array([3 * math.pi / 2])), [-math.pi / 2])


def test_wall_damage():
    assert rules.wall_hit_damage(8.0) == 3.0
    assert rules.wall_hit_damage(2.0) == 0.0
    assert rules.wall_hit_damage(5.0) == 1.5


def test_clamped_power():
    assert rules.clamp_bullet_power(5.0, 100.0) == 3.0
    assert rules.clamp_bullet_power(0.01, 100.0) == pytest.approx(0.1)
    assert rules.clamp_bullet_power(3.0, 0.05) == pytest.approx(0.05)


def test_angle_normalisation():
    assert rules.normal_relative_angle(math.pi) == -math.pi
    assert rules.normal_absolute_angle(-0.1) == pytest.approx(2 * math.pi - 0.1)
    assert rules.normal_relative_angle_degrees(190.0) == -170.0
    assert rules.normal_absolute_angle_degrees(-90.0) == 270.0
    assert rules.normal_near_absolute_angle(math.pi / 2 + 1e-7) == math.pi / 2
    assert rules.normal_near_absolute_angle(2 * math.pi - 1e-7) == 0.0


def test_scoring_constants():
    assert rules.last_survivor_bonus(2) == 10
    assert rules.last_survivor_bonus(5) == 40
    assert rules.bullet_kill_bonus(540.0) == pytest.approx(108.0)
    assert rules.ram_kill_bonus(10.0) == pytest.approx(3.0)


def test_every_formula_gives_the_same_numbers_on_arrays_as_on_floats():
    rng = np.random.default_rng(5)
    velocity = np.concatenate([rng.uniform(-8, 8, 200), rng.integers(-8, 9, 200).astype(float)])
    distance = np.concatenate([rng.uniform(-150, 150, 380), [math.inf, -math.inf, 0.0, 20.0, -20.0] * 4])
    cap = rng.choice([8.0, 5.0, 2.5], 400)
    angles = np.concatenate([rng.uniform(-10, 10, 396), [1e-7, math.pi / 2 - 1e-6, -1e-9, 2 * math.pi - 1e-8]])
    checks = {
        "new_velocity": (rules.new_velocity, (velocity, distance, cap)),
        "stopping_distance": (rules.stopping_distance, (velocity,)),
        "max_velocity_for_distance": (rules.max_velocity_for_distance, (np.abs(distance),)),
        "turn_step": (rules.turn_step, (distance / 100, np.full(400, rules.MAX_TURN_RATE))),
        "turn_rate": (rules.turn_rate, (velocity,)),
        "normal_near_absolute_angle": (rules.normal_near_absolute_angle, (angles,)),
        "normal_relative_angle": (rules.normal_relative_angle, (angles,)),
        "normal_absolute_angle_degrees": (rules.normal_absolute_angle_degrees, (angles * 100,)),
        "bullet_damage": (rules.bullet_damage, (np.abs(velocity) / 2.7,)),
        "wall_hit_damage": (rules.wall_hit_damage, (velocity,)),
    }
    for name, (formula, arrays) in checks.items():
        on_arrays = formula(*arrays)
        on_floats = [formula(*(float(a[i]) for a in arrays)) for i in range(len(arrays[0]))]
        np.testing.assert_array_equal(on_arrays, on_floats, err_msg=name)
