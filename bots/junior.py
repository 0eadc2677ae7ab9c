"""Robocode's ``JuniorRobot``: the simplified robot for beginners, ported from ``robocode/JuniorRobot.java``.

A junior robot reads its state from fields (``self.energy``, ``self.robot_x``, ``self.scanned_angle``...) that
are updated before each handler, in whole numbers rounded as Java's ``(int) (value + 0.5)``; its handlers take no
event (``on_scanned_robot(self)``); every command blocks; ``fire()`` waits for a cool gun that has stopped
turning. As in Robocode it takes no wall damage, does not paint and gets no keyboard or mouse events.
"""

from __future__ import annotations

import math
from typing import ClassVar

from arena import rules
from arena.controller import RobotKind
from arena.events import Event
from bots.robot import Robot
from bots.utils import java_int, normal_absolute_angle, normal_relative_angle


def _rounded(value: float) -> int:
    """Java's ``(int) (value + 0.5)``: rounds half up for positive values, towards zero past -0.5."""
    return java_int(value + 0.5)


def _rgb(color: int | tuple[int, int, int]) -> tuple[int, int, int]:
    """A junior colour (0xRRGGBB, as ``JuniorRobot.red``) or an RGB tuple as RGB."""
    if isinstance(color, int):
        return (color >> 16) & 255, (color >> 8) & 255, color & 255
    return tuple(int(c) for c in color)  # type: ignore[return-value]


def curve_plan(distance: float, radians: float) -> tuple[float, int]:
    """A curve's speed and length (``JuniorRobotProxy.turnAndMove``): the top speed at which the robot can drive
    ``distance`` (not 0) while its body turns ``radians``, and the turns it takes, the last one not counted."""
    abs_degrees = abs(math.degrees(radians))
    abs_distance = abs(distance)
    max_velocity = min(rules.MAX_VELOCITY, 10 / (abs_degrees / abs_distance + 0.75))
    acceleration = deceleration = 0.0
    turns = 0
    t = 1
    while t < max_velocity:
        acceleration += t
        if t > 2 and t % 2 > 0:
            deceleration += t - 2
        if acceleration + deceleration >= abs_distance:
            break
        turns += 1
        if t > 2 and t % 2 > 0:
            turns += 1
        t += 1
    if acceleration + deceleration < abs_distance:
        turns += java_int((abs_distance - acceleration - deceleration) / max_velocity + 1)
    return max_velocity, turns


