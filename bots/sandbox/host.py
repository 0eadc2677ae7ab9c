"""The engine's side of a sandboxed bot: a controller that plays the bot in a confined child process."""

from __future__ import annotations

import contextlib
import ctypes
import dataclasses
import os
import pickle
import select
import shutil
import signal
import stat
import subprocess
import tempfile
import time
import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from arena.battle import MAX_KEPT_HANDLER_ERRORS
from arena.controller import Commands, RobotHung, RobotKind, RobotStatics
from arena.events import Bullet, Event, RobotStatus
from bots.data_files import DATA_QUOTA
from bots.loader import LOAD_TIME_LIMIT, BotLoadError, split_code_spec
from bots.sandbox import protocol
from bots.sandbox.confine import LINUX, Limits
from bots.sandbox.zygote import ForkedProcess, fork_server

_KINDS = list(RobotKind)
_libc = ctypes.CDLL(None, use_errno=True)


@dataclass(frozen=True, slots=True)
class SandboxSettings:
    """How a sandboxed bot is confined and how long the engine waits for it."""

    limits: Limits = field(default_factory=Limits)
    """Memory, CPU, open files and file size of the bot's process."""
    load_seconds: float = LOAD_TIME_LIMIT
    """Seconds of CPU (or three times as much wall time) the bot's module body and class may take to load, as for
    a bot loaded in-process."""

    spin_seconds: float = 0.001
    """How long the engine and a bot's process poll for the other's next message (yielding the CPU to any other
    work) before they sleep: on an idle machine waking a sleeping process costs more than a turn (measured with
    ``benchmarks/sandbox_speed.py``: both bots sandboxed, 7,400 turns/s without, 12,300 with); 0 never polls."""

    def __post_init__(self) -> None:
        if not (self.load_seconds > 0 and self.load_seconds < float("inf")):
            raise ValueError(f"the sandbox's load time must be a positive number of seconds, not {self.load_seconds}")
        if not (0 <= self.spin_seconds <= 0.1):
            raise ValueError(f"the sandbox's poll time must be 0 to 0.1 s, not {self.spin_seconds}")


class SandboxedBot:
    """A bot spec to be played in a sandbox: each battle gets a fresh process (``make_controllers`` asks)."""

    def __init__(self, spec: str, settings: SandboxSettings | None = None) -> None:
        self.spec = spec
        self.settings = settings or SandboxSettings()

    def controller(self, entropy: int | None = None, hang_timeout: float = 1.0,
                   hang_wall_timeout: float | None = None) -> SandboxController:
        """A new controller with its own process, the bot loaded in it; the limits are the battle's."""
        return SandboxController(self.spec, entropy, hang_timeout, self.settings, hang_wall_timeout)

    def __repr__(self) -> str:
        return f"SandboxedBot({self.spec!r})"


def check_bot(spec: str, settings: SandboxSettings | None = None) -> str:
    """Load ``spec`` in a sandbox and return its class name; raises BotLoadError as the loader would."""
    controller = SandboxController(spec, 0, 1.0, settings or SandboxSettings())
    controller.close()
    return controller.name


