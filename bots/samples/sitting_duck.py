"""Port of Robocode's sample.SittingDuck (Mathew A. Nelson, Flemming N. Larsen, Andrew Magargle)."""

from __future__ import annotations

from bots import AdvancedRobot, colors


class SittingDuck(AdvancedRobot):
    """SittingDuck: along with sitting still doing nothing, this robot demonstrates persistency."""

    incremented_battles: bool = False  # Java static: set once per battle

    def run(self) -> None:
        """Count the rounds and battles in the data file "count.dat", then sit still."""
        self.set_body_color(colors.YELLOW)
        self.set_gun_color(colors.YELLOW)

        try:
            # Read file "count.dat" which contains 2 lines, a round count, and a battle count
            with self.get_data_file("count.dat").open() as reader:
                # Try to get the counts
                round_count = int(reader.readline())
                battle_count = int(reader.readline())
        except OSError:
            # Something went wrong reading the file, reset to 0.
            round_count = 0
            battle_count = 0
        except ValueError:
            # Something went wrong converting to ints, reset to 0
            round_count = 0
            battle_count = 0

        # Increment the # of rounds
        round_count += 1

        # If we haven't incremented # of battles already,
        # Note: the class is fresh every battle, so its attributes remain valid throughout it.
        if not self.incremented_battles:
            # Increment # of battles
            battle_count += 1
            type(self).incremented_battles = True

        try:
            w = self.get_data_file("count.dat").open("w")
        except OSError as e:
            self.out.print("IOException trying to write: ")
            self.out.print(repr(e))
        else:
            try:
                with w:
                    print(round_count, file=w)
                    print(battle_count, file=w)
            except OSError:
                # Java's PrintStream only sets a flag on a failed write (checkError()).
                self.out.print("I could not write the count!")

        self.out.print(f"I have been a sitting duck for {round_count} rounds, in {battle_count} battles.")
