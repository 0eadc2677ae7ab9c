"""Robocode's events as frozen dataclasses, plus the bullet and status objects they carry.

Angles are stored in radians (``bearing_radians``) with degree properties (``bearing``), as Robocode's
``getBearing()`` and ``getBearingRadians()``. Every event has the ``time`` (turn) it was sent and a default
``priority``; a robot can change the priority of its own events with ``set_event_priority``.
"""

from __future__ import annotations

import math
import pickle
from dataclasses import dataclass, field
from typing import Any, ClassVar, NamedTuple


class Bullet:
    """A bullet as a robot sees it; the engine keeps the objects a robot holds up to date."""

    __slots__ = ("heading_radians", "x", "y", "power", "name", "victim", "is_active", "bullet_id")

    def __init__(self, heading_radians: float, x: float, y: float, power: float, name: str,
                 victim: str | None = None, is_active: bool = True, bullet_id: int = 0) -> None:
        self.heading_radians = heading_radians
        self.x = x
        self.y = y
        self.power = power
        self.name = name
        self.victim = victim
        self.is_active = is_active
        self.bullet_id = bullet_id

    @property
    def heading(self) -> float:
        """Heading in degrees."""
        return math.degrees(self.heading_radians)

    @property
    def velocity(self) -> float:
        """Speed of the bullet, 20 - 3p."""
        return 20 - 3 * self.power

    def __repr__(self) -> str:
        return (f"Bullet(owner={self.name!r}, x={self.x:.1f}, y={self.y:.1f}, heading={self.heading:.1f}, "
                f"power={self.power:.2f}, active={self.is_active})")


class RobotStatus(NamedTuple):
    """A robot's own state at the end of a turn (Robocode's ``RobotStatus``); immutable.

    A named tuple rather than a dataclass: the engine makes one per robot per turn, and a tuple is built five
    times faster than a frozen dataclass.
    """

    energy: float
    x: float
    y: float
    heading_radians: float
    gun_heading_radians: float
    radar_heading_radians: float
    velocity: float
    turn_remaining_radians: float
    gun_turn_remaining_radians: float
    radar_turn_remaining_radians: float
    distance_remaining: float
    gun_heat: float
    others: int
    num_sentries: int
    round_num: int
    num_rounds: int
    time: int


@dataclass(frozen=True, slots=True, kw_only=True)
class Event:
    """Base of all events: the turn it was sent at."""

    time: int = 0
    DEFAULT_PRIORITY: ClassVar[int] = 0
    HANDLER: ClassVar[str] = ""
    CRITICAL: ClassVar[bool] = False

    @property
    def priority(self) -> int:
        """Default priority of this kind of event."""
        return self.DEFAULT_PRIORITY


def _degrees(radians_field: str) -> property:
    # Robocode's events convert with ``angle * 180.0 / Math.PI``; the same order of operations keeps every bit
    return property(lambda self: getattr(self, radians_field) * 180.0 / math.pi, doc="The angle in degrees.")


@dataclass(frozen=True, slots=True, kw_only=True)
class ScannedRobotEvent(Event):
    """The radar saw another robot."""

    name: str
    energy: float
    bearing_radians: float
    distance: float
    heading_radians: float
    velocity: float
    is_sentry_robot: bool = False
    DEFAULT_PRIORITY: ClassVar[int] = 10
    HANDLER: ClassVar[str] = "on_scanned_robot"
    bearing = _degrees("bearing_radians")
    heading = _degrees("heading_radians")


@dataclass(frozen=True, slots=True, kw_only=True)
class HitByBulletEvent(Event):
    """This robot was hit by a bullet; the bearing is where it came from."""

    bearing_radians: float
    bullet: Bullet = field(compare=False)
    DEFAULT_PRIORITY: ClassVar[int] = 20
    HANDLER: ClassVar[str] = "on_hit_by_bullet"
    bearing = _degrees("bearing_radians")

    @property
    def name(self) -> str:
        """Name of the robot that fired the bullet."""
        return self.bullet.name

    @property
    def heading_radians(self) -> float:
        """Heading of the bullet in radians."""
        return self.bullet.heading_radians

    @property
    def heading(self) -> float:
        """Heading of the bullet in degrees."""
        return self.bullet.heading

    @property
    def power(self) -> float:
        """Power of the bullet."""
        return self.bullet.power

    @property
    def velocity(self) -> float:
        """Speed of the bullet."""
        return self.bullet.velocity


@dataclass(frozen=True, slots=True, kw_only=True)
class HitRobotEvent(Event):
    """This robot collided with another one."""

    name: str
    bearing_radians: float
    energy: float
    is_my_fault: bool
    DEFAULT_PRIORITY: ClassVar[int] = 40
    HANDLER: ClassVar[str] = "on_hit_robot"
    bearing = _degrees("bearing_radians")


