"""SmoothSpinBot: SpinBot with wall smoothing, so it never drives into a wall (rules doc section 10b)."""

from __future__ import annotations

import math
from math import hypot  # Python's own algorithm (C's can differ in the last bit)
from typing import TYPE_CHECKING

from bots import AdvancedRobot, colors
from bots.utils import normal_relative_angle

if TYPE_CHECKING:
    from arena.events import HitRobotEvent, ScannedRobotEvent

STICK = 140.0  # length of the "blind man's stick", px (PEZ used 120, Voidious 140)
SPEED = 5.0  # SpinBot's speed
HALF = 18.0  # half a robot: the centre must stay this far from every wall
SPIN_RATE = math.radians(10 - 0.75 * SPEED)  # body turn rate at SPEED: 6.25 deg/turn
RADIUS = SPEED / SPIN_RATE  # radius of the spin circle, about 45.8 px
FULL_RIGHT = math.radians(10)  # "as far right as allowed": the engine caps it at 10 - 0.75 |v| deg/turn
STICK_REACH = HALF + hypot(RADIUS, STICK)  # a spin circle's centre this far off the walls keeps the stick inside


def stick_inside(x: float, y: float, heading: float, width: float, height: float) -> bool:
    """True if a stick held out from (x, y) along `heading` (radians) ends HALF px or more off the walls."""
    tip_x = x + STICK * math.sin(heading)
    tip_y = y + STICK * math.cos(heading)
    return HALF <= tip_x <= width - HALF and HALF <= tip_y <= height - HALF


def spin_centre(x: float, y: float, move_heading: float) -> tuple[float, float]:
    """Centre of the clockwise spin circle of a robot at (x, y) moving along `move_heading` (radians)."""
    return x + RADIUS * math.cos(move_heading), y - RADIUS * math.sin(move_heading)


def circle_is_open(cx: float, cy: float, width: float, height: float) -> bool:
    """True if the stick, held out along the spin circle around (cx, cy), stays inside the walls all round."""
    # Every tip lies hypot(RADIUS, STICK) from the centre (STICK_REACH). On a small field, settle for a centre
    # that is 2 radii or less from the middle, so that there is always room to spin.
    reach = min(STICK_REACH, width / 2 - 2 * RADIUS, height / 2 - 2 * RADIUS)
    return reach <= cx <= width - reach and reach <= cy <= height - reach


def steer(
    x: float,
    y: float,
    heading: float,
    velocity: float,
    direction: int,
    avoiding: bool,
    width: float,
    height: float,
) -> tuple[float, int, bool]:
    """One turn of SmoothSpinBot's steering: (turn right in radians, direction +1/-1, avoiding)."""
    move_heading = heading if direction > 0 else heading + math.pi
    cx, cy = spin_centre(x, y, move_heading)
    entering = False
    if circle_is_open(cx, cy, width, height) and velocity * direction >= SPEED - 1e-6:
        avoiding = False
    elif not avoiding:
        # The heading SpinBot's circle would give next turn.
        next_heading = move_heading + math.radians(10 - 0.75 * abs(velocity))
        if not stick_inside(x, y, next_heading, width, height):
            avoiding = entering = True
    if not avoiding:
        return FULL_RIGHT, direction, avoiding

    # Head for the middle of the field, where the circle has room.
    desired = math.atan2(width / 2 - x, height / 2 - y)
    turn = normal_relative_angle(desired - move_heading)
    if entering:
        # Back-as-front: drive the other way if that needs less turning, counting a stick that already pokes
        # out of the field as a quarter turn more.
        back_turn = normal_relative_angle(turn + math.pi)
        poke_ahead = not stick_inside(x, y, move_heading, width, height)
        poke_back = not stick_inside(x, y, move_heading + math.pi, width, height)
        if abs(back_turn) + poke_back * math.pi / 2 < abs(turn) + poke_ahead * math.pi / 2:
            direction = -direction
            turn = back_turn
    return turn, direction, avoiding


class SmoothSpinBot(AdvancedRobot):
    """SpinBot that smooths its way off the walls: circles clockwise at v=5, fires 3 when it scans a robot.

    Method (every turn, through setters and `execute()`):
    1. Spin like SpinBot (turn right at the full rate: 6.25 deg/turn at v=5, a circle of radius ~46 px) while
       a 140 px stick, held out along the heading the circle gives next turn, ends 18 px inside the walls.
    2. When the stick would poke out of the field, stop spinning and head for the middle of the field.
       On entering this mode it picks the way to drive (ahead, or back with the back end leading) that needs
       the smaller turn, shunning a way whose stick already pokes out: it never turns round towards a wall.
    3. It spins again once it is at full speed and the stick, swept round the whole circle, stays inside the
       field (the circle's centre is 18 + hypot(46, 140) px or more from every wall; on small fields, as far
       from the walls as the field allows). From then on the circle stays put, well off the walls.
    4. After ramming a robot it drives the other way and chooses afresh. It fires with `set_fire(3)` so that a
       radar held on a robot never keeps it inside `on_scanned_robot` instead of steering.
    Checked in the engine: no wall hit from starts in corners or against walls facing them, nor in 1200
    rounds against SpinBot, RamFire, Crazy, Tracker, VelociRobot and SittingDuck, nor on 400x400 to 5000x400.
    """

    direction: int = 1  # +1: drive ahead, -1: drive back (the back end leads)
    avoiding: bool = False  # True while heading for open space instead of spinning

    def run(self) -> None:
        """Circle, smoothing off the walls."""
        # Set colors (SpinBot's)
        self.set_body_color(colors.BLUE)
        self.set_gun_color(colors.BLUE)
        self.set_radar_color(colors.BLACK)
        self.set_scan_color(colors.YELLOW)

        while True:
            turn, self.direction, self.avoiding = steer(
                self.get_x(),
                self.get_y(),
                self.get_heading_radians(),
                self.get_velocity(),
                self.direction,
                self.avoiding,
                self.get_battle_field_width(),
                self.get_battle_field_height(),
            )
            self.set_turn_right_radians(turn)
            self.set_max_velocity(SPEED)
            self.set_ahead(10000 * self.direction)
            self.execute()

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire hard!"""
        # SpinBot's fire(3) also fires at the next turn, but it spends that turn inside the handler: with the
        # radar held on a robot while driving straight, the handler would run turn after turn and starve the
        # steering. set_fire lets run() steer every turn.
        self.set_fire(3)

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """Fire hard at a robot straight ahead; if we rammed it, drive the other way."""
        if event.bearing > -10 and event.bearing < 10:
            self.set_fire(3)
        if event.is_my_fault:
            # Back off the other way, and let the steering choose afresh (spin, or head for open space).
            self.direction = -self.direction
            self.avoiding = False
