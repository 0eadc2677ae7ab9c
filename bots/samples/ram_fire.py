"""Port of Robocode's sample.RamFire (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot, colors

if TYPE_CHECKING:
    from arena.events import HitRobotEvent, ScannedRobotEvent


class RamFire(Robot):
    """RamFire: drives at robots trying to ram them; fires when it hits them."""

    turn_direction: int = 1  # Clockwise or counterclockwise

    def run(self) -> None:
        """Spin around looking for a target."""
        # Set colors
        self.set_body_color(colors.LIGHT_GRAY)
        self.set_gun_color(colors.GRAY)
        self.set_radar_color(colors.DARK_GRAY)

        while True:
            self.turn_right(5 * self.turn_direction)

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """We have a target.  Go get it."""
        if event.bearing >= 0:
            self.turn_direction = 1
        else:
            self.turn_direction = -1

        self.turn_right(event.bearing)
        self.ahead(event.distance + 5)
        self.scan()  # Might want to move ahead again!

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """Turn to face robot, fire hard, and ram him again!"""
        if event.bearing >= 0:
            self.turn_direction = 1
        else:
            self.turn_direction = -1
        self.turn_right(event.bearing)

        # Determine a shot that won't kill the robot...
        # We want to ram him instead for bonus points
        if event.energy > 16:
            self.fire(3)
        elif event.energy > 10:
            self.fire(2)
        elif event.energy > 4:
            self.fire(1)
        elif event.energy > 2:
            self.fire(0.5)
        elif event.energy > 0.4:
            self.fire(0.1)
        self.ahead(40)  # Ram him again!
