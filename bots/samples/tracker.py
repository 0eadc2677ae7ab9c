"""Port of Robocode's sample.Tracker (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot, colors
from bots.utils import normal_relative_angle_degrees

if TYPE_CHECKING:
    from arena.events import HitRobotEvent, ScannedRobotEvent, WinEvent


class Tracker(Robot):
    """Tracker: locks onto a robot, moves close, fires when close."""

    count: int = 0  # Keeps track of how long we've been searching for our target
    gun_turn_amt: float = 0.0  # How much to turn our gun when searching
    track_name: str | None = None  # Name of the robot we're currently tracking

    def run(self) -> None:
        """Tracker's main run function."""
        # Set colors
        self.set_body_color((128, 128, 50))
        self.set_gun_color((50, 50, 20))
        self.set_radar_color((200, 200, 70))
        self.set_scan_color(colors.WHITE)
        self.set_bullet_color(colors.BLUE)

        # Prepare gun
        self.track_name = None  # Initialize to not tracking anyone
        self.set_adjust_gun_for_robot_turn(True)  # Keep the gun still when we turn
        self.gun_turn_amt = 10  # Initialize gun turn to 10

        # Loop forever
        while True:
            # turn the Gun (looks for enemy)
            self.turn_gun_right(self.gun_turn_amt)
            # Keep track of how long we've been looking
            self.count += 1
            # If we've haven't seen our target for 2 turns, look left
            if self.count > 2:
                self.gun_turn_amt = -10
            # If we still haven't seen our target for 5 turns, look right
            if self.count > 5:
                self.gun_turn_amt = 10
            # If we *still* haven't seen our target after 10 turns, find another target
            if self.count > 11:
                self.track_name = None

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """Here's the good stuff."""
        # If we have a target, and this isn't it, return immediately so we can get more ScannedRobotEvents.
        if self.track_name is not None and event.name != self.track_name:
            return

        # If we don't have a target, well, now we do!
        if self.track_name is None:
            self.track_name = event.name
            self.out.print("Tracking " + self.track_name)
        # This is our target.  Reset count (see the run method)
        self.count = 0
        # If our target is too far away, turn and move toward it.
        if event.distance > 150:
            self.gun_turn_amt = normal_relative_angle_degrees(
                event.bearing + (self.get_heading() - self.get_radar_heading())
            )

            self.turn_gun_right(self.gun_turn_amt)  # Try changing these to set_turn_gun_right,
            self.turn_right(event.bearing)  # and see how much Tracker improves...
            # (you'll have to make Tracker an AdvancedRobot)
            self.ahead(event.distance - 140)
            return

        # Our target is close.
        self.gun_turn_amt = normal_relative_angle_degrees(
            event.bearing + (self.get_heading() - self.get_radar_heading())
        )
        self.turn_gun_right(self.gun_turn_amt)
        self.fire(3)

        # Our target is too close!  Back up.
        if event.distance < 100:
            if event.bearing > -90 and event.bearing <= 90:
                self.back(40)
            else:
                self.ahead(40)
        self.scan()

    def on_hit_robot(self, event: HitRobotEvent) -> None:
        """Set him as our new target."""
        # Only print if he's not already our target.
        if self.track_name is not None and self.track_name != event.name:
            self.out.print("Tracking " + event.name + " due to collision")
        # Set the target
        self.track_name = event.name
        # Back up a bit.
        # Note:  We won't get scan events while we're doing this!
        # An AdvancedRobot might use set_back(); execute();
        self.gun_turn_amt = normal_relative_angle_degrees(
            event.bearing + (self.get_heading() - self.get_radar_heading())
        )
        self.turn_gun_right(self.gun_turn_amt)
        self.fire(3)
        self.back(50)

    def on_win(self, event: WinEvent) -> None:
        """Do a victory dance."""
        for _ in range(50):
            self.turn_right(30)
            self.turn_left(30)
