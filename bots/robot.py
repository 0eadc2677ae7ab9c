"""Robocode's robot classes in Python: ``Robot``, ``AdvancedRobot`` and ``RateControlRobot``.

A bot's code reads like its Java original: ``self.ahead(100)`` blocks until the move is done. Each bot runs in a
greenlet of its own (no OS thread): a blocking call hands its commands to the engine by switching back to it, and
the engine switches into the bot again with the next turn's status and events. Events are dispatched with
Robocode's rules (``EventManager.processEvents``): older first, then higher priority first; a higher-priority event
nests inside a running handler; an equal-priority event waits unless the running handler is interruptible, and
``scan()`` inside ``on_scanned_robot`` makes it so, which restarts the handler.
"""

from __future__ import annotations

import copy
import functools
import math
import traceback
import weakref
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import ClassVar

import greenlet
import numpy as np

from arena import rules
from arena.battle import MAX_KEPT_HANDLER_ERRORS
from arena.controller import Color, Commands, RobotKind, RobotStatics
from arena.events import (
    EVENT_CLASSES,
    Bullet,
    CustomEvent,
    Event,
    PaintEvent,
    RobotStatus,
    ScannedRobotEvent,
    StatusEvent,
)
from arena.interrupts import user_interrupted
from arena.paint import Graphics
from arena.watchdog import BotTimeout
from bots.data_files import DataFiles, data_directory

_NO_PRIORITY = -(2**31)
JAVA_ERRORS = (RecursionError, MemoryError)
"""Exceptions that stand for Java's ``Error``s (StackOverflowError, OutOfMemoryError): like any exception that is
not an ``Exception`` (``SystemExit``, ``KeyboardInterrupt``), they are not caught in a handler and disable the bot."""

_MAX_EVENT_AGE = rules.MAX_EVENT_AGE
_MAX_VELOCITY = rules.MAX_VELOCITY  # the setters' caps: a module global is found faster than rules' attribute
_MAX_TURN_RATE = rules.MAX_TURN_RATE
_TRACEBACK_FRAMES = 30
"""Innermost frames kept of a failing bot's traceback (a runaway recursion has thousands)."""
_getcurrent = greenlet.getcurrent


class _RobotStopped(BaseException):  # noqa: N818 - control flow, like Robocode's DeathException
    """The round is over for this robot (it died, won, or was halted): its code stops at the next turn."""


class _EventInterrupted(BaseException):  # noqa: N818 - control flow, like Robocode's EventInterruptedException
    """An interruptible handler is aborted so that a new event of its priority can start fresh."""

    def __init__(self, priority: int) -> None:
        super().__init__(priority)
        self.priority = priority


class Condition:
    """A condition for custom events and ``wait_for``: override ``test()`` or pass ``test=``."""

    def __init__(self, name: str | None = None, priority: int = 80, test: Callable[[], bool] | None = None) -> None:
        self.name = name or type(self).__name__
        self.priority = priority
        self._test = test

    def test(self) -> bool:
        """True when the condition holds."""
        if self._test is None:
            raise NotImplementedError("give Condition a test= function or override test()")
        return bool(self._test())

    def __repr__(self) -> str:
        return f"Condition({self.name!r}, priority={self.priority})"


class TurnCompleteCondition(Condition):
    """True when the robot's body has finished turning."""

    def __init__(self, robot: AdvancedRobot, priority: int = 80) -> None:
        super().__init__("TurnCompleteCondition", priority)
        self.robot = robot

    def test(self) -> bool:
        return self.robot.get_turn_remaining() == 0


class MoveCompleteCondition(Condition):
    """True when the robot has finished moving."""

    def __init__(self, robot: AdvancedRobot, priority: int = 80) -> None:
        super().__init__("MoveCompleteCondition", priority)
        self.robot = robot

    def test(self) -> bool:
        return self.robot.get_distance_remaining() == 0


class GunTurnCompleteCondition(Condition):
    """True when the gun has finished turning."""

    def __init__(self, robot: AdvancedRobot, priority: int = 80) -> None:
        super().__init__("GunTurnCompleteCondition", priority)
        self.robot = robot

    def test(self) -> bool:
        return self.robot.get_gun_turn_remaining() == 0


class RadarTurnCompleteCondition(Condition):
    """True when the radar has finished turning."""

    def __init__(self, robot: AdvancedRobot, priority: int = 80) -> None:
        super().__init__("RadarTurnCompleteCondition", priority)
        self.robot = robot

    def test(self) -> bool:
        return self.robot.get_radar_turn_remaining() == 0


class BotOutput:
    """The bot's console (Robocode's ``out``): lines are kept, a bounded number of them."""

    MAX_LINES = 1000

    def __init__(self) -> None:
        self.lines: list[str] = []

    def print(self, *values: object) -> None:
        """Write a line to the bot's console."""
        if len(self.lines) < self.MAX_LINES:
            self.lines.append(" ".join(str(v) for v in values))

    println = print


