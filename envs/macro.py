"""The seed study's macro actions, radar lock, gun rule and state quantisation, as pure functions.

The seed study ("Reinforcement Learning with Functional Approximation Using a Neural Network"): the learner
only chooses how to move (four macro actions); the radar stays locked
on the enemy and one fixed gun rule aims and fires, the same for every learner, so comparing learners compares
movement policies. The Gymnasium/PettingZoo environments (``action_mode="discrete"``) and the learners in
``brains/`` drive their tanks through :func:`orders`. Angles are Robocode's: radians, 0 = north, clockwise;
y grows upwards.

- **Actions** (:class:`Action`), a heading relative to the absolute bearing ``b`` to the enemy: circle
  clockwise (``b - 90 deg``), circle anticlockwise (``b + 90 deg``), towards (``b``), away (``b + 180 deg``).
  The body turns the short way, and drives backwards when the heading is over 90 degrees off, at full speed.
- **Radar lock** (:func:`radar_turn`): with a scan from the last turn the radar turns twice the angle to the
  enemy, so it sweeps across it every turn; otherwise it spins.
- **Gun rule** (:class:`FireRule`, :func:`aim`): where to aim is a setting. ``head-on`` (the default) aims at
  the last scanned position; ``linear`` leads the target along its heading at its speed; ``circular`` also holds
  its turn rate between the last two scans (both paths clamped to the field). The power is 3 up to 300 px, else
  2, or one fixed power. The gun fires only when it is cool, the scan is at most one turn old, the gun is within
  half the angle a tank spans at that distance, and 0.5 energy remains.
- **State** (:func:`study_state`, :func:`quantise`, :func:`state_index`): x as a fraction of the field width
  (8 levels), y as a fraction of its height (6), distance to the enemy over 0-1000 px (4) and absolute bearing
  to it over 0-360 deg (4): 768 states.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from math import hypot  # Python's own algorithm, not C's (they can differ in the last bit)
from typing import NamedTuple

from arena import rules

STUDY_LEVELS = (8, 6, 4, 4)
"""Levels of the study's state features: x, y, distance, absolute bearing."""
STUDY_RANGES = ((0.0, 1.0), (0.0, 1.0), (0.0, 1000.0), (0.0, 2 * math.pi))
"""Range of each raw feature of :func:`study_state`; values outside fall into the first or last level."""
NUM_STATES = math.prod(STUDY_LEVELS)
"""Number of quantised states (768)."""
MOVE_DISTANCE = 100.0
"""Distance a macro action asks for each turn: far enough that the tank keeps full speed."""

_HALF_PI = math.pi / 2
_TWO_PI = 2 * math.pi
_HALF = rules.ROBOT_HALF_SIZE
_SIZE = rules.ROBOT_SIZE
_PI = math.pi
_MIN_POWER = rules.MIN_BULLET_POWER
_new_tuple = tuple.__new__
_COMPILED = not __file__.endswith(".py")


def _named(cls: type, values: tuple) -> tuple:
    """``tuple.__new__(cls, values)``: the named tuple ``cls`` without its Python-level ``__new__`` (made every turn
    of every round); the compiled build allocates and fills it in C, without the call."""
    if _COMPILED:
        return filled_tuple(cls, values)  # noqa: F821 - arena/_fastnew.pxd
    return _new_tuple(cls, values)


class Action(enum.IntEnum):
    """The study's four macro actions, in table-column order."""

    CLOCKWISE = 0
    """Circle the enemy clockwise."""
    ANTICLOCKWISE = 1
    """Circle the enemy anticlockwise."""
    TOWARDS = 2
    """Drive straight at the enemy."""
    AWAY = 3
    """Drive straight away from the enemy."""


NUM_ACTIONS = len(Action)
"""Number of macro actions (4)."""

_HEADING_OFFSET = (-_HALF_PI, _HALF_PI, 0.0, math.pi)


class EnemyTrack(NamedTuple):
    """What the radar last saw of an enemy, in field coordinates."""

    x: float
    y: float
    heading: float
    velocity: float
    energy: float
    time: int
    """Turn of the scan."""
    turn_rate: float = 0.0
    """Heading change per turn between the last two scans (radians)."""


