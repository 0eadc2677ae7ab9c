"""The engine's side of a Java robot: Robocode's robot peer, written on top of tankarena's controller protocol.

A compiled Robocode robot runs unchanged, its own classes and the real robot API (``robocode.jar``) doing what they
do in Robocode; only the peer behind ``robocode.Robot`` is ours. It follows Robocode's host
(``net.sf.robocode.host.proxies.BasicRobotProxy``, ``StandardRobotProxy``, ``AdvancedRobotProxy``) call for call,
filling in tankarena's :class:`arena.controller.Commands` instead of Robocode's ``ExecCommands``.

The robot's ``run()`` runs on a Java thread of its own. Its ``execute()`` hands the turn's commands to the engine
and blocks until the engine gives it the next turn's status and events (two locks passed back and forth: only
one of the two threads runs at a time). Events are Robocode's own event objects, queued, sorted and dispatched
as Robocode's ``EventManager`` does (older first, then higher priority; a higher priority nests inside a running
handler; an interruptible handler restarts), through the API's own ``dispatch`` methods.
"""

from __future__ import annotations

import contextlib
import functools
import math
import threading
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from arena import rules
from arena.battle import MAX_KEPT_HANDLER_ERRORS
from arena.controller import Commands, RobotHung, RobotKind, RobotStatics
from arena.events import (
    BattleEndedEvent,
    Bullet,
    BulletHitBulletEvent,
    BulletHitEvent,
    BulletMissedEvent,
    DeathEvent,
    Event,
    HitByBulletEvent,
    HitRobotEvent,
    HitWallEvent,
    MessageEvent,
    RobotDeathEvent,
    RobotStatus,
    RoundEndedEvent,
    ScannedRobotEvent,
    SkippedTurnEvent,
    WinEvent,
)
from bots.data_files import DATA_QUOTA, data_directory
from bots.java.jvm import Java, java, robot_class_loader
from bots.junior import curve_plan

_NO_PRIORITY = -(2**31)
_MAX_PRIORITY = 100
_MAX_EVENT_STACK = 2
_MAX_QUEUE_SIZE = 256
_MAX_CALLS = 10000
"""Robocode disables a robot that calls this many getters, or setters, without an execute()."""
_MAX_OUTPUT_LINES = 1000
_MAX_MESSAGE_SIZE = 32768
"""The largest team message, serialized, in bytes (``TeamRobotProxy.MAX_MESSAGE_SIZE``)."""
_WAIT_SLICE = 0.05
_STOP_WAIT = 1.0
"""Seconds ``round_over`` waits for a robot's last handlers (or for a stopped thread to end)."""


class JavaRobotClass:
    """A compiled Robocode robot class, as found in its folder or jar: what a ``java:`` spec names."""

    def __init__(self, spec: str, location: Path, class_name: str) -> None:
        self.spec = spec
        self.location = location
        self.class_name = class_name
        self.loader = robot_class_loader(location)
        self.java_class = _load_class(self.loader, class_name, spec)
        self.kind = _kind(self.java_class)
        j = java()
        self.is_sentry = bool(j.jpype.JClass("robocode.BorderSentry").class_.isAssignableFrom(self.java_class))
        """A sentry robot (``robocode.BorderSentry``)."""
        self.is_droid = bool(j.jpype.JClass("robocode.Droid").class_.isAssignableFrom(self.java_class))
        """A droid (``robocode.Droid``): 20 energy more and no radar."""


def _load_class(loader: Any, class_name: str, spec: str) -> Any:
    j = java()
    try:
        cls = j.jpype.JClass("java.lang.Class").forName(class_name, True, loader)
    except j.throwable as exc:
        raise ValueError(f"no robot class {class_name} in {spec!r} ({exc.getClass().getName()}: {exc.getMessage()})"
                         ) from None
    if not j.interfaces["IBasicRobot"].class_.isAssignableFrom(cls):
        raise ValueError(f"{class_name} is not a Robocode robot (it does not extend robocode.Robot)")
    return cls


def _kind(cls: Any) -> RobotKind:
    """The robot's kind, checked in ``JavaHost.getRobotType``'s order (a junior robot first)."""
    interfaces = java().interfaces
    if interfaces["IJuniorRobot"].class_.isAssignableFrom(cls):
        return RobotKind.JUNIOR
    return RobotKind.ADVANCED if interfaces["IAdvancedRobot"].class_.isAssignableFrom(cls) else RobotKind.ROBOT