class _EventManager:
    """The robot-side event queue and dispatcher (Robocode's ``EventManager``)."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.queue: list[Event] = []
        self.custom_events: list[Condition] = []
        self.top_priority = _NO_PRIORITY
        self.top_event: Event | None = None
        self.interruptible: dict[int, bool] = {}
        self.priorities: dict[type, int] = {}
        cls = type(robot)
        self.handlers = {name: getattr(robot, name) for name in _HANDLER_NAMES  # TeamRobot adds a handler
                         if getattr(cls, name, None) is not getattr(Robot, name, None)}
        self.wants_status = "on_status" in self.handlers
        """StatusEvents are queued only for bots that handle them: they are dispatched at once otherwise."""
        self.paints = False
        """A PaintEvent is queued every turn: the bot has ``on_paint`` and painting is on for it."""
        if "on_paint" in self.handlers:
            self.handlers["on_paint"] = lambda _event: robot.on_paint(robot.get_graphics())

    def priority(self, event: Event) -> int:
        cls = type(event)
        if cls is CustomEvent:
            return event.priority
        priority = self.priorities.get(cls)
        return event.DEFAULT_PRIORITY if priority is None else priority

    def _sort_key(self, event: Event) -> tuple[int, int, float]:
        distance = event.distance if isinstance(event, ScannedRobotEvent) else 0.0
        return (event.time, -self.priority(event), distance)

    def new_turn(self, status: RobotStatus, events: Sequence[Event] = ()) -> None:
        """Queue a turn's status and events, then dispatch them (what every ``execute()`` ends with)."""
        if self.wants_status:
            self.queue.append(StatusEvent(time=status.time, status=status))
        if self.paints:
            self.queue.append(PaintEvent(time=status.time))
        self.queue.extend(events)
        self.process_events(status.time)

    def process_events(self, time: int) -> None:
        too_old = time - _MAX_EVENT_AGE  # Robocode drops events from this turn and before (EventQueue.clear)
        queue = self.queue
        # the queue was sorted oldest first by the last call and only newer events were added since
        if queue and queue[0].time <= too_old:
            queue[:] = [e for e in queue if e.time > too_old or e.CRITICAL]
        if self.custom_events:
            for condition in list(self.custom_events):
                if self.robot._test_condition(condition):
                    queue.append(CustomEvent(time=time, condition=condition))
        if len(queue) > 1:
            queue.sort(key=self._sort_key)
        while queue:
            event = queue[0]
            priority = self.priority(event)
            if priority < self.top_priority:
                break
            if priority == self.top_priority:
                if self.top_priority > _NO_PRIORITY and self.interruptible.get(priority, False):
                    self.interruptible[priority] = False
                    raise _EventInterrupted(priority)
                break
            old_priority = self.top_priority
            self.top_priority = priority
            self.top_event = event
            queue.pop(0)
            try:
                handler = self.handlers.get(event.HANDLER)
                if handler is not None:
                    try:
                        handler(event)
                    except Exception as exc:  # noqa: BLE001 - Robocode's dispatch logs a handler's exception
                        if isinstance(exc, JAVA_ERRORS):
                            raise
                        self.robot._handler_failed(event, exc)
                self.interruptible[priority] = False
            except _EventInterrupted:
                self.top_event = None
            except BaseException:
                self.top_event = None
                raise
            finally:
                self.top_priority = old_priority