class Orders(NamedTuple):
    """One turn's commands: what a controller writes into :class:`arena.Commands` (or a bot sets)."""

    distance: float
    """Distance to move, pixels; negative is backwards."""
    body_turn: float
    """Body turn, radians, right positive."""
    gun_turn: float
    """Gun turn, radians, right positive."""
    radar_turn: float
    """Radar turn, radians, right positive."""
    fire_power: float | None
    """Power of the bullet to fire, or None."""


AIMS = ("head-on", "linear", "circular")
"""The gun's aiming methods (:attr:`FireRule.aim`)."""


@dataclass(frozen=True, slots=True)
class FireRule:
    """The shared gun: an aiming method and a power rule, the same whatever the learner chooses."""

    aim: str = "head-on"
    """``head-on``: at the last scanned position; ``linear``: lead along the target's heading at its speed;
    ``circular``: lead along the circle its last two scans imply."""
    fixed_power: float | None = None
    """Fire this power always; ``None``: ``near_power`` up to ``near_distance``, else ``far_power``."""
    near_distance: float = 300.0
    """Up to this distance the gun fires ``near_power`` (power by distance)."""
    near_power: float = 3.0
    """Bullet power at short range."""
    far_power: float = 2.0
    """Bullet power beyond ``near_distance``."""
    reserve_energy: float = 0.5
    """Never fire below this much energy left after the shot."""
    aim_tolerance: float = 0.5
    """Fire when the gun is within this fraction of the angle a tank (36 px) spans at the target."""
    max_scan_age: int = 1
    """Fire only on a scan at most this many turns old."""

    def __post_init__(self) -> None:
        if self.aim not in AIMS:
            raise ValueError(f"the gun aims {', '.join(AIMS)}, not {self.aim!r}")
        powers = (self.near_power, self.far_power) if self.fixed_power is None else (self.fixed_power,)
        if not all(rules.MIN_BULLET_POWER <= p <= rules.MAX_BULLET_POWER for p in powers):
            raise ValueError(f"bullet power is {rules.MIN_BULLET_POWER:g} to {rules.MAX_BULLET_POWER:g}, "
                             f"not {', '.join(f'{p:g}' for p in powers)}")

    def power(self, distance: float, energy: float) -> float:
        """The bullet power for a shot at ``distance`` with ``energy`` left (0 = do not fire)."""
        return Gun(self).power(distance, energy)

    def describe(self) -> str:
        """One line for reports: ``head-on, power 3 up to 300 px, else 2``."""
        if self.fixed_power is not None:
            return f"{self.aim}, power {self.fixed_power:g}"
        return f"{self.aim}, power {self.near_power:g} up to {self.near_distance:g} px, else {self.far_power:g}"


def track_enemy(previous: EnemyTrack | None, x: float, y: float, heading: float, bearing: float,
                distance: float, enemy_heading: float, enemy_velocity: float, enemy_energy: float,
                time: int) -> EnemyTrack:
    """The track after a scan seen from ``(x, y)`` with body ``heading`` (``bearing`` relative to it)."""
    absolute = heading + bearing
    turn_rate = 0.0
    if previous is not None and 0 < time - previous.time <= 3:
        turn_rate = rules.normal_relative_angle_float(enemy_heading - previous.heading) / (time - previous.time)
    return _named(EnemyTrack, (x + distance * math.sin(absolute), y + distance * math.cos(absolute),
                               enemy_heading, enemy_velocity, enemy_energy, time, turn_rate))


def bearing_to(x: float, y: float, target_x: float, target_y: float) -> float:
    """Absolute bearing from ``(x, y)`` to the target, in [0, 2 pi)."""
    return rules.normal_absolute_angle_float(math.atan2(target_x - x, target_y - y))


def steer(action: int, x: float, y: float, heading: float, target_x: float,
          target_y: float) -> tuple[float, float]:
    """Body turn (radians, right positive) and distance (px, negative: backwards) for a turn of ``action``."""
    desired = bearing_to(x, y, target_x, target_y) + _HEADING_OFFSET[action]
    turn = rules.normal_relative_angle_float(desired - heading)
    if abs(turn) > _HALF_PI:
        return rules.normal_relative_angle_float(turn + _PI), -MOVE_DISTANCE
    return turn, MOVE_DISTANCE