class JavaController:
    """A controller (``arena.controller.Controller``) playing one compiled Robocode robot through its peer.

    A new robot instance every round (as Robocode makes one), from one class loader per battle. A robot that
    throws out of ``run()`` is disabled (its exception is the failure); one whose turn takes longer than
    ``hang_timeout`` seconds of its thread's CPU time (or 5 times as much wall time) is stopped and reported hung.
    """

    def __init__(self, robot_class: JavaRobotClass, hang_timeout: float = 1.0) -> None:
        self.robot_class = robot_class
        self.name = str(robot_class.class_name)
        self.kind = robot_class.kind
        self.is_sentry = robot_class.is_sentry
        self.is_droid = robot_class.is_droid
        self.message_format = "java"
        """Team messages are Java-serialized objects: they reach Java teammates only."""
        self.failure: str | None = None
        self.turn_cpu_time: float | None = None
        """CPU seconds the robot's thread used in the last call (the skipped-turn rule counts these)."""
        self.hang_timeout = hang_timeout
        self.output: list[str] = []
        self.handler_exceptions = 0
        self.handler_errors: list[tuple[int, str, str]] = []
        # the loader of the first battle is the one made to check the spec; a controller is made per battle
        self._loader_class = robot_class.java_class
        self._peer: _PeerImpl | None = None
        self._thread: Any = None
        self._to_robot = threading.Lock()
        self._to_engine = threading.Lock()
        self._clock: int | None = None
        self._robot_busy = False
        self.data_files: Any = None
        """The robot's data directory and quota for this battle (``tankarena.RobotFileSystem``)."""

    # --- the Controller protocol --------------------------------------------------------------------------------
    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """Make this round's robot and run its constructor and code on its own thread up to its first turn."""
        self.close()
        self.failure = None
        self._to_robot = threading.Lock()
        self._to_robot.acquire()
        self._to_engine = threading.Lock()
        self._to_engine.acquire()
        self._clock = None
        peer = new_peer(self, statics, commands, status)
        self._peer = peer
        j = java()
        self._thread = j.thread(_RobotRunnable(self, peer), f"Robot {self.name} round {status.round_num}")
        self._thread.setDaemon(True)
        if self.data_files is None:  # as Robocode, the files already there count against the quota
            self.data_files = j.robot_file_system(str(data_directory(statics, statics.name)), DATA_QUOTA,
                                                  peer.advanced)
        self.data_files.attach(self._thread, peer.out)
        self._robot_busy = True
        self._thread.start()
        self._wait_for_robot(first=True)

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Give the robot its turn; it runs until its next ``execute()`` (or until it ends)."""
        peer = self._peer
        if peer is None or peer.done or self._robot_busy:
            return
        peer.next_status = status
        peer.next_events = events
        self._robot_busy = True
        self._to_robot.release()
        self._wait_for_robot(first=False)

    def round_over(self, events: Sequence[Event]) -> None:
        """Stop the robot's code (a DeathException from its next call) and deliver its last events."""
        peer = self._peer
        if peer is None:
            return
        peer.stopping = True
        peer.last_events = list(events)
        if peer.done:
            self._finish()
            return
        if self._robot_busy:  # hung or stopped mid-turn: stop the thread, Robocode's way
            self._stop_thread()
            self._finish()
            return
        self._robot_busy = True
        self._to_robot.release()
        if not self._to_engine.acquire(timeout=_STOP_WAIT):
            self._stop_thread()
        self._finish()

    def close(self) -> None:
        """End the current round's robot thread, without delivering events (its battle is dropped)."""
        peer = self._peer
        if peer is None:
            return
        peer.stopping = True
        peer.last_events = []
        if not peer.done:
            if self._robot_busy:
                self._stop_thread()
            else:
                self._robot_busy = True
                self._to_robot.release()
                if not self._to_engine.acquire(timeout=_STOP_WAIT):
                    self._stop_thread()
        self._finish()

    def take_messages(self) -> list[tuple[str | None, bytes]]:
        """The team messages the robot sent with its last commands, as (recipient or None, Java-serialized)."""
        peer = self._peer
        if peer is None or not peer.outbox:
            return []
        taken = peer.outbox
        peer.outbox = []
        return taken

    def take_handler_errors(self) -> tuple[int, list[tuple[int, str, str]]]:
        """The handler exceptions since the last call: their count and the first few of them."""
        taken = self.handler_exceptions, self.handler_errors
        self.handler_exceptions = 0
        self.handler_errors = []
        return taken

    # --- the handoff --------------------------------------------------------------------------------------------
    def robot_thread_started(self) -> None:
        """Called on the robot's thread: its CPU clock, for the turn time limit and the hang rule."""
        self._clock = time.pthread_getcpuclockid(threading.get_ident())

    def hand_to_engine(self) -> None:
        """Called on the robot's thread at the end of its turn: the engine goes on, the robot waits."""
        self._robot_busy = False
        self._to_engine.release()
        self._to_robot.acquire()

    def robot_thread_ended(self) -> None:
        """Called on the robot's thread as it ends."""
        self._robot_busy = False
        self._to_engine.release()

    def _cpu(self) -> float:
        clock = self._clock
        if clock is None:
            return 0.0
        try:
            return time.clock_gettime(clock)
        except OSError:  # the thread has ended
            return 0.0

    def _wait_for_robot(self, first: bool) -> None:
        """Wait for the robot's turn to end; raises RobotHung after too much CPU or wall time."""
        started_cpu = self._cpu()
        started = time.monotonic()
        limit = self.hang_timeout * (10 if first else 1)
        while not self._to_engine.acquire(timeout=_WAIT_SLICE):
            if self._clock is not None and started_cpu == 0.0:
                started_cpu = self._cpu()
            used = self._cpu() - started_cpu
            if used > limit or time.monotonic() - started > 5 * limit:
                self.turn_cpu_time = used
                raise RobotHung(f"did not finish its turn within {limit:g} s (its run() or a handler never "
                                "returned to the engine)")
        self.turn_cpu_time = max(0.0, self._cpu() - started_cpu)
        peer = self._peer
        if peer is not None and peer.failure is not None:
            self.failure = peer.failure
            peer.failure = None

    def _stop_thread(self) -> None:
        """Stop a robot thread that does not give control back (Robocode's ``forceStop``: Thread.stop)."""
        thread = self._thread
        if thread is None:
            return
        with contextlib.suppress(Exception):
            thread.interrupt()
        with contextlib.suppress(Exception):
            thread.stop()
        with contextlib.suppress(Exception):
            thread.join(int(_STOP_WAIT * 1000))

    def _finish(self) -> None:
        peer = self._peer
        self._peer = None
        self._thread = None
        if peer is None:
            return
        room = 10_000 - len(self.output)
        if room > 0:
            self.output.extend(f"[{self.name}] {line}" for line in peer.output_lines()[:room])

    def new_robot(self) -> Any:
        """This round's robot instance (on the robot's thread, as Robocode constructs it)."""
        return self._loader_class.getDeclaredConstructor().newInstance()


