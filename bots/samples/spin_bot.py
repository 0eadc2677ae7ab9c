"""Port of Robocode's sample.SpinBot (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import AdvancedRobot, colors

if TYPE_CHECKING:
    from arena.events import HitRobotEvent, ScannedRobotEvent


class SpinBot(AdvancedRobot):
    """SpinBot: moves in a circle, firing hard when an enemy is detected."""

    def run(self) -> None:
        """Circle."""
        # Set colors
        self.set_body_color(colors.BLUE)
        self.set_gun_color(colors.BLUE)
        self.set_radar_color(colors.BLACK)
        self.set_scan_color(colors.YELLOW)

        # Loop forever
        while True:
            # Tell the game that when we take move, we'll also want to turn right... a lot.
            self.set_turn_right(10000)
            # Limit our speed to 5
            self.set_max_velocity(5)
            # Start moving (and turning)
            self.ahead(10000)
            # Repeat.

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire hard!"""
        self.fire(3)

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """If it's our fault, we'll stop turning and moving, so we need to turn again to keep spinning."""
        if event.bearing > -10 and event.bearing < 10:
            self.fire(3)
        if event.is_my_fault:
            self.turn_right(10)