class Robot:
    """Robocode's ``Robot``: blocking calls only, fire assist, no wall damage.

    Subclass it, write ``run()`` and the ``on_*`` handlers you need. See ``docs/bot-api.md``.
    """

    KIND: ClassVar[RobotKind] = RobotKind.ROBOT

    # --- the bot's code -----------------------------------------------------------------------------------------
    def run(self) -> None:
        """The robot's main loop; when it returns the robot sits still and keeps receiving events."""

    def on_scanned_robot(self, event: Event) -> None:
        """The radar saw a robot."""

    def on_hit_by_bullet(self, event: Event) -> None:
        """A bullet hit this robot."""

    def on_hit_robot(self, event: Event) -> None:
        """This robot collided with another."""

    def on_hit_wall(self, event: Event) -> None:
        """This robot hit a wall."""

    def on_bullet_hit(self, event: Event) -> None:
        """This robot's bullet hit a robot."""

    def on_bullet_hit_bullet(self, event: Event) -> None:
        """This robot's bullet hit a bullet."""

    def on_bullet_missed(self, event: Event) -> None:
        """This robot's bullet hit a wall."""

    def on_robot_death(self, event: Event) -> None:
        """Another robot died."""

    def on_death(self, event: Event) -> None:
        """This robot died."""

    def on_win(self, event: Event) -> None:
        """This robot won the round."""

    def on_round_ended(self, event: Event) -> None:
        """The round ended."""

    def on_battle_ended(self, event: Event) -> None:
        """The battle ended."""

    def on_status(self, event: Event) -> None:
        """Sent every turn with the robot's status."""

    def on_skipped_turn(self, event: Event) -> None:
        """This robot took too long and skipped a turn."""

    def on_custom_event(self, event: Event) -> None:
        """A custom event's condition tested true."""

    def on_paint(self, g: Graphics) -> None:
        """Painting is on for this robot: draw on ``g`` (battlefield coordinates, y up); called once per turn."""

    # --- interactive events: keyboard and mouse in a watched battle's window (battlefield coordinates) ----------
    def on_key_pressed(self, event: Event) -> None:
        """A key went down."""

    def on_key_released(self, event: Event) -> None:
        """A key went up."""

    def on_key_typed(self, event: Event) -> None:
        """A character was typed."""

    def on_mouse_moved(self, event: Event) -> None:
        """The mouse moved with no button down."""

    def on_mouse_dragged(self, event: Event) -> None:
        """The mouse moved with a button down."""

    def on_mouse_pressed(self, event: Event) -> None:
        """A mouse button went down."""

    def on_mouse_released(self, event: Event) -> None:
        """A mouse button went up."""

    def on_mouse_clicked(self, event: Event) -> None:
        """A mouse button was clicked."""

    def on_mouse_entered(self, event: Event) -> None:
        """The mouse came into the battlefield."""

    def on_mouse_exited(self, event: Event) -> None:
        """The mouse left the battlefield."""

    def on_mouse_wheel_moved(self, event: Event) -> None:
        """The mouse wheel turned."""

    # --- blocking calls -----------------------------------------------------------------------------------------
    def ahead(self, distance: float) -> None:
        """Move forward ``distance`` pixels (backward if negative); returns when the move is done."""
        self._set_move(distance)
        self.execute_turn()
        while self._commands.distance_remaining != 0:
            self.execute_turn()

    def back(self, distance: float) -> None:
        """Move backward ``distance`` pixels; returns when the move is done."""
        self.ahead(-distance)

    def turn_right(self, degrees: float) -> None:
        """Turn the body right; returns when the turn is done."""
        self._turn_body(math.radians(degrees))

    def turn_left(self, degrees: float) -> None:
        """Turn the body left; returns when the turn is done."""
        self._turn_body(-math.radians(degrees))

    def turn_gun_right(self, degrees: float) -> None:
        """Turn the gun right; returns when the turn is done."""
        self._turn_gun(math.radians(degrees))

    def turn_gun_left(self, degrees: float) -> None:
        """Turn the gun left; returns when the turn is done."""
        self._turn_gun(-math.radians(degrees))

    def turn_radar_right(self, degrees: float) -> None:
        """Turn the radar right; returns when the turn is done."""
        self._turn_radar(math.radians(degrees))

    def turn_radar_left(self, degrees: float) -> None:
        """Turn the radar left; returns when the turn is done."""
        self._turn_radar(-math.radians(degrees))

    def fire(self, power: float) -> Bullet | None:
        """Fire a bullet of ``power`` (0.1 to 3) if the gun is cool; takes one turn."""
        bullet = self._set_fire(power)
        self.execute_turn()
        return bullet

    fire_bullet = fire

    def scan(self) -> None:
        """Scan with the radar this turn even if nothing moved; inside ``on_scanned_robot`` it restarts it."""
        manager = self._events
        scanned_priority = manager.priorities.get(ScannedRobotEvent, ScannedRobotEvent.DEFAULT_PRIORITY)
        reset = manager.top_priority == scanned_priority
        previous = manager.interruptible.get(scanned_priority, False)
        if reset:
            manager.interruptible[scanned_priority] = True
        self._commands.scan = True
        self.execute_turn()
        if reset:
            manager.interruptible[scanned_priority] = previous

    def stop(self, overwrite: bool = False) -> None:
        """Stop moving and turning, remembering what was left for ``resume()``; takes one turn."""
        self._set_stop(overwrite)
        self.execute_turn()

    def resume(self) -> None:
        """Resume the movement stopped by ``stop()``; takes one turn."""
        self._set_resume()
        self.execute_turn()

    def do_nothing(self) -> None:
        """Let one turn pass."""
        self.execute_turn()

    # --- settings -----------------------------------------------------------------------------------------------
    def set_adjust_gun_for_robot_turn(self, independent: bool) -> None:
        """Keep the gun still while the body turns."""
        self._commands.adjust_gun_for_body_turn = bool(independent)

    def set_adjust_radar_for_robot_turn(self, independent: bool) -> None:
        """Keep the radar still while the body turns."""
        self._commands.adjust_radar_for_body_turn = bool(independent)
        self._commands.adjust_radar_for_body_turn_set = True

    def set_adjust_radar_for_gun_turn(self, independent: bool) -> None:
        """Keep the radar still while the gun turns (and, unless set otherwise, while the body turns)."""
        self._commands.adjust_radar_for_gun_turn = bool(independent)
        if not self._commands.adjust_radar_for_body_turn_set:
            self._commands.adjust_radar_for_body_turn = bool(independent)

    def set_colors(self, body: Color | None = None, gun: Color | None = None, radar: Color | None = None,
                   bullet: Color | None = None, scan: Color | None = None) -> None:
        """Set the robot's colours (RGB tuples); ``None`` leaves a colour as it is."""
        colors = self._commands.colors
        for part, value in (("body", body), ("gun", gun), ("radar", radar), ("bullet", bullet), ("scan", scan)):
            if value is not None:
                setattr(colors, part, tuple(int(c) for c in value))

    def set_body_color(self, color: Color) -> None:
        """Set the body colour."""
        self.set_colors(body=color)

    def set_gun_color(self, color: Color) -> None:
        """Set the gun colour."""
        self.set_colors(gun=color)

    def set_radar_color(self, color: Color) -> None:
        """Set the radar colour."""
        self.set_colors(radar=color)

    def set_bullet_color(self, color: Color) -> None:
        """Set the bullet colour."""
        self.set_colors(bullet=color)

    def set_scan_color(self, color: Color) -> None:
        """Set the radar arc's colour."""
        self.set_colors(scan=color)

    # --- getters ------------------------------------------------------------------------------------------------
    def get_x(self) -> float:
        """X of the robot's centre."""
        return self._status.x

    def get_y(self) -> float:
        """Y of the robot's centre."""
        return self._status.y

    # The degree getters use Robocode's own expressions, operation for operation, so that bots that compare
    # angles for equality (TrackFire's ``bearing_from_gun == 0``) take the same branches as in Java.
    def get_heading(self) -> float:
        """Body heading in degrees, [0, 360)."""
        degrees = 180.0 * self._status.heading_radians / math.pi
        while degrees < 0:
            degrees += 360
        while degrees >= 360:
            degrees -= 360
        return degrees

    def get_gun_heading(self) -> float:
        """Gun heading in degrees."""
        return self._status.gun_heading_radians * 180.0 / math.pi

    def get_radar_heading(self) -> float:
        """Radar heading in degrees."""
        return self._status.radar_heading_radians * 180.0 / math.pi

    def get_velocity(self) -> float:
        """Velocity in pixels per turn (negative when moving backward)."""
        return self._status.velocity

    def get_energy(self) -> float:
        """Energy left."""
        return self._status.energy - self._fired_energy

    def get_gun_heat(self) -> float:
        """Gun heat; the gun can fire at 0."""
        return self._status.gun_heat + self._fired_heat

    def get_gun_cooling_rate(self) -> float:
        """Gun heat lost per turn."""
        return self._statics.gun_cooling_rate

    def get_battle_field_width(self) -> float:
        """Battlefield width."""
        return self._statics.battle_field_width

    def get_battle_field_height(self) -> float:
        """Battlefield height."""
        return self._statics.battle_field_height

    def get_width(self) -> float:
        """Robot width (36)."""
        return rules.ROBOT_SIZE

    def get_height(self) -> float:
        """Robot height (36)."""
        return rules.ROBOT_SIZE

    def get_others(self) -> int:
        """Opponents still alive."""
        return self._status.others

    def get_num_sentries(self) -> int:
        """Sentry robots alive."""
        return self._status.num_sentries

    def get_sentry_border_size(self) -> int:
        """Width of the border area sentry robots keep to (Robocode's ``sentryBorderSize``, 100 by default)."""
        return self._statics.sentry_border_size

    def get_num_rounds(self) -> int:
        """Rounds in the battle."""
        return self._statics.num_rounds

    def get_round_num(self) -> int:
        """The current round, from 0."""
        return self._status.round_num

    def get_time(self) -> int:
        """The current turn of the round."""
        return self._status.time

    def get_name(self) -> str:
        """This robot's name in the battle."""
        return self._statics.name

    def get_graphics(self) -> Graphics:
        """This robot's graphics, to paint on outside ``on_paint`` too; what is painted shows with the turn's
        commands. While painting is off for the robot, calls on it are dropped."""
        return self._graphics

    # --- the machinery ------------------------------------------------------------------------------------------
    def _main(self) -> None:
        """What the bot's greenlet runs: ``run()`` (a JuniorRobot wraps it in Robocode's loop)."""
        self.run()

    def _attach(self, controller: BotController, statics: RobotStatics, commands: Commands,
                status: RobotStatus) -> None:
        self._controller = weakref.ref(controller)
        """Weak: the bot's suspended greenlet must not keep its controller alive (see ``BotController``)."""
        self._statics = statics
        self._commands = commands
        self._status = status
        self._fired_energy = 0.0
        self._fired_heat = 0.0
        self._stopped = False
        self._saved = (0.0, 0.0, 0.0, 0.0)
        self._testing_condition = False
        self._events = _EventManager(self)
        self._graphics = Graphics()
        self._painting = False
        self._set_painting(controller.painting)
        self.out = BotOutput()
        self._random = None
        self._random_seed = (controller.entropy, (statics.index, status.round_num))

    @property
    def random(self) -> np.random.Generator:
        """This bot's own random generator, seeded from the battle's seed and the bot's index and round.

        Made at its first use in a round: most bots never draw, and a generator costs more than a dozen turns.
        """
        if self._random is None and self._random_seed is not None:
            entropy, spawn_key = self._random_seed
            self._random = np.random.default_rng(np.random.SeedSequence(entropy=entropy, spawn_key=spawn_key))
        return self._random

    @random.setter
    def random(self, generator: np.random.Generator) -> None:
        self._random = generator

    def execute_turn(self) -> None:
        """End this turn: hand the commands to the engine and process the next turn's events."""
        if self._testing_condition:
            raise RuntimeError("a condition's test() must not take a turn")
        controller = self._controller()
        if controller is None or controller.stopping:
            raise _RobotStopped
        engine = controller.engine
        if self._painting:
            controller.paint_ops = self._graphics.take()
        controller = None  # not held while suspended: a dropped battle's controller must be freeable
        status, events = engine.switch()
        self._status = status
        self._fired_energy = 0.0
        self._fired_heat = 0.0
        self._events.new_turn(status, events)
        controller = self._controller()
        if controller is None or controller.stopping:
            raise _RobotStopped

    def _set_move(self, distance: float) -> None:
        if self.get_energy() == 0:
            return
        self._commands.distance_remaining = float(distance)

    def _set_turn_body(self, radians: float) -> None:
        if self.get_energy() > 0:
            self._commands.body_turn_remaining = float(radians)

    def _turn_body(self, radians: float) -> None:
        self._set_turn_body(radians)
        self.execute_turn()
        while self._commands.body_turn_remaining != 0:
            self.execute_turn()

    def _turn_gun(self, radians: float) -> None:
        self._commands.gun_turn_remaining = float(radians)
        self.execute_turn()
        while self._commands.gun_turn_remaining != 0:
            self.execute_turn()

    def _turn_radar(self, radians: float) -> None:
        self._commands.radar_turn_remaining = float(radians)
        self.execute_turn()
        while self._commands.radar_turn_remaining != 0:
            self.execute_turn()

    def _set_fire(self, power: float) -> Bullet | None:
        if math.isnan(power):
            self.out.print("SYSTEM: You cannot call fire(NaN)")
            return None
        if self.get_gun_heat() > 0 or self.get_energy() == 0:
            return None
        power = rules.clamp_bullet_power(power, self.get_energy())
        status = self._status
        event = self._events.top_event
        commands = self._commands
        if (self.KIND is RobotKind.ROBOT and isinstance(event, ScannedRobotEvent) and event.time == status.time
                and status.gun_heading_radians == status.radar_heading_radians):
            heading = rules.normal_absolute_angle(status.heading_radians + event.bearing_radians)
            commands.fire_assist_angle = heading
        else:
            heading = status.gun_heading_radians
            commands.fire_assist_angle = None
        controller = self._controller()
        if controller is None:
            raise _RobotStopped
        controller.bullet_count += 1
        bullet = Bullet(heading, status.x, status.y, power, self._statics.name, bullet_id=controller.bullet_count)
        commands.fire_power = power
        commands.fire_bullet = bullet
        self._fired_energy += power
        self._fired_heat += rules.gun_heat(power)
        return bullet

    def _set_stop(self, overwrite: bool) -> None:
        c = self._commands
        if not self._stopped or overwrite:
            self._saved = (c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining,
                           c.radar_turn_remaining)
        self._stopped = True
        c.distance_remaining = c.body_turn_remaining = c.gun_turn_remaining = c.radar_turn_remaining = 0.0

    def _set_resume(self) -> None:
        if self._stopped:
            self._stopped = False
            c = self._commands
            (c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining,
             c.radar_turn_remaining) = self._saved

    def _handler_failed(self, event: Event, exc: Exception) -> None:
        """A handler raised: logged to the bot's console and counted, as Robocode's ``EventManager.dispatch``."""
        event_name = type(event).__name__
        text = traceback.format_exception_only(exc)[-1].strip()
        self.out.print(f"SYSTEM: {type(exc).__name__} occurred on {event_name}")
        self.out.print(text)
        frames = traceback.extract_tb(exc.__traceback__)
        if frames:
            frame = frames[-1]
            self.out.print(f"\tat {frame.name} ({Path(frame.filename).name}:{frame.lineno})")
        controller = self._controller()
        if controller is not None:
            controller.handler_exceptions += 1
            if len(controller.handler_errors) < MAX_KEPT_HANDLER_ERRORS:
                controller.handler_errors.append((self._status.time, event_name, text))

    def _set_painting(self, enabled: bool) -> None:
        """Painting on or off for this robot: its graphics keep calls, ``on_paint`` is called every turn."""
        self._painting = bool(enabled)
        self._graphics.enabled = self._painting
        if not self._painting:
            self._graphics.ops.clear()
        self._events.paints = self._painting and "on_paint" in self._events.handlers

    def _test_condition(self, condition: Condition) -> bool:
        self._testing_condition = True
        try:
            return condition.test()
        finally:
            self._testing_condition = False


