"""What the engine talks to: one controller per robot, and the command set it fills in.

A controller is anything with the methods of :class:`Controller`. The Robocode-style bots in ``bots/`` are
controllers that run bot code in a greenlet; an RL environment is a controller that copies its agent's action
into the commands. The engine never imports ``bots``.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from arena import rules
from arena.events import Event, RobotStatus

Color = tuple[int, int, int]
_MAX_TURN_RATE = rules.MAX_TURN_RATE
_MAX_VELOCITY = rules.MAX_VELOCITY


class RobotHung(Exception):  # noqa: N818 - named for what happened, like BotTimeout
    """Raised by a controller whose robot runs elsewhere (a sandbox) when it stopped it for running too long.

    The battle disables the robot and records a ``hang`` fault with this message.
    """


class RobotKind(enum.Enum):
    """Robocode's robot classes, as far as the rules treat them differently."""

    ROBOT = "Robot"
    """Blocking calls only; fire assist; no wall damage."""
    ADVANCED = "AdvancedRobot"
    """Setters and execute(); wall damage; no fire assist."""
    JUNIOR = "JuniorRobot"
    """Robocode's simplified robot: blocking calls on whole numbers, fields instead of getters; no wall damage."""

    @property
    def takes_wall_damage(self) -> bool:
        """Whether a wall hit costs this kind of robot energy."""
        return self is RobotKind.ADVANCED


@dataclass(slots=True)
class Colors:
    """A robot's colours; ``None`` means Robocode's default."""

    body: Color | None = None
    gun: Color | None = None
    radar: Color | None = None
    bullet: Color | None = None
    scan: Color | None = None


class Commands:
    """A robot's command set (Robocode's ``ExecCommands``): what it wants done from the next turn on.

    The remaining amounts are shared with the engine, which counts them down as it moves the robot, exactly as
    Robocode hands the updated command set back to the robot after each turn. (A plain class with slots rather than
    a dataclass: the compiled build makes it an extension type with C fields, ``arena/controller.pxd``.)
    """

    __slots__ = ("distance_remaining", "body_turn_remaining", "gun_turn_remaining", "radar_turn_remaining",
                 "max_velocity", "max_turn_rate", "adjust_gun_for_body_turn", "adjust_radar_for_body_turn",
                 "adjust_radar_for_gun_turn", "adjust_radar_for_body_turn_set", "fire_power", "fire_assist_angle",
                 "fire_bullet", "scan", "colors")

    def __init__(self, distance_remaining: float = 0.0, body_turn_remaining: float = 0.0,
                 gun_turn_remaining: float = 0.0, radar_turn_remaining: float = 0.0,
                 max_velocity: float = rules.MAX_VELOCITY, max_turn_rate: float = rules.MAX_TURN_RATE,
                 adjust_gun_for_body_turn: bool = False, adjust_radar_for_body_turn: bool = False,
                 adjust_radar_for_gun_turn: bool = False, adjust_radar_for_body_turn_set: bool = False,
                 fire_power: float | None = None, fire_assist_angle: float | None = None,
                 fire_bullet: object = None, scan: bool = False, colors: Colors | None = None) -> None:
        self.distance_remaining = distance_remaining
        self.body_turn_remaining = body_turn_remaining
        self.gun_turn_remaining = gun_turn_remaining
        self.radar_turn_remaining = radar_turn_remaining
        self.max_velocity = max_velocity
        self.max_turn_rate = max_turn_rate
        self.adjust_gun_for_body_turn = adjust_gun_for_body_turn
        self.adjust_radar_for_body_turn = adjust_radar_for_body_turn
        self.adjust_radar_for_gun_turn = adjust_radar_for_gun_turn
        self.adjust_radar_for_body_turn_set = adjust_radar_for_body_turn_set
        self.fire_power = fire_power
        """Power of the one bullet to fire next turn, or ``None``."""
        self.fire_assist_angle = fire_assist_angle
        """Absolute heading a ``Robot``'s fire-assisted bullet takes, or ``None``."""
        self.fire_bullet = fire_bullet
        """The bot-side ``Bullet`` object the engine keeps updated for the next shot."""
        self.scan = scan
        self.colors = Colors() if colors is None else colors

    def __repr__(self) -> str:
        fields = ", ".join(f"{name}={getattr(self, name)!r}" for name in Commands.__slots__)
        return f"Commands({fields})"

    def validate(self) -> None:
        """Clamp or ignore out-of-range or NaN values as Robocode's ``validateCommands`` does."""
        rate = self.max_turn_rate
        if not 0.0 <= rate <= _MAX_TURN_RATE:
            self.max_turn_rate = _MAX_TURN_RATE if rate != rate else min(abs(rate), _MAX_TURN_RATE)
        velocity = self.max_velocity
        if not 0.0 <= velocity <= _MAX_VELOCITY:
            self.max_velocity = _MAX_VELOCITY if velocity != velocity else min(abs(velocity),
                                                                                      _MAX_VELOCITY)
        if self.distance_remaining != self.distance_remaining:
            self.distance_remaining = 0.0
        if self.body_turn_remaining != self.body_turn_remaining:
            self.body_turn_remaining = 0.0
        if self.gun_turn_remaining != self.gun_turn_remaining:
            self.gun_turn_remaining = 0.0
        if self.radar_turn_remaining != self.radar_turn_remaining:
            self.radar_turn_remaining = 0.0
        if self.fire_power is not None and self.fire_power != self.fire_power:
            self.fire_power = None


