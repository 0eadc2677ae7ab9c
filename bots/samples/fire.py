"""Port of Robocode's sample.Fire (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot, colors
from bots.utils import normal_relative_angle_degrees

if TYPE_CHECKING:
    from arena.events import HitByBulletEvent, HitRobotEvent, ScannedRobotEvent


class Fire(Robot):
    """Fire: sits still, spins its gun around, moves when hit."""

    dist: int = 50  # distance to move when we're hit

    def run(self) -> None:
        """Fire's main run function."""
        # Set colors
        self.set_body_color(colors.ORANGE)
        self.set_gun_color(colors.ORANGE)
        self.set_radar_color(colors.RED)
        self.set_scan_color(colors.RED)
        self.set_bullet_color(colors.RED)

        # Spin the gun around slowly... forever
        while True:
            self.turn_gun_right(5)

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire!"""
        # If the other robot is close by, and we have plenty of life, fire hard!
        if event.distance < 50 and self.get_energy() > 50:
            self.fire(3)
        else:  # otherwise, fire 1.
            self.fire(1)
        # Call scan again, before we turn the gun
        self.scan()

    def on_hit_by_bullet(self, event: HitByBulletEvent) -> None:
        """Turn perpendicular to the bullet, and move a bit."""
        self.turn_right(normal_relative_angle_degrees(90 - (self.get_heading() - event.heading)))

        self.ahead(self.dist)
        self.dist *= -1
        self.scan()

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """Aim at it.  Fire Hard!"""
        turn_gun_amt = normal_relative_angle_degrees(
            event.bearing + self.get_heading() - self.get_gun_heading()
        )

        self.turn_gun_right(turn_gun_amt)
        self.fire(3)