_HANDLER_NAMES = tuple(cls.HANDLER for cls in EVENT_CLASSES.values())


class AdvancedRobot(Robot):
    """Robocode's ``AdvancedRobot``: adds non-blocking setters and ``execute()``; takes wall damage."""

    KIND: ClassVar[RobotKind] = RobotKind.ADVANCED

    def execute(self) -> None:
        """Carry out all the set_* commands: this turn ends here."""
        self.execute_turn()

    def set_ahead(self, distance: float) -> None:
        """Move forward at the next execute."""
        self._set_move(distance)

    def set_back(self, distance: float) -> None:
        """Move backward at the next execute."""
        self._set_move(-distance)

    def set_turn_right(self, degrees: float) -> None:
        """Turn the body right."""
        self._set_turn_body(math.radians(degrees))

    def set_turn_left(self, degrees: float) -> None:
        """Turn the body left."""
        self._set_turn_body(-math.radians(degrees))

    def set_turn_right_radians(self, radians: float) -> None:
        """Turn the body right, in radians."""
        self._set_turn_body(radians)

    def set_turn_left_radians(self, radians: float) -> None:
        """Turn the body left, in radians."""
        self._set_turn_body(-radians)

    def set_turn_gun_right(self, degrees: float) -> None:
        """Turn the gun right."""
        self._commands.gun_turn_remaining = math.radians(degrees)

    def set_turn_gun_left(self, degrees: float) -> None:
        """Turn the gun left."""
        self._commands.gun_turn_remaining = -math.radians(degrees)

    def set_turn_gun_right_radians(self, radians: float) -> None:
        """Turn the gun right, in radians."""
        self._commands.gun_turn_remaining = float(radians)

    def set_turn_gun_left_radians(self, radians: float) -> None:
        """Turn the gun left, in radians."""
        self._commands.gun_turn_remaining = -float(radians)

    def set_turn_radar_right(self, degrees: float) -> None:
        """Turn the radar right."""
        self._commands.radar_turn_remaining = math.radians(degrees)

    def set_turn_radar_left(self, degrees: float) -> None:
        """Turn the radar left."""
        self._commands.radar_turn_remaining = -math.radians(degrees)

    def set_turn_radar_right_radians(self, radians: float) -> None:
        """Turn the radar right, in radians."""
        self._commands.radar_turn_remaining = float(radians)

    def set_turn_radar_left_radians(self, radians: float) -> None:
        """Turn the radar left, in radians."""
        self._commands.radar_turn_remaining = -float(radians)

    def turn_right_radians(self, radians: float) -> None:
        """Turn the body right, in radians; returns when done."""
        self._turn_body(radians)

    def turn_left_radians(self, radians: float) -> None:
        """Turn the body left, in radians; returns when done."""
        self._turn_body(-radians)

    def turn_gun_right_radians(self, radians: float) -> None:
        """Turn the gun right, in radians; returns when done."""
        self._turn_gun(radians)

    def turn_gun_left_radians(self, radians: float) -> None:
        """Turn the gun left, in radians; returns when done."""
        self._turn_gun(-radians)

    def turn_radar_right_radians(self, radians: float) -> None:
        """Turn the radar right, in radians; returns when done."""
        self._turn_radar(radians)

    def turn_radar_left_radians(self, radians: float) -> None:
        """Turn the radar left, in radians; returns when done."""
        self._turn_radar(-radians)

    def set_fire(self, power: float) -> Bullet | None:
        """Fire at the next execute, if the gun is cool."""
        return self._set_fire(power)

    set_fire_bullet = set_fire

    def set_max_velocity(self, velocity: float) -> None:
        """Cap the speed (0 to 8)."""
        if math.isnan(velocity):
            self.out.print(f"You cannot set_max_velocity to: {velocity}")
            return
        self._commands.max_velocity = min(abs(velocity), _MAX_VELOCITY)

    def set_max_turn_rate(self, degrees: float) -> None:
        """Cap the body's turn rate (0 to 10 degrees per turn)."""
        self.set_max_turn_rate_radians(math.radians(degrees))

    def set_max_turn_rate_radians(self, radians: float) -> None:
        """Cap the body's turn rate, in radians per turn."""
        if math.isnan(radians):
            self.out.print(f"You cannot set_max_turn_rate to: {radians}")
            return
        self._commands.max_turn_rate = min(abs(radians), _MAX_TURN_RATE)

    def set_stop(self, overwrite: bool = False) -> None:
        """Stop at the next execute, remembering what was left."""
        self._set_stop(overwrite)

    def set_resume(self) -> None:
        """Resume at the next execute."""
        self._set_resume()

    def wait_for(self, condition: Condition) -> None:
        """Let turns pass until ``condition`` tests true (at least one turn)."""
        self.execute_turn()
        while not self._test_condition(condition):
            self.execute_turn()

    def add_custom_event(self, condition: Condition) -> None:
        """Get an ``on_custom_event`` whenever ``condition`` tests true."""
        if condition not in self._events.custom_events:
            self._events.custom_events.append(condition)

    def remove_custom_event(self, condition: Condition) -> None:
        """Stop testing ``condition``."""
        if condition in self._events.custom_events:
            self._events.custom_events.remove(condition)

    def set_event_priority(self, event_class: str, priority: int) -> None:
        """Change the priority of an event class, by its Robocode name (e.g. 'ScannedRobotEvent')."""
        cls = EVENT_CLASSES.get(event_class)
        if cls is None or cls.CRITICAL:
            self.out.print(f"SYSTEM: cannot set the priority of {event_class!r}")
            return
        self._events.priorities[cls] = max(0, min(99, int(priority)))

    def get_event_priority(self, event_class: str) -> int:
        """The priority of an event class."""
        cls = EVENT_CLASSES[event_class]
        return self._events.priorities.get(cls, cls.DEFAULT_PRIORITY)

    def set_interruptible(self, interruptible: bool) -> None:
        """Let a new event of the running handler's priority restart it."""
        self._events.interruptible[self._events.top_priority] = bool(interruptible)

    def get_distance_remaining(self) -> float:
        """Distance left to move."""
        return self._commands.distance_remaining

    def get_turn_remaining(self) -> float:
        """Body turn left, in degrees."""
        return math.degrees(self._commands.body_turn_remaining)

    def get_gun_turn_remaining(self) -> float:
        """Gun turn left, in degrees."""
        return math.degrees(self._commands.gun_turn_remaining)

    def get_radar_turn_remaining(self) -> float:
        """Radar turn left, in degrees."""
        return math.degrees(self._commands.radar_turn_remaining)

    def get_turn_remaining_radians(self) -> float:
        """Body turn left, in radians."""
        return self._commands.body_turn_remaining

    def get_gun_turn_remaining_radians(self) -> float:
        """Gun turn left, in radians."""
        return self._commands.gun_turn_remaining

    def get_radar_turn_remaining_radians(self) -> float:
        """Radar turn left, in radians."""
        return self._commands.radar_turn_remaining

    def get_heading_radians(self) -> float:
        """Body heading in radians."""
        return self._status.heading_radians

    def get_gun_heading_radians(self) -> float:
        """Gun heading in radians."""
        return self._status.gun_heading_radians

    def get_radar_heading_radians(self) -> float:
        """Radar heading in radians."""
        return self._status.radar_heading_radians

    def get_all_events(self) -> list[Event]:
        """Events waiting in the queue."""
        return list(self._events.queue)

    def clear_all_events(self) -> None:
        """Drop every waiting event."""
        self._events.queue.clear()

    def _events_of(self, name: str) -> list[Event]:
        cls = EVENT_CLASSES[name]
        return [e for e in self._events.queue if type(e) is cls]

    def get_scanned_robot_events(self) -> list[Event]:
        """Waiting ScannedRobotEvents."""
        return self._events_of("ScannedRobotEvent")

    def get_hit_by_bullet_events(self) -> list[Event]:
        """Waiting HitByBulletEvents."""
        return self._events_of("HitByBulletEvent")

    def get_status_events(self) -> list[Event]:
        """Waiting StatusEvents (only bots with an ``on_status`` handler have them queued)."""
        return self._events_of("StatusEvent")

    def get_data_file(self, filename: str) -> Path:
        """A file in this bot's data directory (created if needed); it persists between battles.

        Writing it counts against the bot's quota, as in Robocode (see ``bots.data_files``).
        """
        return self._data_files().data_file(filename)

    def get_data_directory(self) -> Path:
        """This bot's data directory (Robocode's ``getDataDirectory()``)."""
        return self._data_files().directory

    def get_data_quota_available(self) -> int:
        """Bytes this bot may still write in its data files this battle (Robocode's ``getDataQuotaAvailable()``)."""
        return self._data_files().available

    def _data_files(self) -> DataFiles:
        """The bot's data files for this battle, their quota counted from the files there when first asked."""
        controller = self._controller()
        if controller is None:
            raise _RobotStopped
        if controller.data_files is None:
            controller.data_files = DataFiles(data_directory(self._statics, type(self).__name__),
                                              functools.partial(_print_to_robot, weakref.ref(controller)))
        return controller.data_files