class JuniorRobot(Robot):
    """Robocode's ``JuniorRobot``: subclass it, write ``run()`` and the argument-less handlers you need.

    Fields (Robocode's, in snake case): ``field_width``, ``field_height``, ``others``, ``energy``, ``robot_x``,
    ``robot_y``, ``heading``, ``gun_heading``, ``gun_bearing``, ``gun_ready``; after a scan ``scanned_distance``,
    ``scanned_angle``, ``scanned_bearing``, ``scanned_velocity``, ``scanned_heading``, ``scanned_energy``; after a
    hit ``hit_by_bullet_angle``/``_bearing``, ``hit_robot_angle``/``_bearing``, ``hit_wall_angle``/``_bearing``.
    The scan and hit fields are -1 (``scanned_velocity`` -99) until the event, and again from the next turn on.
    """

    KIND: ClassVar[RobotKind] = RobotKind.JUNIOR
    black: ClassVar[int] = 0x000000
    white: ClassVar[int] = 0xFFFFFF
    red: ClassVar[int] = 0xFF0000
    orange: ClassVar[int] = 0xFFA500
    yellow: ClassVar[int] = 0xFFFF00
    green: ClassVar[int] = 0x008000
    blue: ClassVar[int] = 0x0000FF
    purple: ClassVar[int] = 0x800080
    brown: ClassVar[int] = 0x8B4513
    gray: ClassVar[int] = 0x808080

    field_width = field_height = others = energy = robot_x = robot_y = 0
    heading = gun_heading = gun_bearing = 0
    gun_ready = False
    scanned_distance = scanned_angle = scanned_bearing = scanned_heading = scanned_energy = -1
    scanned_velocity = -99
    hit_by_bullet_angle = hit_by_bullet_bearing = hit_robot_angle = hit_robot_bearing = -1
    hit_wall_angle = hit_wall_bearing = -1

    # --- the bot's code -----------------------------------------------------------------------------------------
    def run(self) -> None:
        """The robot's main loop; Robocode calls it again whenever it returns."""

    def on_scanned_robot(self) -> None:  # type: ignore[override]
        """The radar saw a robot: the ``scanned_*`` fields tell where."""

    def on_hit_by_bullet(self) -> None:  # type: ignore[override]
        """A bullet hit this robot: ``hit_by_bullet_angle`` and ``hit_by_bullet_bearing`` tell from where."""

    def on_hit_robot(self) -> None:  # type: ignore[override]
        """This robot hit another: ``hit_robot_angle`` and ``hit_robot_bearing``."""

    def on_hit_wall(self) -> None:  # type: ignore[override]
        """This robot hit a wall: ``hit_wall_angle`` and ``hit_wall_bearing``."""

    # --- commands (all blocking) --------------------------------------------------------------------------------
    def ahead(self, distance: int) -> None:
        """Move ``distance`` pixels forward (backward if negative)."""
        super().ahead(distance)

    def back(self, distance: int) -> None:
        """Move ``distance`` pixels backward."""
        super().ahead(-distance)

    def turn_right(self, degrees: int) -> None:
        """Turn the body right."""
        self._turn_body(math.radians(degrees))

    def turn_left(self, degrees: int) -> None:
        """Turn the body left."""
        self._turn_body(math.radians(-degrees))

    def turn_to(self, angle: int) -> None:
        """Turn the body to an absolute heading in degrees, the short way round."""
        self._turn_body(normal_relative_angle(math.radians(angle) - self._status.heading_radians))

    def turn_gun_right(self, degrees: int) -> None:
        """Turn the gun right."""
        self._turn_gun(math.radians(degrees))

    def turn_gun_left(self, degrees: int) -> None:
        """Turn the gun left."""
        self._turn_gun(math.radians(-degrees))

    def turn_gun_to(self, angle: int) -> None:
        """Turn the gun to an absolute heading in degrees, the short way round."""
        self._turn_gun(normal_relative_angle(math.radians(angle) - self._status.gun_heading_radians))

    def bear_gun_to(self, angle: int) -> None:
        """Turn the gun to ``angle`` degrees from the body's heading."""
        status = self._status
        self._turn_gun(normal_relative_angle(status.heading_radians + math.radians(angle)
                                             - status.gun_heading_radians))

    def turn_ahead_right(self, distance: int, degrees: int) -> None:
        """Move ``distance`` while turning ``degrees`` right, in a circle (JuniorRobotProxy.turnAndMove)."""
        self._turn_and_move(distance, math.radians(degrees))

    def turn_ahead_left(self, distance: int, degrees: int) -> None:
        """Move ``distance`` while turning ``degrees`` left."""
        self.turn_ahead_right(distance, -degrees)

    def turn_back_right(self, distance: int, degrees: int) -> None:
        """Move ``distance`` backward while turning ``degrees`` right (the body turns left, as in Robocode)."""
        self.turn_ahead_right(-distance, -degrees)

    def turn_back_left(self, distance: int, degrees: int) -> None:
        """Move ``distance`` backward while turning ``degrees`` left (the body turns right, as in Robocode)."""
        self.turn_ahead_right(-distance, degrees)

    def fire(self, power: float = 1) -> None:  # type: ignore[override]
        """Fire as soon as the gun is cool and has stopped turning (0.1 to 3); takes one turn."""
        self._junior_fire_power = float(power)
        self.execute_turn()

    def do_nothing(self, turns: int = 1) -> None:
        """Let ``turns`` turns pass."""
        for _ in range(int(turns)):
            self.execute_turn()

    def set_colors(self, body: int | tuple | None = None, gun: int | tuple | None = None,  # type: ignore[override]
                   radar: int | tuple | None = None, bullet: int | tuple | None = None,
                   scan: int | tuple | None = None) -> None:
        """Body, gun and radar colours (and bullet and scan arc): 0xRRGGBB (``self.green``) or RGB tuples."""
        super().set_colors(*(None if c is None else _rgb(c) for c in (body, gun, radar, bullet, scan)))

    # --- the machinery: Robocode's InnerEventHandler ------------------------------------------------------------
    def _attach(self, *args: object) -> None:
        super()._attach(*args)  # type: ignore[arg-type]
        self._junior_fire_power = 0.0
        self._current_turn = -1
        manager = self._events
        manager.handlers = {"on_status": self._status_update, "on_scanned_robot": self._scanned,
                            "on_hit_by_bullet": self._hit_by_bullet, "on_hit_robot": self._hit_robot,
                            "on_hit_wall": self._hit_wall, "on_robot_death": self._robot_death}
        manager.wants_status = True
        manager.paints = False

    def _set_painting(self, enabled: bool) -> None:
        """A junior robot cannot paint (it is no IPaintRobot in Robocode)."""
        super()._set_painting(False)

    def _main(self) -> None:
        self.field_width = _rounded(self._statics.battle_field_width)
        self.field_height = _rounded(self._statics.battle_field_height)
        while True:
            last_turn = self._current_turn
            self.run()
            if last_turn == self._current_turn:
                self.scan()  # a run() that took no turn: spend one rescanning

    def _turn_and_move(self, distance: float, radians: float) -> None:
        if distance == 0:
            self._turn_body(radians)
            return
        commands = self._commands
        saved_velocity, saved_turn_rate = commands.max_velocity, commands.max_turn_rate
        max_velocity, turns = curve_plan(distance, radians)
        abs_distance = abs(distance)
        commands.max_velocity = min(abs(max_velocity), rules.MAX_VELOCITY)
        self._set_move(distance)
        self._set_turn_body(radians)
        for _ in range(turns, -1, -1):
            commands.max_turn_rate = min(abs(self._status.velocity * radians / abs_distance), rules.MAX_TURN_RATE)
            self.execute_turn()
        commands.max_velocity, commands.max_turn_rate = saved_velocity, saved_turn_rate

    def _status_update(self, event: Event) -> None:
        status = event.status  # type: ignore[attr-defined]
        self.others = status.others
        self.energy = max(1, _rounded(status.energy))
        self.robot_x = _rounded(status.x)
        self.robot_y = _rounded(status.y)
        heading = self.get_heading()
        gun_heading = self.get_gun_heading()
        self.heading = _rounded(heading)
        self.gun_heading = _rounded(gun_heading)
        # Robocode normalises the degree difference with the radian function: kept as it is
        self.gun_bearing = _rounded(normal_relative_angle(gun_heading - heading))
        self.gun_ready = status.gun_heat <= 0
        self._current_turn = event.time
        if (self._junior_fire_power > 0 and self.gun_ready and self._commands.gun_turn_remaining == 0
                and self._set_fire(self._junior_fire_power) is not None):
            self.gun_ready = False
            self._junior_fire_power = 0.0
        self.scanned_distance = self.scanned_angle = self.scanned_bearing = -1
        self.scanned_velocity = -99
        self.scanned_heading = self.scanned_energy = -1
        self.hit_by_bullet_angle = self.hit_by_bullet_bearing = -1
        self.hit_robot_angle = self.hit_robot_bearing = -1
        self.hit_wall_angle = self.hit_wall_bearing = -1

    def _absolute_degrees(self, bearing_radians: float) -> int:
        return _rounded(math.degrees(normal_absolute_angle(self._status.heading_radians + bearing_radians)))

    def _scanned(self, event: Event) -> None:
        self.scanned_distance = _rounded(event.distance)  # type: ignore[attr-defined]
        self.scanned_energy = max(1, _rounded(event.energy))  # type: ignore[attr-defined]
        self.scanned_angle = self._absolute_degrees(event.bearing_radians)  # type: ignore[attr-defined]
        self.scanned_bearing = _rounded(event.bearing)  # type: ignore[attr-defined]
        self.scanned_heading = _rounded(event.heading)  # type: ignore[attr-defined]
        self.scanned_velocity = _rounded(event.velocity)  # type: ignore[attr-defined]
        self.on_scanned_robot()

    def _hit_by_bullet(self, event: Event) -> None:
        self.hit_by_bullet_angle = self._absolute_degrees(event.bearing_radians)  # type: ignore[attr-defined]
        self.hit_by_bullet_bearing = _rounded(event.bearing)  # type: ignore[attr-defined]
        self.on_hit_by_bullet()

    def _hit_robot(self, event: Event) -> None:
        self.hit_robot_angle = self._absolute_degrees(event.bearing_radians)  # type: ignore[attr-defined]
        self.hit_robot_bearing = _rounded(event.bearing)  # type: ignore[attr-defined]
        self.on_hit_robot()

    def _hit_wall(self, event: Event) -> None:
        self.hit_wall_angle = self._absolute_degrees(event.bearing_radians)  # type: ignore[attr-defined]
        self.hit_wall_bearing = _rounded(event.bearing)  # type: ignore[attr-defined]
        self.on_hit_wall()

    def _robot_death(self, event: Event) -> None:
        self.others = self._status.others
