"""Every constant and formula of classic Robocode 1.9.3.9, in one place.

The functions are pure and work on Python floats and on numpy arrays alike (they use only arithmetic, ``abs``,
comparisons through ``numpy.where``/``numpy.minimum`` where a branch is needed). Angles are radians unless a name
says degrees. Headings follow Robocode: 0 is north (+y), angles grow clockwise, a heading ``h`` points along
``(sin h, cos h)``. Sources: ``docs/robocode-rules.md`` (the project's copy of the specification).
"""

from __future__ import annotations

import math
from math import ceil, sqrt  # Python's: an int and a ValueError where C's would give a float and a NaN
from typing import TypeVar

import numpy as np

Number = TypeVar("Number", float, np.ndarray)
# module-level names for what the formulas use every call: a global is cheaper to reach than a module attribute
_ndarray = np.ndarray
_PI = math.pi
_TWO_PI = 2 * math.pi

# --- geometry ---------------------------------------------------------------------------------------------------
ROBOT_SIZE = 36.0
"""Width and height of a robot's axis-aligned bounding box, in pixels."""
ROBOT_HALF_SIZE = 18.0
"""Half the robot box: the closest a robot's centre may come to a wall."""
BULLET_RADIUS = 3.0
"""A bullet's radius, used only for the bullet-wall test."""
RADAR_SCAN_RADIUS = 1200.0
"""Reach of the radar sweep, in pixels."""
MIN_BATTLEFIELD_SIZE = 400
"""Smallest battlefield side Robocode allows."""
MAX_BATTLEFIELD_SIZE = 5000
"""Largest battlefield side Robocode allows."""

# --- movement ---------------------------------------------------------------------------------------------------
MAX_VELOCITY = 8.0
"""Top speed, pixels per turn."""
ACCELERATION = 1.0
"""Speed gained per turn when accelerating."""
DECELERATION = 2.0
"""Speed lost per turn when braking."""
_ACCELERATION, _DECELERATION = ACCELERATION, DECELERATION  # C doubles in the compiled build
MAX_TURN_RATE = math.radians(10.0)
"""Body turn rate at standstill, radians per turn."""
_MAX_VELOCITY, _MAX_TURN_RATE = MAX_VELOCITY, MAX_TURN_RATE  # C doubles in the compiled build
GUN_TURN_RATE = math.radians(20.0)
"""Gun turn rate relative to the body, radians per turn."""
RADAR_TURN_RATE = math.radians(45.0)
"""Radar turn rate relative to the gun, radians per turn."""
NEAR_DELTA = 1e-5
"""Tolerance of Robocode's ``Utils.isNear`` and of the heading snap to the compass points."""
_NEAR_DELTA = NEAR_DELTA  # a C double in the compiled build

# --- guns and bullets -------------------------------------------------------------------------------------------
MIN_BULLET_POWER = 0.1
"""Weakest bullet a robot can fire (unless its energy is lower)."""
MAX_BULLET_POWER = 3.0
"""Strongest bullet."""
INITIAL_GUN_HEAT = 3.0
"""Gun heat at the start of every round."""
DEFAULT_GUN_COOLING_RATE = 0.1
"""Gun heat lost per turn unless the battle says otherwise."""
BULLET_EXPLOSION_TURNS = 17
"""Turns a bullet stays at its hit point (an explosion, for drawing) before it is removed."""

# --- energy and collisions --------------------------------------------------------------------------------------
START_ENERGY = 100.0
"""Energy of an ordinary robot at the start of a round."""
SENTRY_EXTRA_ENERGY = 400.0
"""Energy a sentry robot (``BorderSentry``) starts with on top of ``START_ENERGY``."""
LEADER_EXTRA_ENERGY = 100.0
"""Energy a team's leader (its first robot) starts with on top of ``START_ENERGY``."""
DROID_EXTRA_ENERGY = 20.0
"""Energy a droid (``Droid``, no radar) starts with on top of ``START_ENERGY``."""
LEADER_DEATH_DAMAGE = 30.0
"""Energy each living teammate loses when its team's leader dies."""
DEFAULT_SENTRY_BORDER_SIZE = 100
"""Width of the border area sentry robots keep to, unless the battle says otherwise (Robocode's default)."""
ROBOT_HIT_DAMAGE = 0.6
"""Energy both robots lose in an at-fault collision."""
ROBOT_HIT_BONUS = 1.2
"""Ram score the at-fault robot earns per collision (twice the damage)."""
INACTIVITY_ZAP = 0.1
"""Energy every robot loses per turn once the battle has been inactive too long."""
DEFAULT_INACTIVITY_TIME = 450
"""Turns without 10 energy lost before the inactivity zap starts."""
INACTIVITY_ENERGY_STEP = 10.0
"""Energy that must be lost in the battle to reset the inactivity counter."""
MAX_SKIPPED_TURNS = 30
"""Consecutive skipped turns after which a robot is halted."""