def _runnable_class() -> type:
    j = java()

    @j.jpype.JImplements("java.lang.Runnable")
    class RobotRunnable:
        """The robot thread's body: Robocode's ``HostingRobotProxy.run``."""

        def __init__(self, controller: JavaController, peer: _PeerImpl) -> None:
            self.controller = controller
            self.peer = peer

        @j.jpype.JOverride
        def run(self) -> None:
            controller, peer = self.controller, self.peer
            controller.robot_thread_started()
            try:
                try:
                    robot = controller.new_robot()
                    robot.setOut(peer.out)
                    robot.setPeer(peer)
                    peer.events.robot = robot
                    peer.events.process_events()
                    runnable = robot.getRobotRunnable()
                    if runnable is not None:
                        runnable.run()
                    while True:
                        peer.execute_impl()
                except j.death:
                    peer.deliver_last_events()
                except j.disabled as exc:
                    peer.println(f"SYSTEM: Robot disabled: {exc.getMessage() or ''}")
                    peer.failure = f"robot disabled: {exc.getMessage() or ''}"
                except j.throwable as exc:
                    if peer.stopping:
                        return  # stopped by the engine (Thread.stop); its failure is already reported
                    exc.printStackTrace(peer.out)
                    peer.failure = _java_traceback(exc)
            except BaseException as exc:  # noqa: BLE001 - a bug of the host must not kill the JVM's thread silently
                import traceback

                peer.failure = "".join(traceback.format_exception(exc))
            finally:
                peer.done = True
                controller.robot_thread_ended()

    return RobotRunnable


def _RobotRunnable(controller: JavaController, peer: _PeerImpl) -> Any:  # noqa: N802 - builds a Java object
    return _cached_runnable()(controller, peer)


@functools.cache
def _cached_runnable() -> type:
    return _runnable_class()


def _java_traceback(exc: Any) -> str:
    """A Java exception as a traceback text (the innermost frames)."""
    j = java()
    stream = j.byte_stream()
    exc.printStackTrace(j.print_stream(stream, True, "UTF-8"))
    lines = str(stream.toString("UTF-8")).splitlines()
    return "\n".join(lines[:40])


class JavaEventManager:
    """Robocode's ``EventManager`` for one robot and round, on Robocode's own event objects."""

    def __init__(self, peer: _PeerImpl, j: Java) -> None:
        self.peer = peer
        self.j = j
        self.helper = j.event_helper
        self.robot: Any = None
        self.queue: list[Any] = []
        self.custom_events: list[Any] = []
        self.interruptible = [False] * (_MAX_PRIORITY + 1)
        self.top_event: Any = None
        self.top_priority = _NO_PRIORITY
        self.priorities = dict(j.default_priorities)
        self.graphics: Any = None

    def add(self, event: Any, time_: int) -> None:
        helper = self.helper
        if not helper.isCriticalEvent(event):
            helper.setPriority(event, self.priorities.get(str(event.getClass().getSimpleName()), -1))
        self.add_impl(event, time_)

    def add_impl(self, event: Any, time_: int) -> None:
        if len(self.queue) > _MAX_QUEUE_SIZE:
            self.peer.println(f"Not adding to {self.peer.statics.name}'s queue, exceeded {_MAX_QUEUE_SIZE} events "
                              "in queue.")
            return
        self.helper.setTime(event, time_)
        self.queue.append(event)

    def clear(self, including_system_events: bool) -> None:
        if including_system_events:
            self.queue.clear()
        else:
            self.queue[:] = [e for e in self.queue if self.helper.isCriticalEvent(e)]

    def process_events(self) -> None:
        peer = self.peer
        now = peer.status.time
        helper = self.helper
        too_old = now - _MAX_EVENT_STACK
        queue = self.queue
        queue[:] = [e for e in queue if e.getTime() > too_old or helper.isCriticalEvent(e)]
        for condition in list(self.custom_events):
            if peer.test_condition(condition):
                self.add_impl(self.j.events["CustomEvent"](condition), now)
        if len(queue) > 1:
            queue.sort(key=functools.cmp_to_key(lambda a, b: int(a.compareTo(b))))
        interrupted = self.j.interrupted
        while queue:
            event = queue[0]
            priority = int(event.getPriority())
            if priority < self.top_priority:
                break
            if priority == self.top_priority:
                if self.top_priority > _NO_PRIORITY and self.is_interruptible(priority):
                    self.set_interruptible(priority, False)
                    raise interrupted(priority)
                break
            old_priority = self.top_priority
            self.top_priority = priority
            self.top_event = event
            queue.pop(0)
            try:
                self.dispatch(event)
                self.set_interruptible(self.top_priority, False)
            except interrupted:
                self.top_event = None
            except BaseException:
                self.top_event = None
                raise
            finally:
                self.top_priority = old_priority

    def dispatch(self, event: Any) -> None:
        peer = self.peer
        if self.robot is None:
            return
        try:
            if event.getTime() > peer.status.time - _MAX_EVENT_STACK or self.helper.isCriticalEvent(event):
                self.helper.dispatch(event, self.robot, peer.robot_statics, peer.graphics())
        except self.j.java_exception as exc:
            exception = str(exc.getClass().getName())
            event_name = str(event.getClass().getName())
            peer.println(f"SYSTEM: {exception} occurred on {event_name}")
            exc.printStackTrace(peer.out)
            peer.handler_failed(str(event.getClass().getSimpleName()), f"{exception}: {exc.getMessage()}")

    def is_interruptible(self, priority: int) -> bool:
        return 0 <= priority <= _MAX_PRIORITY and self.interruptible[priority]

    def set_interruptible(self, priority: int, value: bool) -> None:
        if 0 <= priority < _MAX_PRIORITY:
            self.interruptible[priority] = value

    def set_event_priority(self, event_class: str | None, priority: int) -> None:
        if event_class is None:
            return
        name = event_class.removeprefix("robocode.")
        if name not in self.priorities and name not in _CRITICAL_EVENTS:
            self.peer.println(f"SYSTEM: Unknown event class: {event_class}")
            return
        if name in _CRITICAL_EVENTS:
            self.peer.println("SYSTEM: You may not change the priority of a system event.")
            return
        if priority < 0 or priority > 99:
            self.peer.println("SYSTEM: Priority must be between 0 and 99")
            self.peer.println(f"SYSTEM: Priority for robocode.{name} will be {0 if priority < 0 else 99}")
            priority = min(max(priority, 0), 99)
        self.priorities[name] = priority

    def get_event_priority(self, event_class: str | None) -> int:
        if event_class is None:
            return -1
        name = event_class.removeprefix("robocode.")
        if name in _CRITICAL_EVENTS:
            return _CRITICAL_EVENTS[name]
        return self.priorities.get(name, -1)

    def events_of(self, name: str) -> Any:
        cls = self.j.events[name]
        found = self.j.array_list()
        for event in self.queue:
            if isinstance(event, cls):
                found.add(event)
        return found