def _print_to_robot(controller: weakref.ref[BotController], line: str) -> None:
    """A line on the console of the controller's current robot (held weakly: see ``BotController``)."""
    alive = controller()
    if alive is not None and alive.robot is not None:
        alive.robot.out.print(line)


class BorderSentry:
    """Robocode's ``BorderSentry``: mix it in (``class Guard(AdvancedRobot, BorderSentry)``) to make a sentry robot.

    A sentry starts in the border area (``get_sentry_border_size()`` pixels along the walls) with 500 energy and
    cannot leave it (its inner edge stops it like a wall); its bullets hurt only robots in the border area and never
    another sentry; it scores nothing, does not count as an opponent (``get_others()``) and the round ends when one
    ordinary robot is left. The other robots start inside the safe zone, see it as ``event.is_sentry_robot``.
    """


class Droid:
    """Robocode's ``Droid``: mix it in (``class Soldier(TeamRobot, Droid)``) for a robot without a radar (it
    never scans) that starts with 120 energy; it relies on its teammates' messages to find enemies."""


class RateControlRobot(AdvancedRobot):
    """Robocode's ``RateControlRobot``: velocity and turn rates applied at every ``execute()``."""

    def _attach(self, *args: object, **kwargs: object) -> None:
        super()._attach(*args, **kwargs)  # type: ignore[arg-type]
        self._velocity_rate = 0.0
        self._turn_rate = 0.0
        self._gun_rotation_rate = 0.0
        self._radar_rotation_rate = 0.0

    def set_velocity_rate(self, velocity: float) -> None:
        """Drive at this signed speed."""
        self._velocity_rate = float(velocity)

    def get_velocity_rate(self) -> float:
        """The signed speed set."""
        return self._velocity_rate

    def set_turn_rate(self, degrees: float) -> None:
        """Turn the body this many degrees every turn."""
        self._turn_rate = math.radians(degrees)

    def set_turn_rate_radians(self, radians: float) -> None:
        """Turn the body this many radians every turn."""
        self._turn_rate = float(radians)

    def get_turn_rate(self) -> float:
        """Body turn rate in degrees."""
        return math.degrees(self._turn_rate)

    def set_gun_rotation_rate(self, degrees: float) -> None:
        """Turn the gun this many degrees every turn."""
        self._gun_rotation_rate = math.radians(degrees)

    def set_gun_rotation_rate_radians(self, radians: float) -> None:
        """Turn the gun this many radians every turn."""
        self._gun_rotation_rate = float(radians)

    def get_gun_rotation_rate(self) -> float:
        """Gun turn rate in degrees."""
        return math.degrees(self._gun_rotation_rate)

    def set_radar_rotation_rate(self, degrees: float) -> None:
        """Turn the radar this many degrees every turn."""
        self._radar_rotation_rate = math.radians(degrees)

    def set_radar_rotation_rate_radians(self, radians: float) -> None:
        """Turn the radar this many radians every turn."""
        self._radar_rotation_rate = float(radians)

    def get_radar_rotation_rate(self) -> float:
        """Radar turn rate in degrees."""
        return math.degrees(self._radar_rotation_rate)

    def execute(self) -> None:
        """Apply the rates for one turn, then end the turn."""
        self.set_max_velocity(self._velocity_rate)
        if self._velocity_rate > 0:
            self.set_ahead(math.inf)
        elif self._velocity_rate < 0:
            self.set_back(math.inf)
        else:
            self.set_ahead(0)
        self.set_turn_gun_right_radians(self._gun_rotation_rate)
        self.set_turn_radar_right_radians(self._radar_rotation_rate)
        self.set_turn_right_radians(self._turn_rate)
        super().execute()


