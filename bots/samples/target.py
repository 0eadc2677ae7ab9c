"""Port of Robocode's sample.Target (Mathew A. Nelson, Flemming N. Larsen)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bots import AdvancedRobot, Condition, colors

if TYPE_CHECKING:
    from arena.events import CustomEvent


class Target(AdvancedRobot):
    """Target: sits still and moves every time its energy drops by 20; demonstrates custom events."""

    trigger: int = 0  # Keeps track of when to move

    def run(self) -> None:
        """Target's run method."""
        # Set colors
        self.set_body_color(colors.WHITE)
        self.set_gun_color(colors.WHITE)
        self.set_radar_color(colors.WHITE)

        # Initially, we'll move when life hits 80
        self.trigger = 80
        # Add a custom event named "trigger hit",
        self.add_custom_event(Condition("triggerhit", test=lambda: self.get_energy() <= self.trigger))

    def on_custom_event(self, event: CustomEvent) -> None:
        """Move when our custom event "triggerhit" goes off."""
        # If our custom event "triggerhit" went off,
        if event.condition.name == "triggerhit":
            # Adjust the trigger value, or else the event will fire again and again and again...
            self.trigger -= 20
            self.out.print(f"Ouch, down to {int(self.get_energy() + 0.5)} energy.")
            # move around a bit.
            self.turn_left(65)
            self.ahead(100)
