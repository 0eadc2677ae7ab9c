"""Python twins of the Java probe robots in tests/fixtures/robocode/probes/probe/, line for line.

Each raises where its Java original throws (``RuntimeError`` for Java's ``IllegalStateException``, unbounded
recursion for the ``StackOverflowError``), so tankarena's outcomes can be compared with the recorded Robocode ones.
"""

from __future__ import annotations

from bots import AdvancedRobot, Condition, Robot
from bots.utils import normal_relative_angle_degrees


class ThrowInScan(AdvancedRobot):
    """Fires at what it scans, then throws."""

    def run(self):
        while True:
            self.turn_radar_right(360)

    def on_scanned_robot(self, event):
        self.set_turn_gun_right(normal_relative_angle_degrees(self.get_heading() + event.bearing
                                                              - self.get_gun_heading()))
        self.set_fire(1)
        raise RuntimeError("probe: onScannedRobot")


class ThrowInRun(AdvancedRobot):
    """run() throws after 20 turns; its handlers print."""

    def run(self):
        for _ in range(20):
            self.turn_radar_right(10)
        raise RuntimeError("probe: run")

    def on_scanned_robot(self, event):
        self.out.print(f"scanned at {self.get_time()}")

    def on_death(self, event):
        self.out.print(f"onDeath at {self.get_time()}")

    def on_round_ended(self, event):
        self.out.print(f"onRoundEnded at {self.get_time()}")


class ThrowWhileBlocked(Robot):
    """Handlers throw while run() waits in ahead()/back(), and after a blocking call inside a handler."""

    def run(self):
        self.set_adjust_radar_for_robot_turn(True)
        while True:
            self.ahead(150)
            self.out.print(f"ahead returned at {self.get_time()}")
            self.back(150)
            self.out.print(f"back returned at {self.get_time()}")

    def on_status(self, event):
        if event.time % 10 == 5:
            raise RuntimeError("probe: onStatus while blocked")

    def on_scanned_robot(self, event):
        self.turn_gun_right(5)
        raise RuntimeError("probe: onScannedRobot after a blocking call")


class ThrowInDeathWin(AdvancedRobot):
    """on_death, on_win, on_round_ended and on_battle_ended throw."""

    def run(self):
        self.out.print(f"run starts round {self.get_round_num()}")
        while True:
            self.set_turn_radar_right(45)
            self.execute()

    def on_scanned_robot(self, event):
        self.set_turn_gun_right(normal_relative_angle_degrees(self.get_heading() + event.bearing
                                                              - self.get_gun_heading()))
        if self.get_round_num() % 2 == 0:
            self.set_fire(3)

    def on_death(self, event):
        self.out.print(f"onDeath round {self.get_round_num()}")
        raise RuntimeError("probe: onDeath")

    def on_win(self, event):
        self.out.print(f"onWin round {self.get_round_num()}")
        raise RuntimeError("probe: onWin")

    def on_round_ended(self, event):
        self.out.print(f"onRoundEnded round {self.get_round_num()}")
        raise RuntimeError("probe: onRoundEnded")

    def on_battle_ended(self, event):
        self.out.print("onBattleEnded")
        raise RuntimeError("probe: onBattleEnded")


class ErrorInScan(AdvancedRobot):
    """Unbounded recursion in a handler: Python's RecursionError stands for Java's StackOverflowError."""

    def run(self):
        while True:
            self.turn_radar_right(360)

    def on_scanned_robot(self, event):
        self.set_fire(1)
        self.recurse(0)

    def recurse(self, depth):
        return self.recurse(depth + 1) + 1

    def on_death(self, event):
        self.out.print(f"onDeath at {self.get_time()}")


class ThrowInCondition(AdvancedRobot):
    """A custom event's Condition.test() throws after 30 turns."""

    def run(self):
        def late():
            if self.get_time() >= 30:
                raise RuntimeError("probe: Condition.test")
            return False

        self.add_custom_event(Condition("late", test=late))
        while True:
            self.set_turn_radar_right(45)
            self.execute()

    def on_scanned_robot(self, event):
        self.out.print(f"scanned at {self.get_time()}")


class DataQuota(AdvancedRobot):
    """Writes its data files past the quota in its first round and prints what it gets back (``OSError`` for Java's
    ``IOException``, ``RuntimeError`` for the ``SecurityException``)."""

    def run(self):
        if self.get_round_num() == 0:
            self.out.print(f"available at start {self.get_data_quota_available()}")
            self.write("big.dat", 150000, False)
            self.write("big.dat", 1000, False)
            self.write("more.dat", 60000, True)
            self.write("more.dat", 150000, True)
            self.write("huge.dat", 139001, False)
            self.write("fill.dat", 139000, False)
            self.write("empty.dat", 0, False)
            self.write("empty.dat", 1, True)
            self.get_data_file("fill.dat").unlink()
            self.out.print(f"deleted fill.dat true, available {self.get_data_quota_available()}")
            streams = []
            try:
                for i in range(6):
                    streams.append(self.get_data_file(f"s{i}.dat").open("wb"))
                    self.out.print(f"opened s{i}.dat")
            except OSError as exc:
                self.out.print(f"open: IOException: {exc}")
            except RuntimeError as exc:
                self.out.print(f"open: SecurityException: {exc}")
            for stream in streams:
                stream.close()
            self.out.print(f"available at end {self.get_data_quota_available()}")
        while True:
            self.turn_radar_right(45)

    def write(self, name, size, append):
        try:
            with self.get_data_file(name).open("ab" if append else "wb", buffering=0) as stream:
                stream.write(bytes(size))
            self.out.print(f"wrote {size} to {name}, available {self.get_data_quota_available()}")
        except OSError as exc:
            self.out.print(f"write {size} to {name}: IOException: {exc}, available {self.get_data_quota_available()}")


PROBES = {cls.__name__: cls for cls in (ThrowInScan, ThrowInRun, ThrowWhileBlocked, ThrowInDeathWin, ErrorInScan,
                                        ThrowInCondition, DataQuota)}