class BotController:
    """Drives one Robocode-style bot class for the engine: a fresh instance and greenlet every round.

    The bot's greenlet and robot hold their controller only weakly. greenlet cannot garbage-collect a suspended
    greenlet, so a strong reference back would keep a battle dropped mid-round alive forever (its controllers,
    robots and greenlets); this way dropping the controller frees its greenlet, which greenlet ends by raising
    ``GreenletExit`` in the bot's code. :meth:`close` ends it at once.
    """

    def __init__(self, bot_class: type[Robot], name: str | None = None, entropy: int | None = None,
                 reload: Callable[[], type[Robot]] | None = None) -> None:
        self.bot_class = bot_class
        self.reload = reload
        """Loads the bot's module afresh (its file or module executed again) for each battle after the first."""
        self.name = name or bot_class.__name__
        self.kind = bot_class.KIND
        self.is_sentry = issubclass(bot_class, BorderSentry)
        self.is_droid = issubclass(bot_class, Droid)
        self.failure: str | None = None
        self.entropy = entropy if entropy is not None else np.random.SeedSequence().entropy
        self.engine: greenlet.greenlet = greenlet.getcurrent()
        self.stopping = False
        self.bullet_count = 0
        self.robot: Robot | None = None
        self._greenlet: greenlet.greenlet | None = None
        self._round_class: type[Robot] = bot_class
        self._round_num = -1
        self._last_events: list[Event] = []
        self.output: list[str] = []
        self.handler_exceptions = 0
        """Exceptions this bot's handlers raised since the engine last took them (Robocode logs them, goes on)."""
        self.handler_errors: list[tuple[int, str, str]] = []
        """The first of them, as (turn, event class, exception text)."""
        self.painting = False
        """Painting is on for this bot (``set_painting``)."""
        self.paint_ops: tuple = ()
        """What the bot painted with its last commands (``arena.paint.PaintOp``s), while painting is on."""
        self.data_files: DataFiles | None = None
        """The bot's data directory and quota for this battle, made when it first asks for a data file."""

    def set_painting(self, enabled: bool) -> None:
        """Turn painting on or off for this bot, as Robocode's battle view does per robot."""
        self.painting = bool(enabled)
        self.paint_ops = ()
        if self.robot is not None:
            self.robot._set_painting(self.painting)

    def take_messages(self) -> list[tuple[str | None, bytes]]:
        """The team messages the bot sent since the last call, as (recipient or None, pickled message)."""
        take = getattr(self.robot, "_take_messages", None)
        return [] if take is None else take()

    def take_handler_errors(self) -> tuple[int, list[tuple[int, str, str]]]:
        """The handler exceptions since the last call: their count and the first few of them."""
        taken = self.handler_exceptions, self.handler_errors
        self.handler_exceptions = 0
        self.handler_errors = []
        return taken

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """Make this round's bot instance and run its code up to its first turn."""
        if status.round_num == 0 or self._round_num < 0:
            # fresh statics per battle, as a fresh JVM per battle in Robocode
            if self.reload is not None and self._round_num >= 0:
                self.bot_class = self.reload()
                self._round_class = self.bot_class
            elif self.reload is not None:
                self._round_class = self.bot_class  # loaded for this battle
            else:
                self._round_class = battle_class(self.bot_class)
            self.data_files = None
        self._round_num = status.round_num
        if self._greenlet is not None:  # a round left running (its battle was dropped): end it first
            self.close()
        self.failure = None
        self.stopping = False
        self.bullet_count = 0
        self.paint_ops = ()
        self.engine = greenlet.getcurrent()
        robot = self._round_class.__new__(self._round_class)
        robot._attach(self, statics, commands, status)
        self.robot = robot
        self._greenlet = greenlet.greenlet(_run_bot, parent=self.engine)
        self._greenlet.switch(weakref.ref(self), robot, status)

    def close(self) -> None:
        """End the bot's code now (``GreenletExit`` in it), without delivering events: its battle is dropped."""
        g = self._greenlet
        self._greenlet = None
        self.stopping = True
        if g is not None and not g.dead:
            self.engine = g.parent = greenlet.getcurrent()
            g.kill()

    def _deliver_last_events(self, robot: Robot) -> None:
        """After the bot's code has unwound, dispatch what is left (DeathEvent, WinEvent...), as Robocode does."""
        manager = robot._events
        manager.queue.extend(self._last_events)
        self._last_events = []
        manager.top_priority = _NO_PRIORITY
        manager.interruptible.clear()
        manager.custom_events.clear()
        while manager.queue:
            try:
                manager.process_events(robot._status.time)
            except (_RobotStopped, _EventInterrupted):
                continue  # a blocking call in a last handler ends that handler

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Resume the bot with the new turn's status and events; it runs until its next turn ends."""
        g = self._greenlet
        if g is None:  # not started, or its code has ended (``_run_bot`` drops it): no need to ask g.dead
            return
        engine = _getcurrent()
        if engine is not self.engine:  # the engine runs in another greenlet than last turn: the bot returns there
            if g.dead:  # a greenlet of a thread that has ended
                return
            self.engine = g.parent = engine
        g.switch(status, events)

    def round_over(self, events: Sequence[Event]) -> None:
        """Stop the bot's code, then deliver the last events (DeathEvent, WinEvent, RoundEndedEvent ...)."""
        g = self._greenlet
        self.stopping = True
        self._greenlet = None
        if g is None or g.dead:
            return
        self._last_events = list(events)
        self.engine = g.parent = greenlet.getcurrent()
        if g:
            g.throw(_RobotStopped)
        else:
            g.kill()  # never started: nothing to deliver