class SandboxController:
    """A controller (``arena.controller.Controller``) whose bot runs in a confined child process.

    The child is started and the bot loaded in it at construction (a load error raises ``BotLoadError``). Each
    turn the engine's status and events go to the child and its command set comes back; a turn that takes
    longer than the hang timeout in CPU time (or the wall-clock backstop, 10 x by default) kills the process,
    and the battle disables the bot. ``close()`` (called when the battle finishes) ends the process and copies
    the bot's data files back.
    """

    def __init__(self, spec: str, entropy: int | None, hang_timeout: float, settings: SandboxSettings,
                 hang_wall_timeout: float | None = None) -> None:
        if not LINUX:
            raise BotLoadError(f"cannot sandbox {spec!r}: the sandbox needs Linux; play a bot you trust with "
                               "--no-sandbox")
        self.spec = spec
        self.settings = settings
        self.hang_timeout = hang_timeout
        self.hang_wall_timeout = 10 * hang_timeout if hang_wall_timeout is None else hang_wall_timeout
        self.failure: str | None = None
        self.turn_cpu_time: float | None = None
        """CPU seconds the bot's process used in the last call (the skipped-turn rule counts these)."""
        self.output: list[str] = []
        self._handler_exceptions = 0
        self._handler_errors: list[tuple[int, str, str]] = []
        self.painting = False
        """Painting is on for this bot (``set_painting``; its process learns it as each round starts)."""
        self.paint_ops: tuple = ()
        """What the bot painted with its last answer, while painting is on."""
        self.layers: list[str] = []
        """The confinement layers in force in the bot's process."""
        self.entropy = entropy
        self._commands: Commands | None = None
        self._bullets: dict[int, Bullet] = {}
        self._messages: list[tuple[str | None, bytes]] = []
        """Team messages from the bot's last answer, until the engine takes them."""
        self._sent: dict[int, tuple] = {}
        self._statics: RobotStatics | None = None
        self._data_dir: Path | None = None
        self._gone: str | None = None
        self._pending = False
        self._started = 0.0
        self._timeout: RobotHung | None = None
        self._private = Path(tempfile.mkdtemp(prefix="tankarena-sandbox-"))
        self._log = tempfile.TemporaryFile()  # noqa: SIM115 - lives as long as the process; closed in close()
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()
        try:
            server = fork_server()
            self._process = ForkedProcess(server, server.spawn(to_child_r, from_child_w, self._log.fileno()))
        except OSError as exc:
            for fd in (self._to_child, self._from_child):
                os.close(fd)
            shutil.rmtree(self._private, ignore_errors=True)
            raise BotLoadError(f"cannot start a sandbox for {spec!r}: {exc}") from None
        finally:
            os.close(to_child_r)
            os.close(from_child_w)
        self._finalizer = weakref.finalize(self, _reap, self._process, self._to_child, self._from_child,
                                           self._private)
        os.set_blocking(self._to_child, False)
        os.set_blocking(self._from_child, False)
        self._poll = select.poll()
        self._poll.register(self._from_child, select.POLLIN | select.POLLHUP | select.POLLERR)
        self._clock = _cpu_clock(self._process.pid)
        hello = {"spec": _absolute(spec), "spin_seconds": settings.spin_seconds, "data_dir": str(self._private),
                 "entropy": entropy, "limits": dataclasses.asdict(settings.limits)}
        try:
            self._send(pickle.dumps(hello), settings.load_seconds, 3 * settings.load_seconds)
            answer = self._receive(settings.load_seconds, 3 * settings.load_seconds, "loading")
        except RobotHung as exc:
            self.close()
            raise BotLoadError(f"cannot load bot {spec!r}: {exc}") from None
        except (EOFError, protocol.ProtocolError) as exc:
            detail = self._log_tail()
            self.close()
            raise BotLoadError(f"cannot load bot {spec!r} in the sandbox: {exc}"
                               + (f" ({detail})" if detail else "")) from None
        reader = protocol.Reader(answer[1:])
        if answer[:1] != protocol.LOADED:
            message = reader.text(protocol.MAX_TEXT) if answer[:1] == protocol.LOAD_FAILED else "a bad answer"
            self.close()
            raise BotLoadError(message)
        kind, self.name, self.layers, self.is_sentry = protocol.unpack_loaded(reader)
        if not (self.name.isidentifier() and len(self.name) <= 100):  # it names files and rows of results
            self.close()
            raise BotLoadError(f"cannot load bot {spec!r}: its class name {self.name[:40]!r} is not a Python "
                               "identifier")
        if not 0 <= kind < len(_KINDS):
            self.close()
            raise BotLoadError(f"cannot load bot {spec!r}: the sandbox answered an unknown robot kind")
        self.kind = _KINDS[kind]

    # --- the Controller protocol --------------------------------------------------------------------------------
    def set_painting(self, enabled: bool) -> None:
        """Painting on or off for this bot, from the next round's start on."""
        self.painting = bool(enabled)
        self.paint_ops = ()

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        self._commands = commands
        self.paint_ops = ()
        self._messages = []
        self._bullets.clear()
        self._sent.clear()
        if self._statics is None:
            # where an in-process bot's data files would be (a battle without a data directory: a shared one)
            self._data_dir = statics.data_dir or Path(tempfile.gettempdir()) / "tankarena-data" / self.name
            _copy_files(self._data_dir, self._private)
        self._statics = statics
        self._call(pickle.dumps(("start", dataclasses.replace(statics, data_dir=self._private), _state(commands),
                                 status, self.painting)))

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        self.begin_think(status, events)
        self.end_think()

    def begin_think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Send the turn to the bot's process; it thinks while the engine goes on (see ``end_think``)."""
        commands = self._commands
        assert commands is not None
        self._begin(protocol.pack_turn(status, commands, list(events), self._bullet_updates()))

    def end_think(self) -> None:
        """Wait for the bot's commands; raises RobotHung if its turn runs too long."""
        self._end()

    def round_over(self, events: Sequence[Event]) -> None:
        self._call(pickle.dumps(("over", list(events), self._bullet_updates())))

    # --- the process ----------------------------------------------------------------------------------------
    def close(self) -> None:
        """End the bot's process and copy its data files back to the battle's data directory."""
        if self._process.poll() is None and self._gone is None:
            with contextlib.suppress(OSError):
                os.write(self._to_child, protocol.frame(pickle.dumps(("close",))))
        _kill(self._process)
        if self._data_dir is not None:
            _copy_files(self._private, self._data_dir)
            self._data_dir = None
        self._finalizer()
        self._log.close()

    def _call(self, message: bytes) -> None:
        self._begin(message)
        self._end()

    def _begin(self, message: bytes) -> None:
        self.turn_cpu_time = None
        self._started = self._cpu()
        self._pending = self._gone is None
        if not self._pending:
            return
        try:
            self._send(message, self.hang_timeout, self.hang_wall_timeout)
        except RobotHung as exc:
            self._gone = f"the bot's process was stopped: it {exc}"
            self._pending = False
            self._timeout = exc
        except (EOFError, OSError) as exc:
            self._gone = self._ended(exc)
            self._pending = False

    def _end(self) -> None:
        timeout, self._timeout = self._timeout, None
        if timeout is not None:
            raise timeout
        if not self._pending:
            self.failure = self._gone
            return
        self._pending = False
        started = self._started
        try:
            answer = self._receive(self.hang_timeout, self.hang_wall_timeout, "its turn", started)
        except RobotHung as exc:
            self._gone = f"the bot's process was stopped: it {exc}"
            raise
        except (EOFError, OSError) as exc:
            self._gone = self._ended(exc)
            self.failure = self._gone
            return
        except protocol.ProtocolError as exc:
            _kill(self._process)
            self._gone = f"the bot's process broke the sandbox protocol ({exc}) and was stopped"
            self.failure = self._gone
            return
        self.turn_cpu_time = self._cpu() - started
        if answer[:1] != protocol.COMMANDS:
            _kill(self._process)
            self._gone = "the bot's process sent a bad answer and was stopped"
            self.failure = self._gone
            return
        commands = self._commands
        assert commands is not None
        try:
            fired, failure, lines, (count, errors), ops, messages = protocol.unpack_commands(answer, commands)
        except protocol.ProtocolError as exc:
            _kill(self._process)
            self._gone = f"the bot's process broke the sandbox protocol ({exc}) and was stopped"
            self.failure = self._gone
            return
        if self.painting:
            self.paint_ops = ops
        self._messages += messages
        if fired is not None:
            statics = self._statics
            assert statics is not None
            bullet = Bullet(fired.heading, fired.x, fired.y, commands.fire_power or 0.0, statics.name,
                            bullet_id=fired.bullet_id)
            commands.fire_bullet = bullet
            self._bullets[fired.bullet_id] = bullet
        room = 10_000 - len(self.output)
        if lines and room > 0:
            self.output.extend(f"[{self.name}] {line}" for line in lines[:room])
        if failure is not None:
            self.failure = failure
        if count:
            self._handler_exceptions += count
            self._handler_errors += errors[:max(0, MAX_KEPT_HANDLER_ERRORS - len(self._handler_errors))]

    def take_messages(self) -> list[tuple[str | None, bytes]]:
        """The team messages the bot's process sent since the last call, as it pickled them (relayed unread)."""
        messages, self._messages = self._messages, []
        return messages

    def take_handler_errors(self) -> tuple[int, list[tuple[int, str, str]]]:
        """The handler exceptions the bot's process reported since the last call (see ``BotController``)."""
        taken = self._handler_exceptions, self._handler_errors
        self._handler_exceptions = 0
        self._handler_errors = []
        return taken

    def _bullet_updates(self) -> list[tuple]:
        updates = []
        for bullet_id, bullet in list(self._bullets.items()):
            state = (bullet_id, bullet.heading_radians, bullet.x, bullet.y, bullet.power, bullet.is_active,
                     bullet.victim)
            if self._sent.get(bullet_id) != state:
                updates.append(state)
                self._sent[bullet_id] = state
            if not bullet.is_active:
                del self._bullets[bullet_id]
                self._sent.pop(bullet_id, None)
        return updates

    def _send(self, payload: bytes, cpu_limit: float, wall_limit: float) -> None:
        data = memoryview(protocol.frame(payload))
        wall_deadline = time.monotonic() + wall_limit
        started = self._cpu()
        while data:
            try:
                written = os.write(self._to_child, data)
                data = data[written:]
                continue
            except BlockingIOError:
                pass
            select.select([], [self._to_child], [], 0.05)
            self._check_time(started, cpu_limit, wall_limit, wall_deadline, "its turn")

    def _receive(self, cpu_limit: float, wall_limit: float, what: str, started: float | None = None) -> bytes:
        """One whole answer, read without ever blocking past the turn's limits (a child may stall mid-answer)."""
        wall_deadline = time.monotonic() + wall_limit
        if started is None:
            started = self._cpu()
        wait_ms = max(1, min(50, int(cpu_limit * 250)))
        buffer = bytearray()
        size = -1
        spin = self.settings.spin_seconds
        if spin:
            until = time.perf_counter() + spin
            while not self._poll.poll(0) and time.perf_counter() < until:
                os.sched_yield()
        while True:
            if self._poll.poll(wait_ms):
                try:
                    chunk = os.read(self._from_child, 1 << 16)
                except BlockingIOError:
                    chunk = None
                if chunk == b"":
                    raise EOFError("the bot's process closed its channel")
                if chunk:
                    buffer += chunk
                    if size < 0 and len(buffer) >= 4:
                        size = int.from_bytes(buffer[:4], "little")
                        if size > protocol.MAX_MESSAGE:
                            raise protocol.ProtocolError(f"a {size}-byte answer, over the limit")
                    if size >= 0 and len(buffer) >= 4 + size:
                        if len(buffer) > 4 + size:
                            raise protocol.ProtocolError("more than one answer to one message")
                        return bytes(buffer[4:])
            self._check_time(started, cpu_limit, wall_limit, wall_deadline, what)

    def _check_time(self, started: float, cpu_limit: float, wall_limit: float, wall_deadline: float,
                    what: str) -> None:
        if self._cpu() - started > cpu_limit:
            _kill(self._process)
            raise RobotHung(f"used more than {cpu_limit:g} s of CPU in {what}")
        if time.monotonic() > wall_deadline:
            _kill(self._process)
            raise RobotHung(f"took more than {wall_limit:g} s of wall-clock time in {what} "
                             f"(it was waiting, not computing)")
        if self._process.poll() is not None:
            raise EOFError("the process ended")

    def _cpu(self) -> float:
        """CPU seconds the bot's process has used (all its threads)."""
        if self._clock is not None:
            try:
                return time.clock_gettime(self._clock)
            except OSError:
                return 0.0
        return 0.0

    def _ended(self, exc: BaseException) -> str:
        try:
            code = self._process.wait(1.0)
        except subprocess.TimeoutExpired:  # it closed its channel but lives on
            _kill(self._process)
            return "the bot's process closed its channel to the engine and was stopped"
        if code < 0:
            try:
                name = signal.Signals(-code).name
            except ValueError:
                name = f"signal {-code}"
            how = f"was killed by {name}" + (" (its CPU-time limit)" if name == "SIGXCPU" else "")
        else:
            how = f"exited with code {code}"
        detail = self._log_tail()
        return f"the bot's process {how}" + (f": {detail}" if detail else "")

    def _log_tail(self) -> str:
        try:
            self._log.seek(0)
            text = self._log.read(200_000).decode("utf-8", "replace").strip()
        except (OSError, ValueError):
            return ""
        return text.splitlines()[-1][:300] if text else ""