# --- scoring ----------------------------------------------------------------------------------------------------
SURVIVAL_SCORE = 50.0
"""Points to every surviving robot each time another robot dies."""
LAST_SURVIVOR_BONUS_PER_ENEMY = 10.0
"""Points per defeated enemy for the last robot standing."""
BULLET_KILL_BONUS_SHARE = 0.2
"""Share of all damage dealt to a victim that a bullet kill adds."""
RAM_KILL_BONUS_SHARE = 0.3
"""Share of all damage dealt to a victim that a ram kill adds."""

# --- round timing -----------------------------------------------------------------------------------------------
TURNS_AFTER_ROUND_END = 150
"""Turns a round goes on after its end condition is first met (the 'victory lap')."""
TURNS_BEFORE_HALT = 120
"""Turns after the end condition at which robots stop running code."""
MAX_EVENT_AGE = 2
"""Turns an ordinary event may wait in a robot's queue before it is dropped."""
MAX_EVENT_QUEUE = 256
"""Events the engine queues for one robot before it drops ordinary ones."""


def turn_rate(velocity: Number) -> Number:
    """Body turn rate in radians per turn at a given velocity: 10 - 0.75|v| degrees (Robocode's own formula)."""
    return (0.4 + 0.6 * (1 - abs(velocity) / MAX_VELOCITY)) * MAX_TURN_RATE


def turn_rate_float(velocity: float) -> float:
    """:func:`turn_rate` of one float (the engine's per-turn path: a C function in the compiled build)."""
    return (0.4 + 0.6 * (1 - abs(velocity) / _MAX_VELOCITY)) * _MAX_TURN_RATE


def turn_rate_degrees(velocity: Number) -> Number:
    """Body turn rate in degrees per turn at a given velocity."""
    return 10.0 - 0.75 * abs(velocity)


def turn_step(remaining: Number, rate: Number) -> Number:
    """The part of a signed remaining turn done in one turn at ``rate``: all of it if it is smaller."""
    if isinstance(remaining, _ndarray) or isinstance(rate, _ndarray):
        return np.where(np.abs(remaining) < rate, remaining, np.copysign(rate, remaining))
    return turn_step_float(remaining, rate)


def turn_step_float(remaining: float, rate: float) -> float:
    """:func:`turn_step` on floats only (the engine's per-turn path: a C function in the compiled build)."""
    if -rate < remaining < rate:
        return remaining
    return rate if remaining > 0 else -rate


def bullet_damage(power: Number) -> Number:
    """Damage a bullet of this power does to the robot it hits: 4p, plus 2(p-1) above power 1."""
    extra = np.maximum(power - 1, 0.0) if isinstance(power, _ndarray) else max(power - 1, 0.0)
    return 4 * power + 2 * extra


def bullet_hit_bonus(power: Number) -> Number:
    """Energy a shooter gets back when its bullet hits: 3p."""
    return 3 * power


def bullet_speed(power: Number) -> Number:
    """Speed of a bullet of this power: 20 - 3p pixels per turn."""
    return 20 - 3 * power


def gun_heat(power: Number) -> Number:
    """Gun heat a shot of this power adds: 1 + p/5."""
    return 1 + power / 5


def wall_hit_damage(velocity: Number) -> Number:
    """Energy an AdvancedRobot loses when it hits a wall at this velocity: max(|v|/2 - 1, 0)."""
    damage = abs(velocity) / 2 - 1
    return np.maximum(damage, 0.0) if isinstance(damage, _ndarray) else max(damage, 0.0)


def clamp_bullet_power(power: Number, energy: Number) -> Number:
    """Power actually fired: the request clamped to [0.1, 3], then to the robot's energy."""
    if isinstance(power, _ndarray) or isinstance(energy, _ndarray):
        return np.minimum(energy, np.clip(power, MIN_BULLET_POWER, MAX_BULLET_POWER))
    return min(energy, min(max(power, MIN_BULLET_POWER), MAX_BULLET_POWER))


