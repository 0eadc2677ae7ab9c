"""Stops bot code that runs far too long in one turn, by the CPU time the bot uses, with no thread per bot.

Bots run in greenlets on the battle's thread. One daemon thread, shared by every watchdog of the process, looks in
every ``period`` and acts on the bot that is running:

* **CPU limit** (``timeout``): once the bot has used more than ``timeout`` seconds of the battle thread's CPU time in
  one call, :class:`BotTimeout` is raised in that thread (``PyThreadState_SetAsyncExc``). A busy machine or a stopped
  process (SIGSTOP) uses none of that thread's CPU time, so neither changes what the watchdog does.
* **Wall-clock backstop** (``wall_timeout``): a bot that sleeps or blocks uses no CPU; once one call has lasted
  ``wall_timeout`` seconds of wall time (time in which the process was stopped is not counted), it is stopped the same
  way. A sleep is cut short by a signal (SIGURG) whose handler the watchdog installs while it runs on the main thread.
* **Escalation**: a bot that catches ``BotTimeout`` (``except BaseException``) is not let go. When the exception is
  raised it installs a trace function that raises it again at the next line or call of the bot's frames (never in
  the engine's, ``arena``), and the watchdog raises it again every period until the bot's code has unwound. None of
  this depends on a signal handler or timer the bot could reset.
* **Runaway recursion**: while a watchdog runs, ``sys.setrecursionlimit`` grants at most :data:`RECURSION_CAP`
  frames (a stack millions of frames deep takes seconds to unwind in C), and the limit found is restored after.
* **Code stuck in C** (``sum(range(10**13))``) runs no Python and holds the interpreter lock: nothing in the process
  can interrupt it. The watchdog thread keeps a dead man's switch, a CPU-time timer (``ITIMER_VIRTUAL``) it re-arms
  every period; if it cannot for ``wall_timeout`` seconds of the process's CPU time, ``SIGVTALRM`` ends the process
  (exit status 128 + 26 in a shell) after Python's faulthandler has printed where the stuck code is (the bot's file
  and line). Only a process sandbox, which runs each bot in a process of its own, can stop such a bot and go on.

Without per-thread CPU clocks (``time.pthread_getcpuclockid``: not on Windows or macOS) the limit counts wall time.
"""

from __future__ import annotations

import contextlib
import ctypes
import faulthandler
import os
import signal
import sys
import threading
import time
from types import FrameType

try:  # the C function: signal.signal wraps it in enum conversions that cost more than the call itself, and an
    # environment stepping a battle by hand arms and disarms the watchdog on every step
    from _signal import signal as _set_handler
except ImportError:  # not CPython
    _set_handler = signal.signal

_thread_time = time.thread_time
_monotonic = time.monotonic
_get_ident = threading.get_ident
_raise_in = ctypes.PYFUNCTYPE(ctypes.c_int, ctypes.c_ulong, ctypes.py_object)(
    ("PyThreadState_SetAsyncExc", ctypes.pythonapi))
"""Raise an exception in a thread at its next Python instruction."""
_clear_in = ctypes.PYFUNCTYPE(ctypes.c_int, ctypes.c_ulong, ctypes.c_void_p)(
    ("PyThreadState_SetAsyncExc", ctypes.pythonapi))
"""Drop a thread's pending exception from :data:`_raise_in` (with a NULL exception)."""
_POKE = getattr(signal, "SIGURG", None)
"""The signal that cuts a sleeping bot's sleep short; its default action is to do nothing."""
_DEADMAN = hasattr(signal, "setitimer") and hasattr(signal, "SIGVTALRM")
_TRACE_DEPTH = 1000
RECURSION_CAP = 10_000
"""The most ``sys.setrecursionlimit`` grants while a watchdog runs: a runaway recursion millions of frames deep
would take many seconds to unwind, all of it in C, where no watchdog can interrupt it."""
_real_setrecursionlimit = sys.setrecursionlimit
"""Frames of bot code given the escalation's trace function per raise (deeper ones get it at the next raise)."""


class BotTimeout(BaseException):  # noqa: N818 - a BaseException so bot code's ``except Exception`` cannot eat it
    """Raised inside bot code that has run longer than the watchdog allows in one turn."""


class _Stop(BotTimeout):
    """What the watchdog raises in the battle's thread; as it is raised, it traces the bot's frames."""

    def __init__(self, *args: object) -> None:
        dog = _firing.get(_get_ident())
        super().__init__(*(args or (dog.tripped if dog is not None and dog.tripped else "ran too long",)))
        if dog is not None and dog._running:
            dog._trace(sys._getframe())


def _is_engine(frame: FrameType) -> bool:
    name = frame.f_globals.get("__name__", "")
    return name == "arena" or name.startswith("arena.")


