"""Port of Robocode's sample.MyFirstRobot (Mathew A. Nelson)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot

if TYPE_CHECKING:
    from arena.events import HitByBulletEvent, ScannedRobotEvent


class MyFirstRobot(Robot):
    """MyFirstRobot: moves in a seesaw motion, and spins the gun around at each end."""

    def run(self) -> None:
        """Seesaw."""
        while True:
            self.ahead(100)  # Move ahead 100
            self.turn_gun_right(360)  # Spin gun around
            self.back(100)  # Move back 100
            self.turn_gun_right(360)  # Spin gun around

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire when we see a robot."""
        self.fire(1)

    def on_hit_by_bullet(self, event: HitByBulletEvent) -> None:
        """We were hit!  Turn perpendicular to the bullet, so our seesaw might avoid a future shot."""
        self.turn_left(90 - event.bearing)