def _absolute(spec: str) -> str:
    """The spec with a bot file's path made absolute: the child runs in another folder."""
    kind, target = split_code_spec(spec)
    if kind != "file":
        return spec
    text = spec.strip()
    return str(Path(target).resolve()) + text[len(target):]


def _state(commands: Commands) -> tuple:
    c = commands
    return (c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining,
            c.max_velocity, c.max_turn_rate, c.adjust_gun_for_body_turn, c.adjust_radar_for_body_turn,
            c.adjust_radar_for_gun_turn, c.adjust_radar_for_body_turn_set, c.scan, c.fire_power, c.fire_assist_angle)


def _cpu_clock(pid: int) -> int | None:
    clock = ctypes.c_int()
    if _libc.clock_getcpuclockid(pid, ctypes.byref(clock)) != 0:
        return None
    return clock.value


def _kill(process: ForkedProcess) -> None:
    if process.poll() is None:
        process.kill()
        process.wait()


def _reap(process: ForkedProcess, to_child: int, from_child: int, private: Path) -> None:
    _kill(process)
    for fd in (to_child, from_child):
        with contextlib.suppress(OSError):
            os.close(fd)
    shutil.rmtree(private, ignore_errors=True)


def _copy_files(source: Path, target: Path) -> None:
    """Copy the regular files directly in ``source`` to ``target``: no links followed, whole files in name order
    up to the data quota in all (a bot that wrote past the API's quota check keeps no more than an honest one)."""
    try:
        entries = sorted(os.scandir(source), key=lambda e: e.name)
    except OSError:
        return
    budget = DATA_QUOTA
    target.mkdir(parents=True, exist_ok=True)
    for entry in entries:
        try:
            info = entry.stat(follow_symlinks=False)
        except OSError:
            continue
        if not stat.S_ISREG(info.st_mode) or info.st_size > budget:
            continue
        budget -= info.st_size
        try:
            fd = os.open(entry.path, os.O_RDONLY | os.O_NOFOLLOW)
            with os.fdopen(fd, "rb") as src:
                data = src.read(info.st_size)
            out = os.open(target / entry.name, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_NOFOLLOW, 0o644)
            with os.fdopen(out, "wb") as dst:
                dst.write(data)
        except OSError:
            continue
