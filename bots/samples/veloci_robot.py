"""Port of Robocode's sample.VelociRobot (Joshua Galecki)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import RateControlRobot

if TYPE_CHECKING:
    from arena.events import HitByBulletEvent, HitWallEvent, ScannedRobotEvent


class VelociRobot(RateControlRobot):
    """VelociRobot: a sample of a robot using the RateControlRobot class."""

    turn_counter: int = 0

    def run(self) -> None:
        """Forward at 4 for 32 turns, backward at 6 for 32 turns, gun turning at 15 deg/turn."""
        self.turn_counter = 0
        self.set_gun_rotation_rate(15)

        while True:
            if self.turn_counter % 64 == 0:
                # Straighten out, if we were hit by a bullet and are turning
                self.set_turn_rate(0)
                # Go forward with a velocity of 4
                self.set_velocity_rate(4)
            if self.turn_counter % 64 == 32:
                # Go backwards, faster
                self.set_velocity_rate(-6)
            self.turn_counter += 1
            self.execute()

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire."""
        self.fire(1)

    def on_hit_by_bullet(self, event: HitByBulletEvent) -> None:
        """Turn to confuse the other robot."""
        self.set_turn_rate(5)

    def on_hit_wall(self, event: HitWallEvent) -> None:
        """Move away from the wall."""
        self.set_velocity_rate(-1 * self.get_velocity_rate())
