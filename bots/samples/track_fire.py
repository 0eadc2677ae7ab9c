"""Port of Robocode's sample.TrackFire (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import Robot, colors
from bots.utils import normal_relative_angle_degrees

if TYPE_CHECKING:
    from arena.events import ScannedRobotEvent, WinEvent


class TrackFire(Robot):
    """TrackFire: sits still; tracks and fires at the nearest robot it sees."""

    def run(self) -> None:
        """TrackFire's run method."""
        # Set colors
        self.set_body_color(colors.PINK)
        self.set_gun_color(colors.PINK)
        self.set_radar_color(colors.PINK)
        self.set_scan_color(colors.PINK)
        self.set_bullet_color(colors.PINK)
        # Loop forever
        while True:
            self.turn_gun_right(10)  # Scans automatically

    def on_scanned_robot(self, event: ScannedRobotEvent) -> None:
        """We have a target.  Go get it."""
        # Calculate exact location of the robot
        absolute_bearing = self.get_heading() + event.bearing
        bearing_from_gun = normal_relative_angle_degrees(absolute_bearing - self.get_gun_heading())

        # If it's close enough, fire!
        if abs(bearing_from_gun) <= 3:
            self.turn_gun_right(bearing_from_gun)
            # We check gun heat here, because calling fire() uses a turn, which could cause us to lose track
            # of the other robot.
            if self.get_gun_heat() == 0:
                self.fire(min(3 - abs(bearing_from_gun), self.get_energy() - 0.1))
        else:  # otherwise just set the gun to turn.
            # Note:  This will have no effect until we call scan()
            self.turn_gun_right(bearing_from_gun)
        # Generates another scan event if we see a robot.
        # We only need to call this if the gun (and therefore radar) are not turning.  Otherwise, scan is
        # called automatically.
        if bearing_from_gun == 0:
            self.scan()

    def on_win(self, event: WinEvent) -> None:
        """Victory dance."""
        self.turn_right(36000)