@dataclass(frozen=True, slots=True)
class RobotStatics:
    """What a robot knows about itself and the battle that does not change during a round."""

    name: str
    index: int
    battle_field_width: float
    battle_field_height: float
    gun_cooling_rate: float
    num_rounds: int
    inactivity_time: int
    robot_count: int
    data_dir: Path | None = None
    sentry_border_size: int = 100
    """Width of the border area where sentry robots stay (Robocode's ``sentryBorderSize``)."""
    team_name: str | None = None
    """The robot's team ('MyFirstTeam (1)'), or None."""
    teammates: tuple[str, ...] | None = None
    """Its teammates' names as Robocode 1.9.3.9 lists them (``getTeammates()``: each class's copies numbered in
    battle order, which can differ from the robots' own names; see ``arena.battle._robocode_teammate_names``), or
    None for a robot in no team."""


class Controller(Protocol):
    """The engine's side of a robot: it is asked for commands once per turn.

    A controller that runs code between turns (a bot's greenlet) also has ``close()``, which ends that code at
    once; :meth:`arena.Battle.close` calls it for a battle dropped before its end.

    The engine times every call: the turn time limit (``BattleSettings.turn_time_limit``) counts the CPU time the
    battle's thread spent in the call, and the hang watchdog (``arena.watchdog``) its CPU time with a wall-clock
    backstop. A controller that runs its robot elsewhere (a sandbox process) may have an attribute
    ``turn_cpu_time``: when it is not None after a call, it is the CPU seconds the robot used in that call, and the
    turn time limit counts it instead of the engine's own measurement.
    """

    name: str
    kind: RobotKind
    failure: str | None

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """A new round starts; the controller runs the robot's code up to its first turn's commands."""

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Deliver the turn's status and events; run the robot's code until its commands for the next turn.

        Bot code that raises must not escape: the controller sets ``failure`` (a traceback text) instead.
        """

    def round_over(self, events: Sequence[Event]) -> None:
        """The round is over (or the robot is halted): deliver final events and stop running robot code."""

    # Optional: a controller whose bot runs elsewhere (``bots.sandbox``) may also have ``begin_think(status,
    # events)`` and ``end_think()``, which the engine calls instead of ``think`` so that such bots think at the
    # same time; and ``close()``, which the engine calls when the battle finishes.