def max_velocity_for_distance(distance: Number) -> Number:
    """Largest speed from which a robot can still stop exactly on ``distance`` braking at 2 px/turn."""
    if isinstance(distance, _ndarray):
        with np.errstate(invalid="ignore"):
            decel_time = np.maximum(1.0, np.ceil((np.sqrt((4 * 2 / DECELERATION) * distance + 1) - 1) / 2))
            decel_dist = (decel_time / 2.0) * (decel_time - 1) * DECELERATION
            speed = ((decel_time - 1) * DECELERATION) + ((distance - decel_dist) / decel_time)
        return np.where(np.isinf(decel_time), MAX_VELOCITY, speed)
    if distance == math.inf:
        return MAX_VELOCITY
    decel_time = max(1.0, ceil((sqrt((4 * 2 / DECELERATION) * distance + 1) - 1) / 2))
    decel_dist = (decel_time / 2.0) * (decel_time - 1) * DECELERATION
    return ((decel_time - 1) * DECELERATION) + ((distance - decel_dist) / decel_time)


def _max_decel(speed: Number) -> Number:
    """Speed change available in one turn to a robot moving against its goal (brake at 2, then speed up at 1)."""
    decel_time = speed / DECELERATION
    accel_time = 1 - decel_time
    if isinstance(speed, _ndarray):
        return np.minimum(1.0, decel_time) * DECELERATION + np.maximum(0.0, accel_time) * ACCELERATION
    return min(1.0, decel_time) * DECELERATION + max(0.0, accel_time) * ACCELERATION


def new_velocity(velocity: Number, distance: Number, max_velocity: Number = MAX_VELOCITY) -> Number:
    """Velocity after one turn of driving toward a signed remaining distance (Robocode 1.9 movement rules)."""
    if isinstance(velocity, _ndarray) or isinstance(distance, _ndarray) or isinstance(max_velocity, _ndarray):
        return _new_velocity_array(velocity, distance, max_velocity)
    return new_velocity_float(velocity, distance, max_velocity)


def new_velocity_float(velocity: float, distance: float, max_velocity: float) -> float:
    """:func:`new_velocity` on floats only (the engine's per-turn path: a C function in the compiled build)."""
    if distance < 0:
        return -new_velocity_float(-velocity, -distance, max_velocity)
    # max_velocity_for_distance(d) >= 8 from d = 20 on, and the cap is at most 8
    goal = max_velocity if distance >= 20.0 else min(max_velocity_for_distance(distance), max_velocity)
    if velocity >= 0:
        return max(velocity - _DECELERATION, min(goal, velocity + _ACCELERATION))
    return max(velocity - _ACCELERATION, min(goal, velocity + _max_decel(-velocity)))


def _new_velocity_array(velocity: Number, distance: Number, max_velocity: Number) -> np.ndarray:
    """:func:`new_velocity` element by element on numpy arrays (the same operations)."""
    v, d, cap = np.broadcast_arrays(*(np.asarray(x, dtype=np.float64) for x in (velocity, distance, max_velocity)))
    sign = np.where(d < 0, -1.0, 1.0)
    v, d = v * sign, d * sign
    goal = np.where(d >= 20.0, cap, np.minimum(max_velocity_for_distance(np.where(d >= 20.0, 0.0, d)), cap))
    forward = np.maximum(v - DECELERATION, np.minimum(goal, v + ACCELERATION))
    backward = np.maximum(v - ACCELERATION, np.minimum(goal, v + _max_decel(-v)))
    return sign * np.where(v >= 0, forward, backward)


def stopping_distance(velocity: Number) -> Number:
    """Distance covered while braking to a stop from this speed: 8 -> 12 px."""
    if isinstance(velocity, _ndarray):
        speed = np.abs(velocity.astype(np.float64))
        covered = np.zeros_like(speed)
        while np.any(speed > 0):
            speed = np.where(speed > DECELERATION, speed - DECELERATION, 0.0)
            covered += speed
        return covered
    return stopping_distance_float(velocity)


def stopping_distance_float(velocity: float) -> float:
    """:func:`stopping_distance` of one float (the engine's per-turn path: a C function in the compiled build)."""
    distance = 0.0
    speed = abs(velocity)
    while speed > 0:
        speed = speed - _DECELERATION if speed > _DECELERATION else 0.0  # new_velocity(speed, 0), unrolled
        distance += speed
    return distance


# The four normalisations are Robocode's ``Utils`` expressions with Java's ``%`` (C's fmod, which keeps the sign
# of the dividend), so that tiny negative angles stay tiny negative angles exactly as in the real engine.
def normal_absolute_angle(angle: Number) -> Number:
    """Angle in radians normalised to [0, 2pi)."""
    if isinstance(angle, _ndarray):
        angle = np.fmod(angle, _TWO_PI)
        return np.where(angle >= 0, angle, angle + _TWO_PI)
    return normal_absolute_angle_float(angle)


