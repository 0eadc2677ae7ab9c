"""Port of Robocode's sample.MyFirstJuniorRobot (Flemming N. Larsen), the junior sample of Robocode 1.9.3.9."""

from __future__ import annotations

from bots.junior import JuniorRobot


class MyFirstJuniorRobot(JuniorRobot):
    """MyFirstJuniorRobot: a seesaw, spinning the gun at each end, firing at what it sees."""

    def run(self) -> None:
        """Seesaw forever."""
        self.set_colors(self.green, self.black, self.blue)
        while True:
            self.ahead(100)  # Move ahead 100
            self.turn_gun_right(360)  # Spin gun around
            self.back(100)  # Move back 100
            self.turn_gun_right(360)  # Spin gun around

    def on_scanned_robot(self) -> None:
        """Turn the gun towards the scanned robot and fire."""
        self.turn_gun_to(self.scanned_angle)
        self.fire(1)

    def on_hit_by_bullet(self) -> None:
        """Move ahead 100 while turning left, perpendicular to the bullet, so the seesaw might avoid the next."""
        self.turn_ahead_left(100, 90 - self.hit_by_bullet_bearing)
