"""The sandboxed bot's process: ``python -m bots.sandbox.child READ_FD WRITE_FD``.

It imports what every bot needs, confines itself (``bots.sandbox.confine``), and only then loads the bot, so the
bot's module body already runs confined. Then it plays: each message from the engine runs the bot's code up to
its next turn, in the same ``BotController`` an in-process bot uses, and the answer carries the commands back.
"""

from __future__ import annotations

import importlib.util
import io
import os
import pickle
import select
import site
import sys
import time
import traceback
from pathlib import Path

import arena  # noqa: F401 - imported before confinement, with everything a bot may use of it
import bots
import bots.samples  # noqa: F401
from arena.controller import Commands, RobotKind
from arena.events import RobotStatus
from bots.sandbox import protocol
from bots.sandbox.confine import Limits, confine

_KINDS = list(RobotKind)
_MAX_OUTBOX = 1000


class _Console(io.TextIOBase):
    """``print()`` in the bot: lines go to the engine with the next answer, a bounded number of them."""

    def __init__(self, outbox: list[str]) -> None:
        self.outbox = outbox
        self.partial = ""

    def writable(self) -> bool:
        return True

    def write(self, text: str) -> int:
        lines = (self.partial + str(text)).split("\n")
        self.partial = lines.pop()[:protocol.MAX_LINE]
        room = _MAX_OUTBOX - len(self.outbox)
        if room > 0:
            self.outbox.extend(line[:protocol.MAX_LINE] for line in lines[:room])
        return len(text)


def bot_paths(spec: str) -> tuple[list[Path], list[Path]]:
    """What the bot may read besides Python itself: (readable paths, folders whose listing alone is readable).

    A bot file may import the modules beside it, as on Robocode's class path: the folder can be listed, and its
    ``.py`` files and packages read; nothing else in it. A ``package.module`` bot may read its top package.
    """
    from bots.loader import split_code_spec

    kind, target = split_code_spec(spec)
    if kind == "file":
        path = Path(target).resolve()
        folder = path.parent
        readable = [path]
        try:
            for entry in folder.iterdir():
                if entry.suffix == ".py" or (entry / "__init__.py").is_file():
                    readable.append(entry)
        except OSError:
            pass
        return readable, [folder]
    top = target.partition(".")[0]
    try:
        found = importlib.util.find_spec(top)
    except (ImportError, ValueError):
        return [], []
    if found is None:
        return [], []
    if found.submodule_search_locations:
        places = [Path(p) for p in found.submodule_search_locations]
    elif found.origin:
        places = [Path(found.origin)]
    else:
        return [], []
    return places, [p.parent for p in places]


def python_paths() -> list[Path]:
    """The interpreter's own files, the installed packages and the system libraries: all code, no user data."""
    places = {Path(sys.prefix), Path(sys.base_prefix), Path(sys.exec_prefix)}
    places.update(Path(p) for p in site.getsitepackages())
    places.update(Path(os.path.dirname(m.__file__)) for m in (arena, bots))
    places.update(Path(p) for p in ("/usr/lib", "/usr/lib64", "/lib", "/lib64", "/usr/local/lib"))
    return sorted(places)


def main(read_fd: int, write_fd: int) -> int:
    hello = pickle.loads(protocol.read_message(read_fd))
    spec: str = hello["spec"]
    data_dir = Path(hello["data_dir"])
    os.chdir(data_dir)
    os.environ.update(HOME=str(data_dir), TMPDIR=str(data_dir))
    readable, listable = bot_paths(spec)
    listable += [Path(os.path.dirname(m.__file__)).parent for m in (arena, bots)]
    try:
        layers = confine(python_paths() + readable, listable, data_dir, Limits(**hello["limits"]))
    except OSError as exc:
        os.write(write_fd, protocol.frame(protocol.pack_load_failed(f"the sandbox could not be set up: {exc}")))
        return 2
    outbox: list[str] = []
    sys.stdout = sys.stderr = _Console(outbox)

    from bots.loader import BotLoadError, load_bot_class
    from bots.robot import BotController

    try:
        bot_class = load_bot_class(spec)
    except BotLoadError as exc:
        answer = protocol.pack_load_failed(str(exc))
    except BaseException as exc:  # noqa: BLE001 - whatever the module body does, the engine gets one line
        answer = protocol.pack_load_failed(f"error while loading {spec!r}: {type(exc).__name__}: {exc}")
    else:
        answer = protocol.pack_loaded(_KINDS.index(bot_class.KIND), bot_class.__name__, layers,
                                      issubclass(bot_class, bots.BorderSentry))
    os.write(write_fd, protocol.frame(answer))
    if answer[:1] != protocol.LOADED:
        return 1
    controller = BotController(bot_class, entropy=hello["entropy"])
    player = _Player(controller, outbox, read_fd, write_fd)
    player.spin = float(hello.get("spin_seconds", 0.0))
    player.serve()
    return 0


