"""Port of Robocode's sampleteam.MyFirstDroid (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from bots import Droid, TeamRobot
from bots.samples.my_first_leader import Point, RobotColors
from bots.utils import normal_relative_angle_degrees

if TYPE_CHECKING:
    from arena.events import MessageEvent


class MyFirstDroid(TeamRobot, Droid):
    """MyFirstDroid: no radar; it fires where its leader's messages say an enemy is, in the leader's colours."""

    def run(self) -> None:
        """Nothing to do but wait for orders."""
        self.out.print("MyFirstDroid ready.")

    def on_message_received(self, event: MessageEvent) -> None:
        """Fire at a point, or take the team's colours."""
        message = event.message
        if isinstance(message, Point):
            dx = message.x - self.get_x()
            dy = message.y - self.get_y()
            theta = math.degrees(math.atan2(dx, dy))
            self.turn_gun_right(normal_relative_angle_degrees(theta - self.get_gun_heading()))
            self.fire(3)
        elif isinstance(message, RobotColors):
            self.set_body_color(message.body_color)
            self.set_gun_color(message.gun_color)
            self.set_radar_color(message.radar_color)
            self.set_scan_color(message.scan_color)
            self.set_bullet_color(message.bullet_color)