def _bot_tracer(frame: FrameType, event: str, arg: object) -> object:
    """Raises the timeout again in bot code, as long as the timed-out call runs (raising ends tracing)."""
    dog = _firing.get(_get_ident())
    if dog is None or not dog._running:
        return None
    if event in ("call", "line") and not _is_engine(frame):
        raise _Stop()
    return _bot_tracer


class Watchdog:
    """Interrupts the running bot once it has used ``timeout`` seconds of CPU (or ``wall_timeout`` of wall time).

    Enter it (``with``) around the code that runs bots, and bracket each call of bot code with :meth:`start` and
    :meth:`stop`; ``tripped`` then says whether and why the watchdog stopped that call.
    """

    def __init__(self, timeout: float, wall_timeout: float | None = None, period: float | None = None) -> None:
        self.timeout = timeout
        self.wall_timeout = 10 * timeout if wall_timeout is None else wall_timeout
        self.period = min(max(min(timeout, self.wall_timeout) / 4, 0.005), 0.05) if period is None else period
        self.tripped: str | None = None
        """Why the watchdog stopped the last call (None: it did not)."""
        self.name = ""
        self._depth = 0
        self._thread_id = 0
        self._clock: object = None
        self._gate = threading.Lock()
        self._running = False
        self._generation = 0
        self._fired = 0
        self._fired_at = 0.0
        self._awake = 0.0
        self._cpu_start = 0.0
        self._timed = True
        self._poke_installed = False
        self._previous_poke: object = None
        self._saved_trace: object = None
        self._traced = False
        self._recursion_limit = 0

    def __enter__(self) -> Watchdog:
        self._depth += 1
        if self._depth > 1:
            return self
        self._thread_id = _get_ident()
        self._clock = _cpu_clock(self._thread_id)
        self._recursion_limit = sys.getrecursionlimit()
        if _POKE is not None and threading.current_thread() is threading.main_thread():
            self._previous_poke = _set_handler(_POKE, _on_poke)
            self._poke_installed = True
        _watch(self)
        return self

    def __exit__(self, *exc: object) -> None:
        self._depth -= 1
        if self._depth > 0:
            return
        _unwatch(self)
        if self._poke_installed:
            _set_handler(_POKE, self._previous_poke)  # type: ignore[arg-type]
            self._poke_installed = False
        if sys.getrecursionlimit() != self._recursion_limit:
            sys.setrecursionlimit(self._recursion_limit)  # a bot's setrecursionlimit ends with its battle

    def start(self, name: str = "", timed: bool = True) -> float:
        """Bot ``name`` starts running; returns the battle thread's CPU time (``time.thread_time``).

        ``timed=False`` when the caller does not need the call's CPU time from :meth:`stop` (no turn time limit):
        the watchdog thread then takes the call's starting CPU time at its first look, which saves two clock
        reads (system calls) per call but lets a hung call run up to one ``period`` of CPU time past
        ``timeout``. Returns 0 then.
        """
        self.name = name
        self._generation += 1
        self._fired = 0
        self.tripped = None
        self._awake = 0.0
        self._timed = timed
        self._cpu_start = started = _thread_time() if timed else -1.0
        self._running = True
        return started

    def stop(self) -> float:
        """The bot has handed back control; returns the CPU seconds it used since :meth:`start` (0 if untimed)."""
        self._gate.acquire()  # the watchdog thread raises only while it holds the gate and the bot runs
        self._running = False
        self._gate.release()
        used = _thread_time() - self._cpu_start if self._timed else 0.0
        if self._fired:
            self._settle()
        return used

    def _settle(self) -> None:
        """After a stopped call: no timeout left pending, no trace function, the interpreter's limits restored."""
        _clear_in(self._thread_id, None)
        _firing.pop(self._thread_id, None)
        if self._traced:
            sys.settrace(self._saved_trace)  # type: ignore[arg-type]
            self._traced = False
        if sys.getrecursionlimit() != self._recursion_limit:
            sys.setrecursionlimit(self._recursion_limit)
        self._fired = 0

    def _trace(self, frame: FrameType | None) -> None:
        """Give the bot's frames, from ``frame`` outwards, the trace function that raises the timeout again."""
        while frame is not None and frame.f_globals.get("__name__") == __name__:
            frame = frame.f_back
        if not self._traced:
            self._saved_trace = sys.gettrace()
            self._traced = True
        depth = 0
        while frame is not None and depth < _TRACE_DEPTH:
            if not _is_engine(frame):
                frame.f_trace = _bot_tracer
            frame = frame.f_back
            depth += 1
        sys.settrace(_bot_tracer)

    def _check(self, now: float, gap: float) -> None:
        """The watchdog thread's look at this watchdog's running call (if any)."""
        if not self._running:
            return
        generation = self._generation
        self._awake += gap
        if self._fired:
            if now - self._fired_at >= self.period:
                self._fire(generation, now, None)
            return
        clock = self._clock
        if clock is None:
            used = self._awake
        else:
            now_cpu = time.clock_gettime(clock)  # type: ignore[arg-type]
            if self._cpu_start < 0:  # an untimed call, first seen now: it starts counting here
                self._cpu_start = now_cpu
            used = now_cpu - self._cpu_start
        if used > self.timeout:
            reason = f"used more than {self.timeout:g} s of CPU time in one turn"
        elif self._awake > self.wall_timeout:
            reason = (f"ran for more than {self.wall_timeout:g} s of wall-clock time in one turn (the backstop for "
                      f"a bot that sleeps or blocks)")
        else:
            return
        self._fire(generation, now, reason)

    def _fire(self, generation: int, now: float, reason: str | None) -> None:
        with self._gate:
            if not self._running or self._generation != generation:
                return
            if reason is not None:
                self.tripped = reason
            self._fired += 1
            self._fired_at = now
            _firing[self._thread_id] = self
            _raise_in(self._thread_id, _Stop)
            if self._poke_installed:
                signal.pthread_kill(self._thread_id, _POKE)  # type: ignore[arg-type]


