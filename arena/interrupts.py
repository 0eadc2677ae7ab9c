"""Tells a user's Ctrl-C from a ``KeyboardInterrupt`` that bot code raised itself.

Bots run on the main thread, so a real SIGINT raises ``KeyboardInterrupt`` in whatever bot is running, exactly like
``raise KeyboardInterrupt`` in that bot's code. While :func:`watching_for_interrupts` is active, SIGINT goes through
a handler that notes the signal before Python's default handler raises; a ``KeyboardInterrupt`` without that note is
the bot's own doing, a fault of that bot. Where signals cannot be watched (not the main thread), every
``KeyboardInterrupt`` counts as the user's, as before.
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from types import FrameType


class _Watch:
    """The SIGINT handler while a battle runs: remembers that a signal arrived, then lets the old handler act."""

    def __init__(self) -> None:
        self.depth = 0
        self.signalled = False
        self.installed = False
        """Whether this handler was installed (only over a Python handler, the one that raises)."""
        self.previous: object = None

    def handle(self, signum: int, frame: FrameType | None) -> None:
        self.signalled = True
        self.previous(signum, frame)  # type: ignore[operator]


_WATCH = _Watch()


@contextlib.contextmanager
def watching_for_interrupts() -> Iterator[None]:
    """Note every SIGINT while the block runs (nested blocks share one handler); a no-op off the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    watch = _WATCH
    if watch.depth == 0:
        watch.signalled = False
        watch.previous = signal.getsignal(signal.SIGINT)
        # SIGINT ignored (a background job) or fatal (SIG_DFL): no Ctrl-C can raise, nothing to watch
        watch.installed = callable(watch.previous)
        if watch.installed:
            signal.signal(signal.SIGINT, watch.handle)
    watch.depth += 1
    try:
        yield
    finally:
        watch.depth -= 1
        if watch.depth == 0:
            if watch.installed:
                signal.signal(signal.SIGINT, watch.previous)  # type: ignore[arg-type]
            watch.previous = None
            watch.installed = watch.signalled = False


def user_interrupted() -> bool:
    """Whether a ``KeyboardInterrupt`` now is the user's: a SIGINT arrived, or nobody is watching for one."""
    watch = _WATCH
    if watch.depth == 0 or watch.signalled or watch.previous is None:  # None: a handler not set from Python
        return True
    return watch.installed and signal.getsignal(signal.SIGINT) != watch.handle  # replaced: cannot tell