@dataclass(frozen=True, slots=True, kw_only=True)
class HitWallEvent(Event):
    """This robot drove into a wall; the bearing is the wall's, relative to the body."""

    bearing_radians: float
    DEFAULT_PRIORITY: ClassVar[int] = 30
    HANDLER: ClassVar[str] = "on_hit_wall"
    bearing = _degrees("bearing_radians")


@dataclass(frozen=True, slots=True, kw_only=True)
class BulletHitEvent(Event):
    """One of this robot's bullets hit another robot."""

    name: str
    energy: float
    bullet: Bullet = field(compare=False)
    DEFAULT_PRIORITY: ClassVar[int] = 50
    HANDLER: ClassVar[str] = "on_bullet_hit"


@dataclass(frozen=True, slots=True, kw_only=True)
class BulletHitBulletEvent(Event):
    """One of this robot's bullets hit another bullet."""

    bullet: Bullet = field(compare=False)
    hit_bullet: Bullet = field(compare=False)
    DEFAULT_PRIORITY: ClassVar[int] = 55
    HANDLER: ClassVar[str] = "on_bullet_hit_bullet"


@dataclass(frozen=True, slots=True, kw_only=True)
class BulletMissedEvent(Event):
    """One of this robot's bullets hit a wall."""

    bullet: Bullet = field(compare=False)
    DEFAULT_PRIORITY: ClassVar[int] = 60
    HANDLER: ClassVar[str] = "on_bullet_missed"


@dataclass(frozen=True, slots=True, kw_only=True)
class RobotDeathEvent(Event):
    """Another robot died."""

    name: str
    DEFAULT_PRIORITY: ClassVar[int] = 70
    HANDLER: ClassVar[str] = "on_robot_death"


@dataclass(frozen=True, slots=True, kw_only=True)
class CustomEvent(Event):
    """A condition added with ``add_custom_event`` tested true."""

    condition: Any = field(compare=False)
    DEFAULT_PRIORITY: ClassVar[int] = 80
    HANDLER: ClassVar[str] = "on_custom_event"

    @property
    def priority(self) -> int:
        """The condition's own priority."""
        return getattr(self.condition, "priority", 80)


@dataclass(frozen=True, slots=True, kw_only=True)
class StatusEvent(Event):
    """Sent every turn with the robot's status."""

    status: RobotStatus
    DEFAULT_PRIORITY: ClassVar[int] = 99
    HANDLER: ClassVar[str] = "on_status"


@dataclass(frozen=True, slots=True, kw_only=True)
class SkippedTurnEvent(Event):
    """The robot took too long and missed a turn."""

    skipped_turn: int
    DEFAULT_PRIORITY: ClassVar[int] = 100
    HANDLER: ClassVar[str] = "on_skipped_turn"
    CRITICAL: ClassVar[bool] = True


@dataclass(frozen=True, slots=True, kw_only=True)
class WinEvent(Event):
    """This robot is the last one standing."""

    DEFAULT_PRIORITY: ClassVar[int] = 100
    HANDLER: ClassVar[str] = "on_win"
    CRITICAL: ClassVar[bool] = True


@dataclass(frozen=True, slots=True, kw_only=True)
class DeathEvent(Event):
    """This robot died."""

    DEFAULT_PRIORITY: ClassVar[int] = -1
    HANDLER: ClassVar[str] = "on_death"
    CRITICAL: ClassVar[bool] = True


@dataclass(frozen=True, slots=True, kw_only=True)
class RoundEndedEvent(Event):
    """The round is over."""

    round: int
    turns: int
    total_turns: int
    DEFAULT_PRIORITY: ClassVar[int] = 110
    HANDLER: ClassVar[str] = "on_round_ended"
    CRITICAL: ClassVar[bool] = True


@dataclass(frozen=True, slots=True, kw_only=True)
class BattleEndedEvent(Event):
    """The battle is over."""

    is_aborted: bool = False
    DEFAULT_PRIORITY: ClassVar[int] = 100
    HANDLER: ClassVar[str] = "on_battle_ended"
    CRITICAL: ClassVar[bool] = True


@dataclass(frozen=True, slots=True, kw_only=True)
class MessageEvent(Event):
    """A teammate's message (``TeamRobot.send_message``/``broadcast_message``), delivered the turn after it was
    sent, as a serialized copy: ``message`` is the receiver's own copy (each read unpickles a fresh one)."""

    sender: str
    data: bytes = field(repr=False)
    """The message as the sender pickled it."""
    DEFAULT_PRIORITY: ClassVar[int] = 75
    HANDLER: ClassVar[str] = "on_message_received"

    @property
    def message(self) -> Any:
        """The object the teammate sent (a copy of it)."""
        return pickle.loads(self.data)


