"""Port of Robocode's sample.Crazy (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import AdvancedRobot, TurnCompleteCondition

if TYPE_CHECKING:
    from arena.events import HitRobotEvent, HitWallEvent, ScannedRobotEvent


class Crazy(AdvancedRobot):
    """Crazy: moves around in a crazy pattern."""

    moving_forward: bool = False

    def run(self) -> None:
        """Crazy's main run function."""
        # Set colors
        self.set_body_color((0, 200, 0))
        self.set_gun_color((0, 150, 50))
        self.set_radar_color((0, 100, 100))
        self.set_bullet_color((255, 255, 100))
        self.set_scan_color((255, 200, 200))

        # Loop forever
        while True:
            # Tell the game we will want to move ahead 40000 -- some large number
            self.set_ahead(40000)
            self.moving_forward = True
            # Tell the game we will want to turn right 90
            self.set_turn_right(90)
            # At this point, we have indicated to the game that *when we do something*, we will want to move
            # ahead and turn right.  That's what "set" means.  It is important to realize we have not done
            # anything yet!  In order to actually move, we'll want to call a method that takes real time, such
            # as wait_for.  wait_for actually starts the action -- we start moving and turning.
            # It will not return until we have finished turning.
            self.wait_for(TurnCompleteCondition(self))
            # Note:  We are still moving ahead now, but the turn is complete.
            # Now we'll turn the other way...
            self.set_turn_left(180)
            # ... and wait for the turn to finish ...
            self.wait_for(TurnCompleteCondition(self))
            # ... then the other way ...
            self.set_turn_right(180)
            # .. and wait for that turn to finish.
            self.wait_for(TurnCompleteCondition(self))
            # then back to the top to do it all again

    def on_hit_wall(self, event: HitWallEvent) -> None:
        """Handle collision with wall."""
        # Bounce off!
        self.reverse_direction()

    def reverse_direction(self) -> None:
        """Switch from ahead to back & vice versa."""
        if self.moving_forward:
            self.set_back(40000)
            self.moving_forward = False
        else:
            self.set_ahead(40000)
            self.moving_forward = True

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Fire!"""
        self.fire(1)

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """Back up!"""
        # If we're moving the other robot, reverse!
        if event.is_my_fault:
            self.reverse_direction()
