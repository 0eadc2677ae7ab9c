"""Port of Robocode's sample.Walls (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot, colors

if TYPE_CHECKING:
    from arena.events import HitRobotEvent, ScannedRobotEvent


class Walls(Robot):
    """Walls: moves around the outer edge with the gun facing in."""

    peek: bool = False  # Don't turn if there's a robot there
    move_amount: float = 0.0  # How much to move

    def run(self) -> None:
        """Move around the walls."""
        # Set colors
        self.set_body_color(colors.BLACK)
        self.set_gun_color(colors.BLACK)
        self.set_radar_color(colors.ORANGE)
        self.set_bullet_color(colors.CYAN)
        self.set_scan_color(colors.CYAN)

        # Initialize move_amount to the maximum possible for this battlefield.
        self.move_amount = max(self.get_battle_field_width(), self.get_battle_field_height())
        # Initialize peek to false
        self.peek = False

        # turn_left to face a wall.
        # get_heading() % 90 means the remainder of get_heading() divided by 90.
        self.turn_left(self.get_heading() % 90)
        self.ahead(self.move_amount)
        # Turn the gun to turn right 90 degrees.
        self.peek = True
        self.turn_gun_right(90)
        self.turn_right(90)

        while True:
            # Look before we turn when ahead() completes.
            self.peek = True
            # Move up the wall
            self.ahead(self.move_amount)
            # Don't look now
            self.peek = False
            # Turn to the next wall
            self.turn_right(90)

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """Move away a bit."""
        # If he's in front of us, set back up a bit.
        if event.bearing > -90 and event.bearing < 90:
            self.back(100)
        else:  # else he's in back of us, so set ahead a bit.
            self.ahead(100)

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire!"""
        self.fire(2)
        # Note that scan is called automatically when the robot is moving.
        # By calling it manually here, we make sure we generate another scan event if there's a robot on the
        # next wall, so that we do not start moving up it until it's gone.
        if self.peek:
            self.scan()