_CRITICAL_EVENTS = {"WinEvent": 100, "SkippedTurnEvent": 100, "DeathEvent": -1, "RoundEndedEvent": 110,
                    "BattleEndedEvent": 100}


def _peer_class() -> type:
    j = java()
    jpype = j.jpype

    @jpype.JImplements("net.sf.robocode.peer.IRobotStatics")
    class RobotStaticsProxy:
        """What the API's event dispatch asks of the robot (Robocode's ``RobotStatics``)."""

        def __init__(self, advanced: bool, team: bool, paint: bool, interactive: bool) -> None:
            self.advanced, self.team, self.paint, self.interactive = advanced, team, paint, interactive

        @jpype.JOverride
        def isInteractiveRobot(self) -> bool:  # noqa: N802 - Java's names
            return self.interactive

        @jpype.JOverride
        def isPaintRobot(self) -> bool:  # noqa: N802
            return self.paint

        @jpype.JOverride
        def isAdvancedRobot(self) -> bool:  # noqa: N802
            return self.advanced

        @jpype.JOverride
        def isTeamRobot(self) -> bool:  # noqa: N802
            return self.team

    # the team peer extends the basic, standard and advanced peers; the junior peer adds turnAndMove
    interfaces = ("robocode.robotinterfaces.peer.ITeamRobotPeer", "robocode.robotinterfaces.peer.IJuniorRobotPeer")
    namespace: dict[str, Any] = {"statics_class": RobotStaticsProxy,
                                 "__doc__": "Robocode's robot peer interfaces, as a Java object."}
    for interface in interfaces:
        for method in jpype.JClass(interface).class_.getMethods():
            function = getattr(_PeerImpl, str(method.getName()))
            function.__joverride__ = {}  # what JPype's @JOverride marks
            namespace[str(method.getName())] = function
    return jpype.JImplements(*interfaces)(type("RobotPeer", (_PeerImpl,), namespace))


