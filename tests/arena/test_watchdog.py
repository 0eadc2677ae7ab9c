"""The hang watchdog: every kind of runaway bot ends its battle's turn, is named in the faults, and the other bot
plays on; the turn time limit counts CPU time, so sleeping (or a stalled machine) changes nothing."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time

from arena import BattleSettings
from bots import AdvancedRobot, create_battle
from tests.arena.helpers import Duck

FAST = {"num_rounds": 1, "hang_timeout": 0.2, "turn_time_limit": None}
"""One round; a bot is stopped after 0.2 s of CPU time in one turn."""


def play(bot: type, **settings: object):  # noqa: ANN201 - BattleResults
    """One round of ``bot`` against a Duck; returns the results and the seconds it took."""
    started = time.perf_counter()
    results = create_battle([bot, Duck], BattleSettings(**{**FAST, **settings}), seed=1).run()
    return results, time.perf_counter() - started


def assert_stopped(results, name: str) -> None:  # noqa: ANN001
    assert [(f.name, f.reason) for f in results.faults] == [(name, "hang")]
    assert results.rounds[0].winner == "Duck"  # the battle went on without the hung bot


class Swallower(AdvancedRobot):
    """Catches everything, the watchdog's exception too, around an endless loop."""

    def run(self):
        self.execute()
        while True:
            try:
                while True:
                    pass
            except BaseException:  # noqa: BLE001, S110 - the point of this bot
                pass


class SwallowAndYield(AdvancedRobot):
    """Swallows the watchdog's exception and then hands back control as if nothing happened."""

    def run(self):
        while True:
            try:
                while True:
                    pass
            except BaseException:  # noqa: BLE001, S110
                pass
            self.execute()


class TimerResetter(AdvancedRobot):
    """Switches off every alarm a signal-based watchdog could use, then loops."""

    def run(self):
        self.execute()
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.setitimer(signal.ITIMER_VIRTUAL, 0)
        signal.signal(signal.SIGALRM, signal.SIG_IGN)
        while True:
            pass


class Recurser(AdvancedRobot):
    """Lifts the recursion limit and recurses without end, starting again whenever it hits the limit."""

    def run(self):
        self.execute()
        sys.setrecursionlimit(10**7)
        self.dive(0)

    def dive(self, depth):
        try:
            return self.dive(depth + 1) + 1
        except RecursionError:
            return self.dive(depth + 1) + 1


class Sleeper(AdvancedRobot):
    """Sleeps for ever in its first turn: no CPU used, only the wall-clock backstop can stop it."""

    def run(self):
        self.execute()
        time.sleep(1000)


class Napper(AdvancedRobot):
    """Sleeps 30 ms of wall time every turn, using almost no CPU."""

    def run(self):
        for _ in range(10):
            time.sleep(0.03)
            self.execute()


def test_a_bot_that_swallows_the_timeout_is_still_stopped():
    results, seconds = play(Swallower)
    assert_stopped(results, "Swallower")
    assert seconds < 10


def test_a_bot_that_swallows_the_timeout_and_carries_on_is_still_stopped():
    results, _ = play(SwallowAndYield)
    assert_stopped(results, "SwallowAndYield")


def test_a_bot_that_resets_the_timers_and_signals_is_still_stopped():
    previous = signal.getsignal(signal.SIGALRM)
    try:
        results, seconds = play(TimerResetter)
    finally:
        signal.signal(signal.SIGALRM, previous)
    assert_stopped(results, "TimerResetter")
    assert seconds < 10


def test_a_runaway_recursion_is_stopped_in_seconds_and_the_recursion_limit_restored():
    limit = sys.getrecursionlimit()
    results, seconds = play(Recurser)
    assert_stopped(results, "Recurser")
    assert seconds < 10
    assert sys.getrecursionlimit() == limit


def test_a_bot_that_sleeps_is_stopped_by_the_wall_clock_backstop():
    results, seconds = play(Sleeper, hang_wall_timeout=0.5)
    assert_stopped(results, "Sleeper")
    assert "wall-clock" in results.faults[0].detail
    assert seconds < 10


def test_sleeping_below_the_backstop_skips_no_turns():
    """The turn time limit counts CPU time: 30 ms of sleep against a 5 ms limit is no skipped turn."""
    results, _ = play(Napper, turn_time_limit=0.005, hang_wall_timeout=5.0)
    assert results.faults == []
    assert all(r.skipped_turns == 0 for r in results.robots)


class Reporting:
    """A controller wrapper that reports its own CPU time per call, as a sandboxed controller would."""

    def __init__(self, inner, cpu: float) -> None:  # noqa: ANN001
        self._inner, self.turn_cpu_time = inner, cpu
        self.name, self.kind = inner.name, inner.kind

    @property
    def failure(self):  # noqa: ANN201
        return self._inner.failure

    @failure.setter
    def failure(self, value) -> None:  # noqa: ANN001
        self._inner.failure = value

    def __getattr__(self, name: str):  # noqa: ANN204
        return getattr(self._inner, name)


def test_a_controller_reporting_turn_cpu_time_is_measured_by_it():
    from bots import BotController

    slow = Reporting(BotController(Duck), cpu=1.0)  # claims 1 s per turn: 10 turns skipped each time
    results = create_battle([slow, Duck], BattleSettings(num_rounds=1, turn_time_limit=0.1), seed=1).run()
    assert [f.reason for f in results.faults] == ["skipped-turns"]
    assert results.robots[1].skipped_turns > 30


STUCK_BATTLE = textwrap.dedent("""
    from arena import BattleSettings
    from bots import AdvancedRobot, create_battle
    from tests.arena.helpers import Duck

    class StuckInC(AdvancedRobot):
        def run(self):
            self.execute()
            sum(range(10**15))

    create_battle([StuckInC, Duck], BattleSettings(num_rounds=1, hang_timeout=0.1, hang_wall_timeout=0.5)).run()
""")


def test_a_bot_stuck_in_c_code_ends_the_process_saying_where():
    """No in-process watchdog can interrupt C code: the dead man's switch ends the process (the sandbox's case)."""
    done = subprocess.run([sys.executable, "-c", STUCK_BATTLE], capture_output=True, text=True, timeout=60)
    assert done.returncode == -signal.SIGVTALRM
    assert "in run" in done.stderr and "<string>" in done.stderr