def radar_turn(x: float, y: float, radar_heading: float, enemy: EnemyTrack | None, time: int) -> float:
    """Radar turn for this turn: twice the offset to a scan from the last turn (a lock), else a full spin."""
    if enemy is None:
        return _TWO_PI
    return _radar_at(x, y, radar_heading, enemy.x, enemy.y, enemy.time, time)


def _radar_at(x: float, y: float, radar_heading: float, enemy_x: float, enemy_y: float, scan_time: int,
              time: int) -> float:
    """:func:`radar_turn` for an enemy scanned at ``(enemy_x, enemy_y)`` on turn ``scan_time``."""
    if time - scan_time > 1:
        return _TWO_PI
    offset = rules.normal_relative_angle_float(bearing_to(x, y, enemy_x, enemy_y) - radar_heading)
    return 2.0 * offset if offset != 0 else 0.1


def aim(x: float, y: float, enemy: EnemyTrack, power: float, time: int, width: float, height: float,
        method: str = "head-on") -> float:
    """Absolute gun heading for a bullet of ``power`` fired now, by ``method`` (:data:`AIMS`).

    ``head-on`` aims at the scanned position. ``linear`` and ``circular`` predict the target's path from the
    scan (straight on, or turning at its last turn rate), clamped to the field, to where the bullet meets it.
    """
    if method not in AIMS:
        raise ValueError(f"the gun aims {', '.join(AIMS)}, not {method!r}")
    return _aim_at(AIMS.index(method), x, y, enemy.x, enemy.y, enemy.heading, enemy.velocity, enemy.turn_rate,
                   enemy.time, power, time, width, height)


def _aim_at(code: int, x: float, y: float, enemy_x: float, enemy_y: float, enemy_heading: float,
            enemy_velocity: float, turn_rate: float, scan_time: int, power: float, time: int, width: float,
            height: float) -> float:
    """:func:`aim` by ``AIMS[code]``, for a scan at ``(enemy_x, enemy_y)`` on turn ``scan_time``."""
    if code == 0:
        return bearing_to(x, y, enemy_x, enemy_y)
    return _lead(x, y, enemy_x, enemy_y, enemy_heading, enemy_velocity, turn_rate if code == 2 else 0.0, scan_time,
                 power, time, width, height)


def _lead(x: float, y: float, px: float, py: float, heading: float, velocity: float, turn_rate: float,
          scan_time: int, power: float, time: int, width: float, height: float) -> float:
    """:func:`aim`'s prediction from a scan at ``(px, py)`` on turn ``scan_time`` (``turn_rate`` 0: linear)."""
    speed = rules.bullet_speed(max(power, _MIN_POWER))
    low_x, high_x, low_y, high_y = _HALF, width - _HALF, _HALF, height - _HALF
    catch_up = time - scan_time  # turns from the scan to now, then the bullet's flight
    flight = 0
    while True:
        if catch_up > 0:
            catch_up -= 1
        elif flight < 200 and flight * speed < hypot(px - x, py - y):
            flight += 1
        else:
            break
        heading += turn_rate
        px += velocity * math.sin(heading)
        py += velocity * math.cos(heading)
        if px < low_x:
            px = low_x
        elif px > high_x:
            px = high_x
        if py < low_y:
            py = low_y
        elif py > high_y:
            py = high_y
    return bearing_to(x, y, px, py)


def on_target(x: float, y: float, gun_heading: float, aim_heading: float, enemy: EnemyTrack,
              tolerance: float) -> bool:
    """Whether a bullet along ``gun_heading`` is close enough to ``aim_heading`` to fire."""
    return _on_target_at(gun_heading, aim_heading, hypot(enemy.x - x, enemy.y - y), tolerance)


def _on_target_at(gun_heading: float, aim_heading: float, distance: float, tolerance: float) -> bool:
    """:func:`on_target` for an enemy ``distance`` px away."""
    distance = max(distance, 1.0)
    allowed = tolerance * math.atan(_SIZE / distance)
    return abs(rules.normal_relative_angle_float(aim_heading - gun_heading)) <= allowed


