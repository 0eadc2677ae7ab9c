"""``sys.exit()`` and ``KeyboardInterrupt`` in a bot's code are that bot's fault; the user's Ctrl-C still stops."""

from __future__ import annotations

import os
import signal
import sys

import pytest

from arena import BattleSettings
from bots import Robot, create_battle


class Exiter(Robot):
    """Calls sys.exit() in run()."""

    def run(self):
        self.ahead(20)
        sys.exit(3)


class Interrupter(Robot):
    """Raises KeyboardInterrupt in a handler."""

    def run(self):
        while True:
            self.turn_radar_right(45)

    def on_scanned_robot(self, event):
        raise KeyboardInterrupt


class DyingWords(Robot):
    """Calls sys.exit() in its last handler."""

    def run(self):
        while True:
            self.ahead(10)

    def on_round_ended(self, event):
        sys.exit("bye")


class CtrlC(Robot):
    """Stands in for a user pressing Ctrl-C while this bot thinks: a real SIGINT to the process."""

    def run(self):
        self.ahead(20)
        os.kill(os.getpid(), signal.SIGINT)
        self.ahead(20)


def run(bots, rounds=2):
    return create_battle(bots, BattleSettings(num_rounds=rounds, turn_time_limit=None), seed=1).run()


@pytest.mark.parametrize(("bot", "detail"), [(Exiter, "SystemExit: 3"), (Interrupter, "KeyboardInterrupt"),
                                             (DyingWords, "SystemExit: bye")])
def test_an_exit_in_bot_code_disables_that_bot_and_the_battle_goes_on(bot, detail):
    results = run([bot, "SpinBot"])
    assert len(results.rounds) == 2
    faults = [f for f in results.faults if f.name == bot.__name__]
    assert faults and {f.reason for f in faults} == {"exception"}
    assert detail in faults[0].detail
    assert results.robots[0].name == "SpinBot"


def test_a_real_ctrl_c_still_interrupts_the_battle():
    handler = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt):
        run([CtrlC, "SpinBot"])
    assert signal.getsignal(signal.SIGINT) is handler
    results = run([Interrupter, "SpinBot"], rounds=1)  # the next battle tells the two apart again
    assert results.faults[0].detail.strip().endswith("KeyboardInterrupt")
