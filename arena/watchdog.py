"""Stops bot code that runs far too long in one turn (an endless loop) without a thread per bot.

Bots run in greenlets on the main thread, so a periodic ``SIGALRM`` lands in whichever bot is running. The
handler raises :class:`BotTimeout` there once that bot has run longer than its allowance; the bot's controller
catches it like any fault. Where signals are not available (not the main thread, Windows), the watchdog does
nothing and a hung bot hangs the battle.
"""

from __future__ import annotations

import signal
import threading
import time
from types import FrameType

try:  # the C function: signal.signal wraps it in enum conversions that cost more than the call itself, and an
    # environment stepping a battle by hand arms and disarms the watchdog on every step
    from _signal import signal as _set_handler
except ImportError:  # not CPython
    _set_handler = signal.signal


class BotTimeout(BaseException):  # noqa: N818 - a BaseException so bot code's ``except Exception`` cannot eat it
    """Raised inside bot code that has run longer than the watchdog allows in one turn."""


class Watchdog:
    """A periodic alarm that interrupts the running bot once it has used up ``timeout`` seconds in a turn."""

    def __init__(self, timeout: float, period: float = 0.1) -> None:
        self.timeout = timeout
        self.period = period
        self.started_at: float | None = None
        self._previous: object = None
        self._active = False
        self._depth = 0

    def __enter__(self) -> Watchdog:
        self._depth += 1
        if self._depth > 1:
            return self
        usable = hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()
        if usable and signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0):
            self._previous = _set_handler(signal.SIGALRM, self._on_alarm)
            signal.setitimer(signal.ITIMER_REAL, self.period, self.period)
            self._active = True
        return self

    def __exit__(self, *exc: object) -> None:
        self._depth -= 1
        if self._depth == 0 and self._active:
            signal.setitimer(signal.ITIMER_REAL, 0.0, 0.0)
            _set_handler(signal.SIGALRM, self._previous)  # type: ignore[arg-type]
            self._active = False

    def start(self) -> float:
        """A bot starts running its turn; returns the start time (``time.perf_counter``)."""
        self.started_at = time.perf_counter()
        return self.started_at

    def stop(self) -> None:
        """The bot has handed back control."""
        self.started_at = None

    def _on_alarm(self, signum: int, frame: FrameType | None) -> None:
        started = self.started_at
        if started is not None and time.perf_counter() - started > self.timeout:
            self.started_at = time.perf_counter()  # re-arm: a bot that swallows it is interrupted again
            raise BotTimeout(f"ran for more than {self.timeout:g} s in one turn")