def orders(action: int, x: float, y: float, heading: float, gun_heading: float, radar_heading: float,
           gun_heat: float, energy: float, enemy: EnemyTrack | None, time: int, width: float, height: float,
           rule: FireRule = FireRule()) -> Orders:
    """One turn of a macro action with the radar lock and the gun rule.

    With no enemy seen yet the tank steers relative to the field's centre, the radar spins, the gun waits.
    """
    if enemy is None:
        body_turn, distance = steer(action, x, y, heading, width / 2, height / 2)
        return _named(Orders, (distance, body_turn, 0.0, _TWO_PI, None))
    return Gun(rule).orders(action, x, y, heading, gun_heading, radar_heading, gun_heat, energy, enemy, time,
                            width, height)


class Gun:
    """A :class:`FireRule` read into plain numbers once, and :func:`orders` for a seen enemy by it: a pilot
    keeps one for its rule rather than reading the rule's fields every turn."""

    def __init__(self, rule: FireRule) -> None:
        self.aim_code = AIMS.index(rule.aim)
        """Index of the aiming method in :data:`AIMS`."""
        self.fixed = rule.fixed_power is not None
        self.fixed_power = rule.fixed_power if rule.fixed_power is not None else 0.0
        self.near_distance, self.near_power, self.far_power = rule.near_distance, rule.near_power, rule.far_power
        self.reserve_energy, self.aim_tolerance, self.max_scan_age = (rule.reserve_energy, rule.aim_tolerance,
                                                                      rule.max_scan_age)

    def power(self, distance: float, energy: float) -> float:
        """:meth:`FireRule.power`: the bullet power for a shot at ``distance`` with ``energy`` left (0: hold)."""
        power = self.fixed_power if self.fixed else self.near_power if distance <= self.near_distance \
            else self.far_power
        power = min(power, energy - self.reserve_energy)
        return power if power >= _MIN_POWER else 0.0

    def orders(self, action: int, x: float, y: float, heading: float, gun_heading: float, radar_heading: float,
               gun_heat: float, energy: float, enemy: EnemyTrack, time: int, width: float, height: float) -> Orders:
        """:func:`orders` with this rule for a seen ``enemy`` (each of its fields read once)."""
        # unpacked, not read by name or position: from C a tuple subclass iterates cheaper than either
        enemy_x, enemy_y, enemy_heading, enemy_velocity, _, scan_time, turn_rate = enemy
        body_turn, distance = steer(action, x, y, heading, enemy_x, enemy_y)
        gap = hypot(enemy_x - x, enemy_y - y)
        power = self.power(gap, energy)
        gun_target = _aim_at(self.aim_code, x, y, enemy_x, enemy_y, enemy_heading, enemy_velocity, turn_rate,
                             scan_time, power, time, width, height)
        fire = (power > 0 and gun_heat == 0 and time - scan_time <= self.max_scan_age
                and _on_target_at(gun_heading, gun_target, gap, self.aim_tolerance))
        return _named(Orders, (distance, body_turn,
                               rules.normal_relative_angle_float(gun_target - gun_heading),
                               _radar_at(x, y, radar_heading, enemy_x, enemy_y, scan_time, time),
                               power if fire else None))


def study_state(x: float, y: float, enemy_x: float, enemy_y: float, width: float,
                height: float) -> tuple[float, float, float, float]:
    """The raw study state: x / width, y / height, distance (px) and absolute bearing (rad) to the enemy."""
    return x / width, y / height, hypot(enemy_x - x, enemy_y - y), bearing_to(x, y, enemy_x, enemy_y)


def quantise(state: tuple[float, float, float, float]) -> tuple[int, int, int, int]:
    """The level of each feature of a raw study state (x 0..7, y 0..5, distance 0..3, bearing 0..3)."""
    levels = tuple(min(max(int((value - low) * count / (high - low)), 0), count - 1)
                   for value, (low, high), count in zip(state, STUDY_RANGES, STUDY_LEVELS, strict=True))
    return levels  # type: ignore[return-value]


def state_index(state: tuple[float, float, float, float]) -> int:
    """The flat index (C order over :data:`STUDY_LEVELS`) of a raw study state, in ``range(NUM_STATES)``."""
    index = 0
    for level, count in zip(quantise(state), STUDY_LEVELS, strict=True):
        index = index * count + level
    return index