@dataclass(frozen=True, slots=True, kw_only=True)
class PaintEvent(Event):
    """Painting is on for this robot: ``on_paint(g)`` is called with its graphics, once per turn."""

    DEFAULT_PRIORITY: ClassVar[int] = 5
    HANDLER: ClassVar[str] = "on_paint"


@dataclass(frozen=True, slots=True, kw_only=True)
class KeyEvent(Event):
    """A key in the battle window (Robocode's interactive events; a robot gets them while a window is watched).

    ``key`` is the character typed ('a', ' ') or the key's name ('up', 'left shift'); ``key_code`` pygame's code;
    ``modifiers`` the names of the modifier keys held ('shift', 'ctrl', 'alt', 'meta').
    """

    key: str
    key_code: int = 0
    modifiers: tuple[str, ...] = ()
    DEFAULT_PRIORITY: ClassVar[int] = 98


@dataclass(frozen=True, slots=True, kw_only=True)
class KeyPressedEvent(KeyEvent):
    """A key went down."""

    HANDLER: ClassVar[str] = "on_key_pressed"


@dataclass(frozen=True, slots=True, kw_only=True)
class KeyReleasedEvent(KeyEvent):
    """A key went up."""

    HANDLER: ClassVar[str] = "on_key_released"


@dataclass(frozen=True, slots=True, kw_only=True)
class KeyTypedEvent(KeyEvent):
    """A character was typed (after its key went down)."""

    HANDLER: ClassVar[str] = "on_key_typed"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseEvent(Event):
    """The mouse in the battle window, at (x, y) in battlefield coordinates (y up), as Robocode mirrors them.

    ``button`` is 1 (left), 2 (middle), 3 (right) or 0 (none); ``click_count`` counts quick repeated clicks.
    """

    x: float
    y: float
    button: int = 0
    click_count: int = 0
    modifiers: tuple[str, ...] = ()
    DEFAULT_PRIORITY: ClassVar[int] = 98


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseMovedEvent(MouseEvent):
    """The mouse moved with no button down."""

    HANDLER: ClassVar[str] = "on_mouse_moved"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseDraggedEvent(MouseEvent):
    """The mouse moved with a button down."""

    HANDLER: ClassVar[str] = "on_mouse_dragged"


@dataclass(frozen=True, slots=True, kw_only=True)
class MousePressedEvent(MouseEvent):
    """A mouse button went down."""

    HANDLER: ClassVar[str] = "on_mouse_pressed"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseReleasedEvent(MouseEvent):
    """A mouse button went up."""

    HANDLER: ClassVar[str] = "on_mouse_released"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseClickedEvent(MouseEvent):
    """A mouse button went down and up without the mouse moving."""

    HANDLER: ClassVar[str] = "on_mouse_clicked"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseEnteredEvent(MouseEvent):
    """The mouse came into the battlefield."""

    HANDLER: ClassVar[str] = "on_mouse_entered"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseExitedEvent(MouseEvent):
    """The mouse left the battlefield."""

    HANDLER: ClassVar[str] = "on_mouse_exited"


@dataclass(frozen=True, slots=True, kw_only=True)
class MouseWheelMovedEvent(MouseEvent):
    """The mouse wheel turned: ``wheel_rotation`` notches, negative away from the user (up), as Java's."""

    wheel_rotation: int = 0
    HANDLER: ClassVar[str] = "on_mouse_wheel_moved"


INTERACTIVE_EVENT_CLASSES: tuple[type[Event], ...] = (
    KeyPressedEvent, KeyReleasedEvent, KeyTypedEvent, MouseMovedEvent, MouseDraggedEvent, MousePressedEvent,
    MouseReleasedEvent, MouseClickedEvent, MouseEnteredEvent, MouseExitedEvent, MouseWheelMovedEvent)
"""The keyboard and mouse events a watched battle sends to its robots."""


EVENT_CLASSES: dict[str, type[Event]] = {
    cls.__name__: cls
    for cls in (ScannedRobotEvent, HitByBulletEvent, HitRobotEvent, HitWallEvent, BulletHitEvent,
                BulletHitBulletEvent, BulletMissedEvent, RobotDeathEvent, CustomEvent, StatusEvent,
                SkippedTurnEvent, WinEvent, DeathEvent, RoundEndedEvent, BattleEndedEvent, PaintEvent, MessageEvent,
                *INTERACTIVE_EVENT_CLASSES)
}
"""Event classes by Robocode name, for ``set_event_priority``."""