def normal_absolute_angle_float(angle: float) -> float:
    """:func:`normal_absolute_angle` of one float (the engine's per-turn path: a C function when compiled)."""
    angle = math.fmod(angle, _TWO_PI)
    return angle if angle >= 0 else angle + _TWO_PI


def normal_relative_angle(angle: Number) -> Number:
    """Angle in radians normalised to [-pi, pi)."""
    if isinstance(angle, _ndarray):
        angle = np.fmod(angle, _TWO_PI)
        return np.where(angle >= 0, np.where(angle < _PI, angle, angle - _TWO_PI),
                        np.where(angle >= -_PI, angle, angle + _TWO_PI))
    return normal_relative_angle_float(angle)


def normal_relative_angle_float(angle: float) -> float:
    """:func:`normal_relative_angle` of one float (the engine's per-turn path: a C function when compiled)."""
    angle = math.fmod(angle, _TWO_PI)
    if angle >= 0:
        return angle if angle < _PI else angle - _TWO_PI
    return angle if angle >= -_PI else angle + _TWO_PI


def normal_absolute_angle_degrees(angle: Number) -> Number:
    """Angle in degrees normalised to [0, 360)."""
    if isinstance(angle, _ndarray):
        angle = np.fmod(angle, 360.0)
        return np.where(angle >= 0, angle, angle + 360.0)
    angle = math.fmod(angle, 360.0)
    return angle if angle >= 0 else angle + 360.0


def normal_relative_angle_degrees(angle: Number) -> Number:
    """Angle in degrees normalised to [-180, 180)."""
    if isinstance(angle, _ndarray):
        angle = np.fmod(angle, 360.0)
        return np.where(angle >= 0, np.where(angle < 180.0, angle, angle - 360.0),
                        np.where(angle >= -180.0, angle, angle + 360.0))
    angle = math.fmod(angle, 360.0)
    if angle >= 0:
        return angle if angle < 180.0 else angle - 360.0
    return angle if angle >= -180.0 else angle + 360.0


def normal_near_absolute_angle(angle: Number) -> Number:
    """Angle normalised to [0, 2pi) and snapped to 0, pi/2, pi or 3pi/2 when within 1e-5 of one of them."""
    if not isinstance(angle, _ndarray):
        return normal_near_absolute_angle_float(angle)
    angle = normal_absolute_angle(angle)
    snapped = angle.copy()
    for target, value in ((0.0, 0.0), (_PI / 2, _PI / 2), (_PI, _PI), (3 * _PI / 2, 3 * _PI / 2), (2 * _PI, 0.0)):
        snapped = np.where(np.abs(angle - target) < NEAR_DELTA, value, snapped)
    return snapped


def normal_near_absolute_angle_float(angle: float) -> float:
    """:func:`normal_near_absolute_angle` of one float (the engine's per-turn path: a C function when compiled)."""
    angle = normal_absolute_angle_float(angle)
    if is_near(angle, 0.0):
        return 0.0
    for target in (_PI / 2, _PI, 3 * _PI / 2, 2 * _PI):
        if is_near(angle, target):
            return target if target < 2 * _PI else 0.0
    return angle


def is_near(value1: float, value2: float) -> bool:
    """True if two values differ by less than 1e-5 (Robocode's ``Utils.isNear``)."""
    return abs(value1 - value2) < _NEAR_DELTA


_WALL_HEADINGS = {"north": 0.0, "east": _PI / 2, "south": _PI, "west": 3 * _PI / 2}
"""Each wall's absolute heading from the battlefield's centre."""


def wall_bearing(heading: float, wall: str) -> float:
    """Bearing of a wall ('north', 'east', 'south', 'west') relative to a body heading, in [-pi, pi)."""
    return normal_relative_angle_float(_WALL_HEADINGS[wall] - heading)


def bullet_kill_bonus(damage_dealt: Number) -> Number:
    """Score for killing a robot with a bullet: 20 % of all damage dealt to it this round."""
    return BULLET_KILL_BONUS_SHARE * damage_dealt


def ram_kill_bonus(damage_dealt: Number) -> Number:
    """Score for killing a robot by ramming: 30 % of all damage dealt to it this round."""
    return RAM_KILL_BONUS_SHARE * damage_dealt


def last_survivor_bonus(robot_count: int, teammates: int = 0) -> float:
    """Bonus for the last robot standing: 10 per enemy in the battle."""
    return LAST_SURVIVOR_BONUS_PER_ENEMY * (robot_count - 1 - teammates)
