"""Port of Robocode's sample.Corners (Mathew A. Nelson, Flemming N. Larsen), as in Robocode 1.9.3.9."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot, colors
from bots.utils import normal_relative_angle_degrees

if TYPE_CHECKING:
    from arena.events import DeathEvent, ScannedRobotEvent


class Corners(Robot):
    """Corners: moves to a corner, then swings the gun back and forth; if it dies, it tries a new corner."""

    others: int = 0  # Number of other robots in the game
    corner: int = 0  # Which corner we are currently using (Java static: it keeps it between rounds)
    stop_when_see_robot: bool = False  # See go_corner()

    def run(self) -> None:
        """Corners' main run function."""
        # Set colors
        self.set_body_color(colors.RED)
        self.set_gun_color(colors.BLACK)
        self.set_radar_color(colors.YELLOW)
        self.set_bullet_color(colors.GREEN)
        self.set_scan_color(colors.GREEN)

        # Save # of other bots
        self.others = self.get_others()

        # Move to a corner
        self.go_corner()

        # Initialize gun turn speed to 3
        gun_increment = 3

        # Spin gun back and forth
        while True:
            for _ in range(30):
                self.turn_gun_left(gun_increment)
            gun_increment *= -1

    def go_corner(self) -> None:
        """A very inefficient way to get to a corner.  Can you do better?"""
        # We don't want to stop when we're just turning...
        self.stop_when_see_robot = False
        # turn to face the wall to the "right" of our desired corner.
        self.turn_right(normal_relative_angle_degrees(self.corner - self.get_heading()))
        # Ok, now we don't want to crash into any robot in our way...
        self.stop_when_see_robot = True
        # Move to that wall
        self.ahead(5000)
        # Turn to face the corner
        self.turn_left(90)
        # Move to the corner
        self.ahead(5000)
        # Turn gun to starting point
        self.turn_gun_left(90)

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Stop and fire!"""
        # Should we stop, or just fire?
        if self.stop_when_see_robot:
            # Stop everything!  You can safely call stop multiple times.
            self.stop()
            # Call our custom firing method
            self.smart_fire(event.distance)
            # Look for another robot.
            # NOTE:  If you call scan() inside on_scanned_robot, and it sees a robot,
            # the game will interrupt the event handler and start it over
            self.scan()
            # We won't get here if we saw another robot.
            # Okay, we didn't see another robot... start moving or turning again.
            self.resume()
        else:
            self.smart_fire(event.distance)

    def smart_fire(self, robot_distance: float) -> None:
        """Custom fire method that determines firepower based on distance."""
        if robot_distance > 200 or self.get_energy() < 15:
            self.fire(1)
        elif robot_distance > 50:
            self.fire(2)
        else:
            self.fire(3)

    def on_death(self, event: DeathEvent) -> None:
        """We died.  Decide whether to try a different corner next game."""
        # Well, others should never be 0, but better safe than sorry.
        if self.others == 0:
            return

        # If 75% of the robots are still alive when we die, we'll switch corners.
        # (1.9.3.9's test, kept as shipped: it switches unless 75% of the others were killed.)
        if (self.others - self.get_others()) / self.others < 0.75:
            type(self).corner += 90
            if self.corner == 270:
                type(self).corner = -90
            self.out.print("I died and did poorly... switching corner to " + str(self.corner))
        else:
            self.out.print("I died but did well.  I will still use corner " + str(self.corner))