class _PeerImpl:
    """The peer's methods (Robocode's ``BasicRobotProxy``, ``StandardRobotProxy``, ``AdvancedRobotProxy``,
    ``TeamRobotProxy`` and ``JuniorRobotProxy``)."""

    statics_class: type

    def __init__(self, controller: JavaController, statics: RobotStatics, commands: Commands,
                 status: RobotStatus) -> None:
        j = java()
        self.j = j
        self.controller = controller
        self.statics = statics
        self.commands = commands
        self.status = status
        self.next_status: RobotStatus = status
        self.next_events: Sequence[Event] = ()
        self.last_events: list[Event] = []
        self.stopping = False
        self.done = False
        self.failure: str | None = None
        self.fired_energy = 0.0
        self.fired_heat = 0.0
        self.is_stopped = True
        self.saved = (0.0, 0.0, 0.0, 0.0)
        self.testing_condition = False
        self.wait_condition: Any = None
        self.set_calls = 0
        self.get_calls = 0
        self.disabled = False
        self.bullets: dict[int, tuple[Bullet, Any]] = {}
        self.next_bullet_id = 1
        self.outbox: list[tuple[str | None, bytes]] = []
        """Team messages sent since the engine last took them (Robocode's ``ExecCommands.teamMessages``)."""
        self.name = j.jpype.JString(statics.name)
        cls = controller.robot_class.java_class
        interfaces = j.interfaces
        self.advanced = controller.kind is RobotKind.ADVANCED
        self.robot_statics = self.statics_class(
            self.advanced, bool(interfaces["ITeamRobot"].class_.isAssignableFrom(cls)),
            bool(interfaces["IPaintRobot"].class_.isAssignableFrom(cls)),
            bool(interfaces["IInteractiveRobot"].class_.isAssignableFrom(cls)))
        self._stream = j.byte_stream()
        self.out = j.print_stream(self._stream, True, "UTF-8")
        self._graphics: Any = None
        self.events = JavaEventManager(self, j)
        self.events.add(j.events["StatusEvent"](self._java_status(status)), status.time)

    # --- the engine's side ----------------------------------------------------------------------------------
    def execute_impl(self) -> None:
        """End the turn: the commands go to the engine; the next turn's status and events come back."""
        if self.stopping:
            raise self.j.death()
        if self.testing_condition:
            raise self.j.condition_exception("You cannot take action inside Condition.test().  You should handle "
                                             "onCustomEvent instead.")
        self.set_calls = 0
        self.get_calls = 0
        if self.wait_condition is not None and self.wait_condition.test():
            self.wait_condition = None
            self.commands.scan = True
        self.controller.hand_to_engine()
        if self.stopping:
            raise self.j.death()
        self.outbox = []  # taken by the engine (or, in no team, dropped) in the turn just played
        status = self.status = self.next_status
        self.fired_energy = 0.0
        self.fired_heat = 0.0
        events = self.events
        j = self.j
        events.add(j.events["StatusEvent"](self._java_status(status)), status.time)
        for event in self.next_events:
            java_event = self._java_event(event)
            if java_event is not None:
                events.add(java_event, event.time)
        self.next_events = ()
        self._update_bullets()
        events.process_events()

    def deliver_last_events(self) -> None:
        """After the robot's code has unwound, dispatch its last events (DeathEvent, WinEvent, RoundEndedEvent)."""
        events = self.events
        self._update_bullets()
        for event in self.last_events:
            java_event = self._java_event(event)
            if java_event is not None:
                events.add(java_event, event.time)
        self.last_events = []
        events.top_priority = _NO_PRIORITY
        events.interruptible = [False] * (_MAX_PRIORITY + 1)
        events.custom_events.clear()
        j = self.j
        while events.queue:
            try:
                events.process_events()
            except (j.death, j.interrupted):
                continue  # a blocking call in a last handler ends that handler

    def _update_bullets(self) -> None:
        if not self.bullets:
            return
        update = self.j.bullet_helper.update
        for bullet_id, (bullet, java_bullet) in list(self.bullets.items()):
            update(java_bullet, bullet.x, bullet.y, bullet.victim, bullet.is_active)
            if not bullet.is_active:
                del self.bullets[bullet_id]

    def _java_status(self, s: RobotStatus) -> Any:
        return self.j.status_helper.createStatus(
            s.energy, s.x, s.y, s.heading_radians, s.gun_heading_radians, s.radar_heading_radians, s.velocity,
            s.turn_remaining_radians, s.radar_turn_remaining_radians, s.gun_turn_remaining_radians,
            s.distance_remaining, s.gun_heat, s.others, s.num_sentries, s.round_num, s.num_rounds, s.time)

    def _java_bullet(self, bullet: Bullet) -> Any:
        own = self.bullets.get(bullet.bullet_id) if bullet.name == self.statics.name else None
        if own is not None and own[0] is bullet:
            return own[1]
        return self.j.bullet(bullet.heading_radians, bullet.x, bullet.y, bullet.power, bullet.name, bullet.victim,
                             bullet.is_active, bullet.bullet_id)

    def _java_event(self, event: Event) -> Any:
        """Robocode's event for one of the engine's (None for a message that cannot be read)."""
        classes = self.j.events
        kind = type(event)
        if kind is ScannedRobotEvent:
            return classes["ScannedRobotEvent"](event.name, event.energy, event.bearing_radians, event.distance,
                                                event.heading_radians, event.velocity, event.is_sentry_robot)
        if kind is HitByBulletEvent:
            return classes["HitByBulletEvent"](event.bearing_radians, self._java_bullet(event.bullet))
        if kind is HitRobotEvent:
            return classes["HitRobotEvent"](event.name, event.bearing_radians, event.energy, event.is_my_fault)
        if kind is HitWallEvent:
            return classes["HitWallEvent"](event.bearing_radians)
        if kind is BulletHitEvent:
            return classes["BulletHitEvent"](event.name, event.energy, self._java_bullet(event.bullet))
        if kind is BulletHitBulletEvent:
            return classes["BulletHitBulletEvent"](self._java_bullet(event.bullet), self._java_bullet(event.hit_bullet))
        if kind is BulletMissedEvent:
            return classes["BulletMissedEvent"](self._java_bullet(event.bullet))
        if kind is RobotDeathEvent:
            return classes["RobotDeathEvent"](event.name)
        if kind is SkippedTurnEvent:
            return classes["SkippedTurnEvent"](event.skipped_turn)
        if kind is WinEvent:
            return classes["WinEvent"]()
        if kind is DeathEvent:
            return classes["DeathEvent"]()
        if kind is RoundEndedEvent:
            return classes["RoundEndedEvent"](event.round, event.turns, event.total_turns)
        if kind is BattleEndedEvent:
            return classes["BattleEndedEvent"](event.is_aborted, None)
        if kind is MessageEvent:
            message = self._read_message(event.data)
            return None if message is None else classes["MessageEvent"](event.sender, message)
        raise TypeError(f"no Robocode event for {kind.__name__}")

    def _read_message(self, data: bytes) -> Any:
        """A teammate's message deserialized with the receiving robot's classes (``TeamRobotProxy``'s
        ``loadTeamMessages``; the shipped ``tankarena.RobotFiles`` reads it, or before that container is installed, a
        plain object stream, which finds only classes the robot's code on the stack can see); None (and the error
        on the robot's console) if it cannot be read."""
        jpype = self.j.jpype
        payload = jpype.JArray(jpype.JByte)(data)
        container = jpype.JClass("net.sf.robocode.core.ContainerBase").instance
        try:
            if container is not None and hasattr(container, "readMessage"):  # tankarena.RobotFiles
                return container.readMessage(payload, self.controller.robot_class.java_class.getClassLoader())
            stream = jpype.JClass("java.io.ObjectInputStream")(jpype.JClass("java.io.ByteArrayInputStream")(payload))
            try:
                return stream.readObject()
            finally:
                stream.close()
        except (jpype.JClass("java.io.IOException"), jpype.JClass("java.lang.ClassNotFoundException")) as exc:
            exc.printStackTrace(self.out)
            return None

    def test_condition(self, condition: Any) -> bool:
        self.testing_condition = True
        try:
            return bool(condition.test())
        finally:
            self.testing_condition = False

    def println(self, text: str) -> None:
        self.out.println(text)

    def output_lines(self) -> list[str]:
        lines = str(self._stream.toString("UTF-8")).splitlines()
        return lines[:_MAX_OUTPUT_LINES]

    def handler_failed(self, event_name: str, text: str) -> None:
        controller = self.controller
        controller.handler_exceptions += 1
        if len(controller.handler_errors) < MAX_KEPT_HANDLER_ERRORS:
            controller.handler_errors.append((self.status.time, event_name, text))

    def graphics(self) -> Any:
        if self._graphics is None:
            image = self.j.buffered_image(1, 1, self.j.buffered_image.TYPE_INT_ARGB)
            self._graphics = image.createGraphics()
        return self._graphics

    # --- IBasicRobotPeer ----------------------------------------------------------------------------------------
    def setCall(self) -> None:  # noqa: N802 - Java's names, from here on
        if not self.disabled:
            self.set_calls += 1
            if self.set_calls >= _MAX_CALLS:
                self.disabled = True
                self.println(f"SYSTEM: You have made {self.set_calls} calls to setXX methods without calling "
                             "execute()")
                raise self.j.disabled("Too many calls to setXX methods")

    def getCall(self) -> None:  # noqa: N802
        if not self.disabled:
            self.get_calls += 1
            if self.get_calls >= _MAX_CALLS:
                self.disabled = True
                self.println(f"SYSTEM: You have made {self.get_calls} calls to getXX methods without calling "
                             "execute()")
                raise self.j.disabled("Too many calls to getXX methods")

    def getName(self) -> Any:  # noqa: N802
        self.getCall()
        return self.name

    def getTime(self) -> int:  # noqa: N802
        self.getCall()
        return self.status.time

    def getEnergy(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.energy - self.fired_energy

    def getX(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.x

    def getY(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.y

    def getVelocity(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.velocity

    def getBodyHeading(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.heading_radians

    def getGunHeading(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.gun_heading_radians

    def getRadarHeading(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.radar_heading_radians

    def getGunHeat(self) -> float:  # noqa: N802
        self.getCall()
        return self.status.gun_heat + self.fired_heat

    def getBattleFieldWidth(self) -> float:  # noqa: N802
        self.getCall()
        return self.statics.battle_field_width

    def getBattleFieldHeight(self) -> float:  # noqa: N802
        self.getCall()
        return self.statics.battle_field_height

    def getOthers(self) -> int:  # noqa: N802
        self.getCall()
        return self.status.others

    def getNumSentries(self) -> int:  # noqa: N802
        self.getCall()
        return self.status.num_sentries

    def getNumRounds(self) -> int:  # noqa: N802
        self.getCall()
        return self.statics.num_rounds

    def getRoundNum(self) -> int:  # noqa: N802
        self.getCall()
        return self.status.round_num

    def getSentryBorderSize(self) -> int:  # noqa: N802
        self.getCall()
        return self.statics.sentry_border_size

    def getGunCoolingRate(self) -> float:  # noqa: N802
        self.getCall()
        return self.statics.gun_cooling_rate

    def getDistanceRemaining(self) -> float:  # noqa: N802
        self.getCall()
        return self.commands.distance_remaining

    def getBodyTurnRemaining(self) -> float:  # noqa: N802
        self.getCall()
        return self.commands.body_turn_remaining

    def getGunTurnRemaining(self) -> float:  # noqa: N802
        self.getCall()
        return self.commands.gun_turn_remaining

    def getRadarTurnRemaining(self) -> float:  # noqa: N802
        self.getCall()
        return self.commands.radar_turn_remaining

    def execute(self) -> None:
        self.execute_impl()

    def move(self, distance: float) -> None:
        self._set_move(distance)
        self.execute_impl()
        while self.commands.distance_remaining != 0:
            self.execute_impl()

    def turnBody(self, radians: float) -> None:  # noqa: N802
        self._set_turn_body(radians)
        self.execute_impl()
        while self.commands.body_turn_remaining != 0:
            self.execute_impl()

    def turnGun(self, radians: float) -> None:  # noqa: N802
        self.commands.gun_turn_remaining = float(radians)
        self.execute_impl()
        while self.commands.gun_turn_remaining != 0:
            self.execute_impl()

    def fire(self, power: float) -> Any:
        bullet = self.setFire(power)
        self.execute_impl()
        return bullet

    def setFire(self, power: float) -> Any:  # noqa: N802
        self.setCall()
        power = float(power)
        if math.isnan(power):
            self.println("SYSTEM: You cannot call fire(NaN)")
            return None
        energy = self.status.energy - self.fired_energy
        if self.status.gun_heat + self.fired_heat > 0 or energy == 0:
            return None
        power = min(energy, min(max(power, rules.MIN_BULLET_POWER), rules.MAX_BULLET_POWER))
        status = self.status
        top = self.events.top_event
        commands = self.commands
        self.next_bullet_id += 1
        bullet_id = self.next_bullet_id
        if (top is not None and top.getTime() == status.time and not self.advanced
                and status.gun_heading_radians == status.radar_heading_radians
                and isinstance(top, self.j.events["ScannedRobotEvent"])):
            heading = rules.normal_absolute_angle(status.heading_radians + float(top.getBearingRadians()))
            commands.fire_assist_angle = heading
        else:
            heading = status.gun_heading_radians
            commands.fire_assist_angle = None
        bullet = Bullet(heading, status.x, status.y, power, self.statics.name, bullet_id=bullet_id)
        java_bullet = self.j.bullet(heading, status.x, status.y, power, self.name, None, True, bullet_id)
        commands.fire_power = power
        commands.fire_bullet = bullet
        self.fired_energy += power
        self.fired_heat += rules.gun_heat(power)
        self.bullets[bullet_id] = (bullet, java_bullet)
        return java_bullet

    def _color(self, part: str, color: Any) -> None:
        value = None if color is None else (int(color.getRed()), int(color.getGreen()), int(color.getBlue()))
        setattr(self.commands.colors, part, value)

    def setBodyColor(self, color: Any) -> None:  # noqa: N802
        self._color("body", color)

    def setGunColor(self, color: Any) -> None:  # noqa: N802
        self._color("gun", color)

    def setRadarColor(self, color: Any) -> None:  # noqa: N802
        self._color("radar", color)

    def setBulletColor(self, color: Any) -> None:  # noqa: N802
        self._color("bullet", color)

    def setScanColor(self, color: Any) -> None:  # noqa: N802
        self._color("scan", color)

    def getGraphics(self) -> Any:  # noqa: N802
        self.getCall()
        return self.graphics()

    def setDebugProperty(self, key: Any, value: Any) -> None:  # noqa: N802
        self.setCall()

    def rescan(self) -> None:
        events = self.events
        scanned = events.priorities["ScannedRobotEvent"]
        reset = events.top_priority == scanned
        previous = events.is_interruptible(scanned)
        if reset:
            events.set_interruptible(scanned, True)
        self.commands.scan = True
        self.execute_impl()
        if reset:
            events.set_interruptible(scanned, previous)

    # --- IStandardRobotPeer -------------------------------------------------------------------------------------
    def stop(self, overwrite: bool) -> None:
        self._set_stop(overwrite)
        self.execute_impl()

    def resume(self) -> None:
        self._set_resume()
        self.execute_impl()

    def turnRadar(self, radians: float) -> None:  # noqa: N802
        self.commands.radar_turn_remaining = float(radians)
        self.execute_impl()
        while self.commands.radar_turn_remaining != 0:
            self.execute_impl()

    def setAdjustGunForBodyTurn(self, adjust: bool) -> None:  # noqa: N802
        self.setCall()
        self.commands.adjust_gun_for_body_turn = bool(adjust)

    def setAdjustRadarForGunTurn(self, adjust: bool) -> None:  # noqa: N802
        self.setCall()
        self.commands.adjust_radar_for_gun_turn = bool(adjust)
        if not self.commands.adjust_radar_for_body_turn_set:
            self.commands.adjust_radar_for_body_turn = bool(adjust)

    def setAdjustRadarForBodyTurn(self, adjust: bool) -> None:  # noqa: N802
        self.setCall()
        self.commands.adjust_radar_for_body_turn = bool(adjust)
        self.commands.adjust_radar_for_body_turn_set = True

    def _set_move(self, distance: float) -> None:
        if self.status.energy - self.fired_energy == 0:
            return
        self.commands.distance_remaining = float(distance)

    def _set_turn_body(self, radians: float) -> None:
        if self.status.energy - self.fired_energy > 0:
            self.commands.body_turn_remaining = float(radians)

    def _set_stop(self, overwrite: bool) -> None:
        c = self.commands
        if not self.is_stopped or overwrite:
            self.saved = (c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining)
        self.is_stopped = True
        c.distance_remaining = c.body_turn_remaining = c.gun_turn_remaining = c.radar_turn_remaining = 0.0

    def _set_resume(self) -> None:
        if self.is_stopped:
            self.is_stopped = False
            c = self.commands
            c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining = self.saved

    # --- IAdvancedRobotPeer -------------------------------------------------------------------------------------
    def isAdjustGunForBodyTurn(self) -> bool:  # noqa: N802
        self.getCall()
        return self.commands.adjust_gun_for_body_turn

    def isAdjustRadarForGunTurn(self) -> bool:  # noqa: N802
        self.getCall()
        return self.commands.adjust_radar_for_gun_turn

    def isAdjustRadarForBodyTurn(self) -> bool:  # noqa: N802
        self.getCall()
        return self.commands.adjust_radar_for_body_turn

    def setStop(self, overwrite: bool) -> None:  # noqa: N802
        self.setCall()
        self._set_stop(overwrite)

    def setResume(self) -> None:  # noqa: N802
        self.setCall()
        self._set_resume()

    def setMove(self, distance: float) -> None:  # noqa: N802
        self.setCall()
        self._set_move(distance)

    def setTurnBody(self, radians: float) -> None:  # noqa: N802
        self.setCall()
        self._set_turn_body(radians)

    def setTurnGun(self, radians: float) -> None:  # noqa: N802
        self.setCall()
        self.commands.gun_turn_remaining = float(radians)

    def setTurnRadar(self, radians: float) -> None:  # noqa: N802
        self.setCall()
        self.commands.radar_turn_remaining = float(radians)

    def setMaxTurnRate(self, rate: float) -> None:  # noqa: N802
        self.setCall()
        rate = float(rate)
        if math.isnan(rate):
            self.println(f"You cannot setMaxTurnRate to: {rate}")
            return
        self.commands.max_turn_rate = min(abs(rate), rules.MAX_TURN_RATE)

    def setMaxVelocity(self, velocity: float) -> None:  # noqa: N802
        self.setCall()
        velocity = float(velocity)
        if math.isnan(velocity):
            self.println(f"You cannot setMaxVelocity to: {velocity}")
            return
        self.commands.max_velocity = min(abs(velocity), rules.MAX_VELOCITY)

    def waitFor(self, condition: Any) -> None:  # noqa: N802
        self.wait_condition = condition
        self.execute_impl()
        while not condition.test():
            self.execute_impl()
        self.wait_condition = None

    def setInterruptible(self, interruptible: bool) -> None:  # noqa: N802
        self.setCall()
        self.events.set_interruptible(self.events.top_priority, bool(interruptible))

    def setEventPriority(self, event_class: Any, priority: int) -> None:  # noqa: N802
        self.setCall()
        self.events.set_event_priority(None if event_class is None else str(event_class), int(priority))

    def getEventPriority(self, event_class: Any) -> int:  # noqa: N802
        self.getCall()
        return self.events.get_event_priority(None if event_class is None else str(event_class))

    def addCustomEvent(self, condition: Any) -> None:  # noqa: N802
        self.setCall()
        self.events.custom_events.append(condition)

    def removeCustomEvent(self, condition: Any) -> None:  # noqa: N802
        self.setCall()
        for i, known in enumerate(self.events.custom_events):
            if known.equals(condition):
                del self.events.custom_events[i]
                return

    def clearAllEvents(self) -> None:  # noqa: N802
        self.setCall()
        self.events.clear(False)

    def getAllEvents(self) -> Any:  # noqa: N802
        self.getCall()
        found = self.j.array_list()
        for event in self.events.queue:
            found.add(event)
        return found

    def getStatusEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("StatusEvent")

    def getBulletMissedEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("BulletMissedEvent")

    def getBulletHitBulletEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("BulletHitBulletEvent")

    def getBulletHitEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("BulletHitEvent")

    def getHitByBulletEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("HitByBulletEvent")

    def getHitRobotEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("HitRobotEvent")

    def getHitWallEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("HitWallEvent")

    def getRobotDeathEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("RobotDeathEvent")

    def getScannedRobotEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("ScannedRobotEvent")

    def _data_dir(self) -> Path:
        directory = data_directory(self.statics, self.statics.name)
        directory.mkdir(parents=True, exist_ok=True)
        return directory

    def getDataDirectory(self) -> Any:  # noqa: N802
        self.getCall()
        return self.j.file(str(self._data_dir()))

    def getDataFile(self, filename: Any) -> Any:  # noqa: N802
        self.getCall()
        name = str(filename)
        if ".." in name:
            raise self.j.jpype.JClass("java.security.AccessControlException")("no relative path allowed")
        return self.j.file(str(self._data_dir() / Path(name).name))

    def getDataQuotaAvailable(self) -> int:  # noqa: N802
        self.getCall()
        return int(self.controller.data_files.getDataQuotaAvailable())

    # --- ITeamRobotPeer -----------------------------------------------------------------------------------------
    def getTeammates(self) -> Any:  # noqa: N802
        self.getCall()
        teammates = self.statics.teammates
        if teammates is None:
            return None
        jpype = self.j.jpype
        return jpype.JArray(jpype.JString)(list(teammates))

    def isTeammate(self, name: Any) -> bool:  # noqa: N802
        self.getCall()
        if name is None:
            return False
        name = str(name)
        return name == self.statics.name or name in (self.statics.teammates or ())

    def broadcastMessage(self, message: Any) -> None:  # noqa: N802
        self.sendMessage(None, message)

    def sendMessage(self, name: Any, message: Any) -> None:  # noqa: N802
        self.setCall()
        jpype = self.j.jpype
        io_exception = jpype.JClass("java.io.IOException")
        try:
            if not self.robot_statics.team:
                raise io_exception("You are not on a team.")
            buffer = jpype.JClass("java.io.ByteArrayOutputStream")(_MAX_MESSAGE_SIZE)
            writer = jpype.JClass("java.io.ObjectOutputStream")(buffer)
            writer.writeObject(message)
            writer.flush()
            data = bytes(buffer.toByteArray())
            if len(data) > _MAX_MESSAGE_SIZE:
                raise io_exception(f"Message too big. {len(data)}>{_MAX_MESSAGE_SIZE}")
        except io_exception as exc:
            exc.printStackTrace(self.out)
            raise
        self.outbox.append((None if name is None else str(name), data))

    def getMessageEvents(self) -> Any:  # noqa: N802
        self.getCall()
        return self.events.events_of("MessageEvent")

    # --- IJuniorRobotPeer ---------------------------------------------------------------------------------------
    def turnAndMove(self, distance: float, radians: float) -> None:  # noqa: N802
        """Move along a curve (``JuniorRobotProxy.turnAndMove``): the body turns as the robot drives."""
        distance, radians = float(distance), float(radians)
        if distance == 0:
            self.turnBody(radians)
            return
        commands = self.commands
        saved_velocity, saved_turn_rate = commands.max_velocity, commands.max_turn_rate
        max_velocity, turns = curve_plan(distance, radians)
        abs_distance = abs(distance)
        commands.max_velocity = min(abs(max_velocity), rules.MAX_VELOCITY)
        self._set_move(distance)
        self._set_turn_body(radians)
        for _ in range(turns, -1, -1):
            commands.max_turn_rate = min(abs(self.getVelocity() * radians / abs_distance), rules.MAX_TURN_RATE)
            self.execute_impl()
        commands.max_velocity, commands.max_turn_rate = saved_velocity, saved_turn_rate


@functools.cache
def _peer() -> type:
    return _peer_class()


def new_peer(controller: JavaController, statics: RobotStatics, commands: Commands, status: RobotStatus) -> _PeerImpl:
    """A new peer (a Java object implementing Robocode's robot peer interfaces) for one robot and round."""
    return _peer()(controller, statics, commands, status)