def _cpu_clock(thread_id: int) -> object:
    """The CPU-time clock of thread ``thread_id``, or None where the platform has none."""
    try:
        return time.pthread_getcpuclockid(thread_id)
    except (AttributeError, OSError):
        return None


def _on_poke(signum: int, frame: FrameType | None) -> None:
    """SIGURG: the watchdog cuts a sleeping bot's sleep short."""
    dog = _firing.get(_get_ident())
    if dog is not None and dog._running and dog._fired:
        raise _Stop()


# --- the watchdog thread, shared by every watchdog of the process ---------------------------------------------------
_firing: dict[int, Watchdog] = {}
"""Per thread, the watchdog that has raised a timeout there."""
_watched: set[Watchdog] = set()
_condition = threading.Condition()
_state: dict[str, object] = {"thread": None, "idle": True, "deadman": False, "recursion_limit": 0}


def _capped_setrecursionlimit(limit: int) -> None:
    """``sys.setrecursionlimit`` while a watchdog runs: at most :data:`RECURSION_CAP` (or the limit it found)."""
    _real_setrecursionlimit(min(limit, max(RECURSION_CAP, _state["recursion_limit"])))  # type: ignore[call-overload]


def _watch(dog: Watchdog) -> None:
    with _condition:
        if not _watched:
            _state["recursion_limit"] = sys.getrecursionlimit()
            sys.setrecursionlimit = _capped_setrecursionlimit
        _watched.add(dog)
        if _state["idle"]:
            _state["idle"] = False
            _arm_deadman(dog.wall_timeout)
        thread = _state["thread"]
        if thread is None or not thread.is_alive():  # type: ignore[attr-defined]
            _state["thread"] = threading.Thread(target=_watch_loop, name="tankarena-watchdog", daemon=True)
            _state["thread"].start()  # type: ignore[attr-defined]
        _condition.notify()


def _unwatch(dog: Watchdog) -> None:
    with _condition:
        _watched.discard(dog)
        if not _watched:
            sys.setrecursionlimit = _real_setrecursionlimit


def _watch_loop() -> None:
    last = _monotonic()
    while True:
        with _condition:
            if not _watched:
                _state["idle"] = True
                _disarm_deadman()
                while not _watched:
                    _condition.wait(0.5)  # a notification is never relied on alone
                last = _monotonic()
            dogs = list(_watched)
        period = min(d.period for d in dogs)
        time.sleep(period)
        now = _monotonic()
        gap = min(now - last, 2 * period + 0.05)  # a stopped process's pause is not counted
        last = now
        _arm_deadman(max(d.wall_timeout for d in dogs))
        for dog in dogs:
            try:
                dog._check(now, gap)
            except Exception:  # noqa: BLE001 - the one thread that stops hung bots must never die
                continue


def _arm_deadman(seconds: float) -> None:
    """(Re-)arm the dead man's switch for code stuck in C: ``seconds`` of the process's CPU time from now."""
    if not _DEADMAN:
        return
    if not _state["deadman"]:
        stderr = sys.__stderr__
        if stderr is not None:
            with contextlib.suppress(ValueError, OSError, RuntimeError):  # no usable stderr: the process still ends
                faulthandler.register(signal.SIGVTALRM, file=stderr, all_threads=False, chain=True)
        _state["deadman"] = True
    signal.setitimer(signal.ITIMER_VIRTUAL, seconds)


def _disarm_deadman() -> None:
    if _DEADMAN and _state["deadman"]:
        signal.setitimer(signal.ITIMER_VIRTUAL, 0.0)
        faulthandler.unregister(signal.SIGVTALRM)
        _state["deadman"] = False


def _after_fork() -> None:
    """A forked child has no watchdog thread: the next watchdog entered starts one."""
    _state.update(thread=None, idle=True, deadman=False)
    _watched.clear()
    sys.setrecursionlimit = _real_setrecursionlimit
    _firing.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_after_fork)
