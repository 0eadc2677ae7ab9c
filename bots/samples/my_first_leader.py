"""Port of Robocode's sampleteam.MyFirstLeader (Mathew A. Nelson, Flemming N. Larsen), with the team's messages
``Point`` and ``RobotColors``."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from bots import TeamRobot, colors

if TYPE_CHECKING:
    from arena.controller import Color
    from arena.events import HitByBulletEvent, ScannedRobotEvent


@dataclass(frozen=True)
class Point:
    """A point on the battlefield (sampleteam.Point): where the leader saw an enemy."""

    x: float
    y: float


@dataclass
class RobotColors:
    """The team's colours (sampleteam.RobotColors), which the leader sends to its droids."""

    body_color: Color | None = None
    gun_color: Color | None = None
    radar_color: Color | None = None
    scan_color: Color | None = None
    bullet_color: Color | None = None


class MyFirstLeader(TeamRobot):
    """MyFirstLeader: a seesaw that scans for enemies and sends their positions to its droids."""

    def run(self) -> None:
        """Send the team's colours, then seesaw with the radar spinning."""
        c = RobotColors(colors.RED, colors.RED, colors.RED, colors.YELLOW, colors.YELLOW)
        self.set_body_color(c.body_color)
        self.set_gun_color(c.gun_color)
        self.set_radar_color(c.radar_color)
        self.set_scan_color(c.scan_color)
        self.set_bullet_color(c.bullet_color)
        self.broadcast_message(c)  # send RobotColors to the entire team
        while True:
            self.set_turn_radar_right(10000)
            self.ahead(100)
            self.back(100)

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Send the enemy's position to the teammates (never fire on a teammate)."""
        if self.is_teammate(event.name):
            return
        enemy_bearing = self.get_heading() + event.bearing
        enemy_x = self.get_x() + event.distance * math.sin(math.radians(enemy_bearing))
        enemy_y = self.get_y() + event.distance * math.cos(math.radians(enemy_bearing))
        self.broadcast_message(Point(enemy_x, enemy_y))

    def on_hit_by_bullet(self, event: HitByBulletEvent) -> None:
        """Turn perpendicular to the bullet's path."""
        self.turn_left(90 - event.bearing)