_IMMUTABLE = (int, float, complex, str, bytes, bool, type(None), frozenset, range)


def battle_class(bot_class: type[Robot]) -> type[Robot]:
    """A class of ``bot_class``'s own for one battle: a subclass holding deep copies of its mutable class attributes.

    Those of its own base classes too, not those of ``Robot`` and the API's classes. ``self.hits[0] += 1`` and
    ``type(self).count += 1`` then last one battle; a write by the class's name reaches the class itself, which
    only a module loaded afresh per battle (a bot given by spec) makes per battle.
    """
    namespace: dict[str, object] = {"__module__": bot_class.__module__, "__qualname__": bot_class.__qualname__,
                                    "__doc__": bot_class.__doc__}
    seen: set[str] = set()
    for cls in bot_class.__mro__:
        if cls is object or cls.__module__ == __name__:
            continue
        for name, value in vars(cls).items():
            if name in seen or name.startswith("__"):
                continue
            seen.add(name)
            if isinstance(value, _IMMUTABLE) or hasattr(value, "__get__") or isinstance(value, type):
                continue  # immutable, or a method, property or nested class
            try:
                namespace[name] = copy.deepcopy(value)
            except Exception:  # noqa: BLE001 - what cannot be copied (a lock, a module) stays shared
                continue
    return type(bot_class.__name__, (bot_class,), namespace)


