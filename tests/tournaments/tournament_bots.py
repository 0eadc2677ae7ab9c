"""Broken bots for the tournament tests, loaded by path (``tests/tournaments/tournament_bots.py:Raiser``)."""

from __future__ import annotations

import os
import signal

from bots import Robot


class Raiser(Robot):
    """Raises after its first move."""

    def run(self) -> None:
        self.ahead(10)
        raise RuntimeError("this bot is broken")


class Looper(Robot):
    """Loops forever in Python: the engine's watchdog stops it."""

    def run(self) -> None:
        self.ahead(10)
        while True:
            pass


class Hog(Robot):
    """Allocates 50 MB more every turn, without bound."""

    def run(self) -> None:
        hoard = []
        while True:
            hoard.append(bytearray(50_000_000))
            self.turn_gun_right(10)


class Crasher(Robot):
    """Kills the process it runs in."""

    def run(self) -> None:
        self.ahead(10)
        os.kill(os.getpid(), signal.SIGKILL)


class Stuck(Robot):
    """Hangs inside one long C call, where no signal handler can interrupt it."""

    def run(self) -> None:
        self.ahead(10)
        sum(range(10**15))


class Dawdler(Robot):
    """Sits still after thinking for 50 ms at the start of each round (off the CPU), so that a tournament of
    short rounds still takes long enough to be interrupted while it runs, whatever the machine's speed."""

    def run(self) -> None:
        import time

        time.sleep(0.05)
        while True:
            self.do_nothing()


class Napper(Robot):
    """Sleeps 30 ms of wall time in each of its first 10 turns of a round (almost no CPU), then spins and fires:
    over a 20 ms turn time limit in wall time, far under it in CPU time."""

    def run(self) -> None:
        import time

        for _ in range(10):
            time.sleep(0.03)
            self.do_nothing()
        while True:
            self.turn_gun_right(20)
            self.fire(1)


ROUNDS_SEEN = [0]
"""Module-level state: rounds this module has played (it starts over only when the module is loaded anew)."""


class Counter(Robot):
    """Plays differently depending on its module-level state: the same results everywhere only if each match
    loads it afresh."""

    def run(self) -> None:
        ROUNDS_SEEN[0] += 1
        angle = 40 * ROUNDS_SEEN[0]
        while True:
            self.turn_right(angle)
            self.ahead(60)
            self.fire(1 + ROUNDS_SEEN[0] % 3)
