"""Port of Robocode's samplesentry.BorderGuard (Flemming N. Larsen), the sentry sample of Robocode 1.9.3.9.

It paints: the enemies' scanned and predicted positions, and its target, in see-through colours.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from typing import TYPE_CHECKING

from arena import rules
from bots import AdvancedRobot, BorderSentry
from bots.utils import java_div, java_int, normal_relative_angle

if TYPE_CHECKING:
    from arena.events import RobotDeathEvent, ScannedRobotEvent
    from arena.paint import Graphics

FIREPOWER = 3.0  # Max. power => violent as this robot can afford it!
HALF_ROBOT_SIZE = 18.0  # Robot size is 36x36 units, so the half size is 18 units


class RobotData:
    """What BorderGuard knows of one scanned robot."""

    def __init__(self, guard: BorderGuard, event: ScannedRobotEvent) -> None:
        self.guard = guard
        self.name = event.name
        self.update(event)
        self.target_x, self.target_y = self.scanned_x, self.scanned_y

    def update(self, event: ScannedRobotEvent) -> None:
        guard = self.guard
        angle = guard.get_heading_radians() + event.bearing_radians
        self.scanned_x = guard.get_x() + math.sin(angle) * event.distance
        self.scanned_y = guard.get_y() + math.cos(angle) * event.distance
        self.scanned_velocity = event.velocity
        self.scanned_heading = event.heading_radians


class BorderGuard(AdvancedRobot, BorderSentry):
    """BorderGuard: a sentry that guards the border, moving along it and firing at the nearest predicted target."""

    def run(self) -> None:
        """Initialise, then handle radar, gun and movement every turn."""
        # Java's LinkedHashMap in access order: reading an entry moves it to the end
        self.enemy_map: OrderedDict[str, RobotData] = OrderedDict()
        self.scan_dir = 1.0
        self.oldest_scanned: RobotData | None = None
        self.target: RobotData | None = None
        self.last_direction_shift = 0
        self.direction = 1
        self.initialize()
        while True:
            self.handle_radar()
            self.handle_gun()
            self.move_robot()
            self.scan()

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Keep track of every robot but the sentries."""
        if not event.is_sentry_robot:
            self.update_enemy_map(event)
            self.update_scan_direction(event)
            self.update_enemy_target_positions()

    def on_robot_death(self, event: RobotDeathEvent) -> None:
        """Forget a dead robot."""
        self.enemy_map.pop(event.name, None)
        if self.oldest_scanned is not None and self.oldest_scanned.name == event.name:
            self.oldest_scanned = None
        if self.target is not None and self.target.name == event.name:
            self.target = None

    def on_paint(self, g: Graphics) -> None:
        """Scanned positions and predicted targets (green and yellow), the target in orange and red."""
        g.set_stroke(2)
        color1, color2 = (0x00, 0xFF, 0x00, 0x40), (0xFF, 0xFF, 0x00, 0x40)
        for robot in self.enemy_map.values():
            self.fill_circle(g, robot.scanned_x, robot.scanned_y, color1)
            self.fill_circle(g, robot.target_x, robot.target_y, color2)
            g.set_color(color1)
            g.draw_line(java_int(robot.scanned_x), java_int(robot.scanned_y), java_int(robot.target_x),
                        java_int(robot.target_y))
        target = self.target
        if target is not None:
            color1, color2 = (0xFF, 0x7F, 0x00, 0x40), (0xFF, 0x00, 0x00, 0x80)
            self.fill_circle(g, target.scanned_x, target.scanned_y, color1)
            self.fill_circle(g, target.target_x, target.target_y, color2)
            g.set_color(color1)
            g.draw_line(java_int(target.scanned_x), java_int(target.scanned_y), java_int(target.target_x),
                        java_int(target.target_y))

    def initialize(self) -> None:
        self.set_adjust_radar_for_gun_turn(True)
        self.set_adjust_gun_for_robot_turn(True)
        self.set_colors(body=(0x5C, 0x33, 0x17), gun=(0x45, 0x8B, 0x74), radar=(0xD2, 0x69, 0x1E),
                        bullet=(0xFF, 0xD3, 0x9B), scan=(0xCA, 0xFF, 0x70))

    def handle_radar(self) -> None:
        self.set_turn_radar_right_radians(self.scan_dir * math.inf)

    def handle_gun(self) -> None:
        self.update_target()
        self.update_gun_direction()
        self.fire_gun_when_ready()

    def move_robot(self) -> None:
        new_direction = self.direction
        target = self.target
        if target is not None:
            border_range = self.get_sentry_border_size() - 20
            horizontal = vertical = False
            new_heading = self.get_heading_radians()
            if self.get_y() < border_range or self.get_y() > self.get_battle_field_height() - border_range:
                horizontal = True
            if self.get_x() < border_range or self.get_x() > self.get_battle_field_width() - border_range:
                vertical = True
            if horizontal and vertical and abs(target.target_x - self.get_x()) <= abs(target.target_y - self.get_y()):
                horizontal = False  # Do not move horizontally => move vertically
            if horizontal:
                new_heading -= math.pi / 2
            self.set_turn_left_radians(normal_relative_angle(new_heading))
            if abs(self.get_turn_remaining()) < 1 or abs(self.get_velocity()) < 0.01:
                delta = target.target_x - self.get_x() if horizontal else target.target_y - self.get_y()
                self.set_ahead(delta)
                new_direction = 1 if delta > 0 else -1
                if self.get_time() - self.last_direction_shift > 10:
                    if abs(self.get_velocity()) < 1:
                        new_direction = self.direction * -1
                    if new_direction != self.direction:
                        self.direction = new_direction
                        self.last_direction_shift = self.get_time()
        self.set_ahead(100 * self.direction)

    def update_enemy_map(self, event: ScannedRobotEvent) -> None:
        scanned = self.enemy_map.get(event.name)
        if scanned is None:
            self.enemy_map[event.name] = RobotData(self, event)
        else:
            self.enemy_map.move_to_end(event.name)
            scanned.update(event)

    def update_scan_direction(self, event: ScannedRobotEvent) -> None:
        oldest = self.oldest_scanned
        if (oldest is None or event.name == oldest.name) and len(self.enemy_map) == self.get_others():
            oldest_robot = next(iter(self.enemy_map.values()))
            self.scan_dir = self.bearing_to(self.get_radar_heading_radians(), oldest_robot.scanned_x,
                                            oldest_robot.scanned_y)

    def update_enemy_target_positions(self) -> None:
        for enemy in self.enemy_map.values():
            bullet_speed = rules.bullet_speed(FIREPOWER)
            ex, ey, ev, eh = enemy.scanned_x, enemy.scanned_y, enemy.scanned_velocity, enemy.scanned_heading
            a_ = (ex - self.get_x()) / bullet_speed
            b_ = (ey - self.get_y()) / bullet_speed
            c_ = ev / bullet_speed * math.sin(eh)
            d_ = ev / bullet_speed * math.cos(eh)
            a = a_ * a_ + b_ * b_
            b = 2 * (a_ * c_ + b_ * d_)
            c = c_ * c_ + d_ * d_ - 1
            discrim = b * b - 4 * a * c
            if discrim >= 0:
                t1 = java_div(2 * a, -b - math.sqrt(discrim))
                t2 = java_div(2 * a, -b + math.sqrt(discrim))
                t = min(t1, t2) if min(t1, t2) >= 0 else max(t1, t2)
                target_x = ex + ev * t * math.sin(eh)
                target_y = ey + ev * t * math.cos(eh)
                enemy.target_x = _limit(target_x, HALF_ROBOT_SIZE, self.get_battle_field_width() - HALF_ROBOT_SIZE)
                enemy.target_y = _limit(target_y, HALF_ROBOT_SIZE, self.get_battle_field_height() - HALF_ROBOT_SIZE)

    def update_target(self) -> None:
        self.target = None
        targets = [r for r in self.enemy_map.values() if not self.is_outside_attack_range(r.target_x, r.target_y)]
        min_dist = math.inf
        for robot in targets:
            dist = self.distance_to(robot.target_x, robot.target_y)
            if dist < min_dist:
                min_dist = dist
                self.target = robot
        if self.target is None and targets:
            self.target = targets[0]

    def update_gun_direction(self) -> None:
        if self.target is not None:
            self.set_turn_gun_right_radians(self.bearing_to(self.get_gun_heading_radians(), self.target.target_x,
                                                            self.target.target_y))

    def fire_gun_when_ready(self) -> None:
        if self.target is not None:
            dist = self.distance_to(self.target.target_x, self.target.target_y)
            angle = math.atan(java_div(HALF_ROBOT_SIZE, dist))
            if abs(self.get_gun_turn_remaining()) < angle:
                self.set_fire(FIREPOWER)

    def is_outside_attack_range(self, x: float, y: float) -> bool:
        border = self.get_sentry_border_size()
        return (border < x < self.get_battle_field_width() - border
                and border < y < self.get_battle_field_height() - border)

    def distance_to(self, x: float, y: float) -> float:
        return math.hypot(x - self.get_x(), y - self.get_y())

    def bearing_to(self, heading: float, x: float, y: float) -> float:
        return normal_relative_angle(math.atan2(x - self.get_x(), y - self.get_y()) - heading)

    @staticmethod
    def fill_circle(g: Graphics, x: float, y: float, color: tuple[int, int, int, int]) -> None:
        g.set_color(color)
        g.fill_oval(java_int(x) - 20, java_int(y) - 20, 40, 40)


def _limit(value: float, low: float, high: float) -> float:
    return min(high, max(low, value))