class _Player:
    """Plays the engine's messages on the bot's controller."""

    def __init__(self, controller: object, outbox: list[str], read_fd: int, write_fd: int) -> None:
        self.controller = controller
        self.outbox = outbox
        self.read_fd = read_fd
        self.write_fd = write_fd
        self.commands = Commands()
        self.bullets: dict[int, object] = {}
        self.name = ""
        self.sent_output = 0
        self.spin = 0.0
        """Seconds to poll for the engine's next message before sleeping (see SandboxSettings.spin_seconds)."""
        self.colors: tuple = (None,) * 5
        self.held_messages: list[tuple[str | None, bytes]] = []
        """Team messages over one answer's budget, sent with the next answers."""

    def serve(self) -> None:
        poller = select.poll()
        poller.register(self.read_fd, select.POLLIN | select.POLLHUP)
        spin = self.spin
        clock = time.perf_counter
        while True:
            if spin:
                until = clock() + spin
                while not poller.poll(0) and clock() < until:
                    os.sched_yield()
            try:
                raw = protocol.read_message(self.read_fd)
            except EOFError:
                return
            message = ("think",) if raw[:1] == protocol.THINK else pickle.loads(raw)
            op = message[0]
            if op == "close":
                return
            failure = None
            try:
                if op == "start":
                    _, statics, state, status, painting = message
                    self.name = statics.name
                    self._apply(state)
                    self.controller.set_painting(painting)
                    self.controller.start_round(statics, self.commands, status)
                elif op == "think":
                    status, events, updates = protocol.unpack_turn(raw, self.commands)
                    self.controller.think(RobotStatus._make(status), self._own_bullets(events, updates))
                elif op == "over":
                    _, events, updates = message
                    self.controller.round_over(self._own_bullets(events, updates))
            except BaseException:  # noqa: BLE001 - sys.exit, KeyboardInterrupt...: this bot's fault, not the engine's
                failure = traceback.format_exc()
            failure = failure or self.controller.failure
            self.controller.failure = None
            bullet = self.commands.fire_bullet
            if self.commands.fire_power is not None and bullet is not None:
                self.bullets[bullet.bullet_id] = bullet
            output = self.controller.output
            own = f"[{self.controller.name}] "  # the engine names every line itself: send the bare text
            lines = (self.outbox + [line.removeprefix(own) for line in output[self.sent_output:]]
                     if self.outbox or len(output) > self.sent_output else [])
            self.sent_output = len(output)
            self.outbox.clear()
            c = self.commands.colors
            colors = (c.body, c.gun, c.radar, c.bullet, c.scan)
            if colors == self.colors:
                colors = None
            else:
                self.colors = colors
            errors = self.controller.take_handler_errors()
            ops = self.controller.paint_ops if self.controller.painting else ()
            messages = self._team_messages()
            os.write(self.write_fd, protocol.frame(protocol.pack_commands(self.commands, failure, lines, colors,
                                                                          errors, ops, messages)))

    def _team_messages(self) -> list[tuple[str | None, bytes]]:
        """The team messages sent since the last answer, up to ``protocol.MAX_TEAM_BYTES`` (the rest wait)."""
        self.held_messages += self.controller.take_messages()
        sent, total = 0, 0
        for _, data in self.held_messages:
            if total + len(data) > protocol.MAX_TEAM_BYTES:
                break
            total += len(data)
            sent += 1
        messages, self.held_messages = self.held_messages[:sent], self.held_messages[sent:]
        return messages

    def _apply(self, state: tuple) -> None:
        """The engine's copy of the command set, as it left it after the turn (remaining amounts counted down)."""
        c = self.commands
        (c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining,
         c.max_velocity, c.max_turn_rate, c.adjust_gun_for_body_turn, c.adjust_radar_for_body_turn,
         c.adjust_radar_for_gun_turn, c.adjust_radar_for_body_turn_set, c.scan, c.fire_power,
         c.fire_assist_angle) = state
        if c.fire_power is None:
            c.fire_bullet = None

    def _own_bullets(self, events: list, updates: list[tuple]) -> list:
        """Bring this bot's bullets up to date; events about them carry the very objects ``fire()`` returned."""
        bullets = self.bullets
        for bullet_id, heading, x, y, power, active, victim in updates:
            bullet = bullets.get(bullet_id)
            if bullet is not None:
                bullet.heading_radians, bullet.x, bullet.y, bullet.power = heading, x, y, power
                bullet.is_active, bullet.victim = active, victim
        for event in events:
            bullet = getattr(event, "bullet", None)
            if bullet is not None and bullet.name == self.name and bullet.bullet_id in bullets:
                object.__setattr__(event, "bullet", bullets[bullet.bullet_id])
        for bullet_id, *_, active, _victim in updates:
            if not active:
                bullets.pop(bullet_id, None)
        return events


if __name__ == "__main__":
    os.dup2(os.open(os.devnull, os.O_RDWR), 0)
    sys.exit(main(int(sys.argv[1]), int(sys.argv[2])))