def _run_bot(link: weakref.ref[BotController], robot: Robot, status: RobotStatus) -> None:
    """A bot's greenlet: its whole life in one round. Any exception in its code is a fault of that bot.

    ``sys.exit()`` and ``KeyboardInterrupt`` included, unless the interrupt is the user's Ctrl-C
    (:mod:`arena.interrupts`). The engine's control flow passes: ``BotTimeout`` up to the engine, ``GreenletExit``
    when greenlet ends a dropped bot.
    """
    try:
        robot.__init__()
        robot._events.new_turn(status)
        robot._main()
        while True:
            robot.execute_turn()
    except _RobotStopped:
        controller = link()
        if controller is not None:
            controller._deliver_last_events(robot)
    except (BotTimeout, greenlet.GreenletExit):
        raise
    except _EventInterrupted:
        pass
    except BaseException as exc:  # noqa: BLE001 - a bot's sys.exit() or KeyboardInterrupt is its own fault
        if isinstance(exc, KeyboardInterrupt) and user_interrupted():
            raise
        controller = link()
        if controller is not None:
            controller.failure = traceback.format_exc(limit=-_TRACEBACK_FRAMES)
    finally:
        controller = link()
        if controller is not None and controller._greenlet is _getcurrent():
            controller._greenlet = None  # this code has ended: the controller has nothing left to resume
        if controller is not None and robot.out.lines:
            controller.output.extend(f"[{controller.name}] {line}" for line in robot.out.lines)
