"""A battle: rounds of classic Robocode turns, in the engine's own order (spec section 2).

Each turn is one explicit pipeline: load commands and fire, move bullets, move robots, scan, handle deaths,
check the round's end, publish each robot's status and wake the robots. All randomness (placement, the
per-turn processing orders) comes from one ``numpy.random.Generator`` made from the battle's seed.
"""

from __future__ import annotations

import dataclasses
import math
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from math import hypot  # Python's own algorithm, not C's (they can differ in the last bit)
from pathlib import Path

import numpy as np

from arena import geometry, rules
from arena.controller import Commands, Controller, RobotHung, RobotKind, RobotStatics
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
from arena.geometry import ArenaSpace
from arena.interrupts import user_interrupted, watching_for_interrupts
from arena.scoring import (
    RobotResult,
    RobotStatistics,
    rank_results,
    results_table,
    skipped_turns_line,
    team_statistics,
)
from arena.snapshot import BulletSnapshot, RobotSnapshot, TurnSnapshot
from arena.watchdog import BotTimeout, Watchdog

InitialPosition = tuple[float | None, float | None, float | None]
"""A robot's fixed start: x, y and heading in degrees; ``None`` for a random value (Robocode's ``?``)."""

_HALF = rules.ROBOT_HALF_SIZE
_PI = math.pi
_TWO_PI = 2 * math.pi
_HALF_PI = math.pi / 2
# the constants the turn pipeline reads every turn, as module globals (typed C constants in the compiled build)
_NEAR_DELTA = rules.NEAR_DELTA
_GUN_TURN_RATE = rules.GUN_TURN_RATE
_RADAR_TURN_RATE = rules.RADAR_TURN_RATE
_RADAR_SCAN_RADIUS = rules.RADAR_SCAN_RADIUS
_BULLET_RADIUS = rules.BULLET_RADIUS
_INACTIVITY_ZAP = rules.INACTIVITY_ZAP
_BULLET_EXPLOSION_TURNS = rules.BULLET_EXPLOSION_TURNS
_MAX_EVENT_QUEUE = rules.MAX_EVENT_QUEUE
_PICKLE = "pickle"
"""The team message format of a controller without ``message_format`` (a Python robot's pickles)."""
_new_tuple = tuple.__new__
_new_object = object.__new__
_SCANNED_FIELDS = tuple(getattr(ScannedRobotEvent, f.name).__set__ for f in fields(ScannedRobotEvent))
"""The slot setters of ScannedRobotEvent's fields, in order: :func:`_scanned_event` fills them directly."""
_COMPILED = not __file__.endswith(".py")


def _slot_offsets(cls: type) -> tuple | None:
    """The compiled build: where the slots of ``cls``'s dataclass fields lie in its objects, in field order; None
    where one is not a plain ``__slots__`` slot (then the setters fill them)."""
    if not _COMPILED:
        return None
    offsets = tuple(slot_offset(getattr(cls, f.name)) for f in fields(cls))  # noqa: F821 - arena/_fastnew.pxd
    return None if -1 in offsets else offsets


_SCANNED_OFFSETS = _slot_offsets(ScannedRobotEvent)


def _named(cls: type, values: tuple) -> tuple:
    """``tuple.__new__(cls, values)``: the named tuple ``cls`` without its Python-level ``__new__`` (half the cost);
    the compiled build allocates and fills it in C, without the call."""
    if _COMPILED:
        return filled_tuple(cls, values)  # noqa: F821 - arena/_fastnew.pxd
    return _new_tuple(cls, values)


def _scanned_event(values: tuple) -> ScannedRobotEvent:
    """A ScannedRobotEvent of every field's value in order, made without the frozen dataclass's keyword
    ``__init__`` (a fifth of its cost, for the event every locked radar sends every turn); equal to one made by it.
    The compiled build writes the values into the new event's slots, without a call per field."""
    if _SCANNED_OFFSETS is not None:
        return filled_slots(ScannedRobotEvent, _SCANNED_OFFSETS, values)  # noqa: F821 - arena/_fastnew.pxd
    event = _new_object(ScannedRobotEvent)
    setters = _SCANNED_FIELDS
    for i in range(len(setters)):
        setters[i](event, values[i])
    return event
_TRACEBACK_FRAMES = 30
"""Innermost frames kept of a bot's traceback (a runaway recursion has millions)."""


@dataclass(frozen=True, slots=True)
class BattleSettings:
    """The rules of one battle (Robocode's ``.battle`` file)."""

    width: int = 800
    """Battlefield width in pixels (400 to 5000)."""
    height: int = 600
    """Battlefield height in pixels (400 to 5000)."""
    num_rounds: int = 10
    """Rounds in the battle."""
    gun_cooling_rate: float = rules.DEFAULT_GUN_COOLING_RATE
    """Gun heat lost per turn."""
    inactivity_time: int = rules.DEFAULT_INACTIVITY_TIME
    """Turns without 10 energy lost before every robot is zapped 0.1 per turn."""
    hide_enemy_names: bool = False
    """Robots see anonymous names for their enemies."""
    turn_time_limit: float | None = 0.1
    """Seconds of CPU time a robot may think per turn before it skips turns (10x on a round's first turn); None: no
    limit.

    CPU time of the thread that runs the bot (or what its controller reports as ``turn_cpu_time``), not wall time:
    load on the machine or a stopped process cannot make a seeded battle differ. Generous by default (sample bots
    need ~0.02 ms); Robocode's own limit is measured per machine (about 6.5 ms here)."""
    hang_timeout: float = 1.0
    """Seconds of CPU time of bot code in one turn after which the bot is stopped and disabled (a fault 'hang')."""
    hang_wall_timeout: float | None = None
    """The hang watchdog's wall-clock backstop, for a bot that sleeps or blocks (uses no CPU): seconds of wall time
    in one turn after which it is stopped too; None: 10 x ``hang_timeout``. Also the CPU time after which a bot stuck
    in C code (which no in-process watchdog can interrupt) ends the process (see ``arena.watchdog``)."""
    max_turns_per_round: int | None = None
    """A safety cap on a round's length; Robocode has none (the inactivity rule ends every round)."""
    sentry_border_size: int = rules.DEFAULT_SENTRY_BORDER_SIZE
    """Width of the border area of sentry robots (``BorderSentry``): they start and stay in it, and their bullets
    hurt only robots in it (Robocode's ``sentryBorderSize``)."""
    victory_lap_turns: int = rules.TURNS_AFTER_ROUND_END
    """Turns a round goes on after its end condition is met (Robocode: 150); 0 ends it at once, which saves
    training runs most of the time they would spend after a decided round."""

    def __post_init__(self) -> None:
        for side, value in (("width", self.width), ("height", self.height)):
            if not rules.MIN_BATTLEFIELD_SIZE <= value <= rules.MAX_BATTLEFIELD_SIZE:
                raise ValueError(f"battlefield {side} must be between {rules.MIN_BATTLEFIELD_SIZE} and "
                                 f"{rules.MAX_BATTLEFIELD_SIZE} pixels, not {value}")
        if self.num_rounds < 1:
            raise ValueError(f"a battle needs at least one round, not {self.num_rounds}")
        if not self.gun_cooling_rate > 0 or math.isinf(self.gun_cooling_rate):
            raise ValueError(f"the gun cooling rate must be a positive number, not {self.gun_cooling_rate}")
        if self.inactivity_time < 0:
            raise ValueError(f"the inactivity time cannot be negative, not {self.inactivity_time}")
        if not 0 <= self.victory_lap_turns <= rules.TURNS_AFTER_ROUND_END:
            raise ValueError(f"the victory lap must be 0 to {rules.TURNS_AFTER_ROUND_END} turns, "
                             f"not {self.victory_lap_turns}")
        if self.turn_time_limit is not None and not (self.turn_time_limit > 0 and math.isfinite(self.turn_time_limit)):
            raise ValueError(f"the turn time limit must be a positive number of seconds, not {self.turn_time_limit}")
        if not (self.hang_timeout > 0 and math.isfinite(self.hang_timeout)):
            raise ValueError(f"the hang timeout must be a positive number of seconds, not {self.hang_timeout}")
        if self.hang_wall_timeout is not None and not (self.hang_wall_timeout > 0
                                                       and math.isfinite(self.hang_wall_timeout)):
            raise ValueError(f"the hang watchdog's wall-clock backstop must be a positive number of seconds, not "
                             f"{self.hang_wall_timeout}")
        if not 0 < self.sentry_border_size <= min(self.width, self.height) // 2:
            raise ValueError(f"the sentry border must be 1 to {min(self.width, self.height) // 2} pixels wide, not "
                             f"{self.sentry_border_size}")
        if self.max_turns_per_round is not None and self.max_turns_per_round < 1:
            raise ValueError(f"a round needs at least one turn, not max_turns_per_round={self.max_turns_per_round}")

    @property
    def hang_backstop(self) -> float:
        """Seconds of wall time after which a bot's turn is stopped even if it used little CPU."""
        return 10 * self.hang_timeout if self.hang_wall_timeout is None else self.hang_wall_timeout


@dataclass(frozen=True, slots=True)
class BotFault:
    """Something a bot did wrong: it raised, hung, or skipped too many turns."""

    round: int
    time: int
    name: str
    reason: str
    """'exception', 'hang' or 'skipped-turns'."""
    detail: str


@dataclass(frozen=True, slots=True)
class HandlerError:
    """An exception a bot's event handler raised: Robocode logs it to the bot's console and the bot goes on."""

    round: int
    time: int
    name: str
    event: str
    """The event class whose handler raised (e.g. 'ScannedRobotEvent')."""
    exception: str
    """The exception's one-line text ('ValueError: ...')."""


MAX_KEPT_HANDLER_ERRORS = 100
"""Handler exceptions a battle keeps in full per bot; ``handler_exceptions`` counts all of them."""


@dataclass(frozen=True, slots=True)
class RoundResult:
    """How one round ended."""

    round: int
    turns: int
    winner: str | None
    """The last survivor (in a team battle, the last team standing), or None if the last robots died together."""
    scores: dict[str, float]
    """Each robot's score in this round."""


@dataclass(slots=True)
class BattleResults:
    """Everything a finished battle reports."""

    settings: BattleSettings
    seed: int | None
    robots: list[RobotResult]
    rounds: list[RoundResult] = field(default_factory=list)
    faults: list[BotFault] = field(default_factory=list)
    errors: list[HandlerError] = field(default_factory=list)
    """The first ``MAX_KEPT_HANDLER_ERRORS`` handler exceptions of each bot."""
    handler_exceptions: dict[str, int] = field(default_factory=dict)
    """Each bot's count of handler exceptions (bots that raised none are left out)."""
    teams: dict[str, list[str]] = field(default_factory=dict)
    """In a team battle, each team's members by name (its leader first); ``robots`` then has one row per team
    (its members' scores summed, as Robocode's results do) and per robot in no team."""
    members: list[RobotResult] = field(default_factory=list)
    """In a team battle, one row per robot, ranked among all robots (the rows Robocode's results do not show)."""

    @property
    def total_turns(self) -> int:
        """Turns played over all rounds."""
        return sum(r.turns for r in self.rounds)

    def table(self) -> str:
        """Robocode's results-file text."""
        return results_table(self.robots, self.settings.num_rounds)

    def skipped_turns_line(self) -> str | None:
        """The robots that skipped turns, and how many, as a line to print under the table (None: none did)."""
        return skipped_turns_line(self.robots)

    def to_dict(self) -> dict:
        """Machine-readable results: per robot the score components and placings, per round the winner."""
        return {
            "num_rounds": self.settings.num_rounds,
            "seed": self.seed,
            "total_turns": self.total_turns,
            "robots": [r.to_dict() | {"handler_exceptions": self.handler_exceptions.get(r.name, 0)}
                       for r in self.robots],
            "rounds": [{"round": r.round, "winner": r.winner, "turns": r.turns, "scores": r.scores}
                       for r in self.rounds],
            "faults": [{"round": f.round, "time": f.time, "name": f.name, "reason": f.reason,
                        "detail": f.detail} for f in self.faults],
            "errors": [{"round": e.round, "time": e.time, "name": e.name, "event": e.event,
                        "exception": e.exception} for e in self.errors],
        } | ({"teams": self.teams, "members": [r.to_dict() for r in self.members]} if self.teams else {})


class _BulletPeer:
    """The engine's side of one bullet."""

    __slots__ = ("owner", "bullet", "x", "y", "last_x", "last_y", "heading", "power", "speed", "step_x", "step_y",
                 "state", "frame", "victim", "active", "victim_dx", "victim_dy", "exposed")

    def __init__(self, owner: _RobotPeer, bullet: Bullet, x: float, y: float, heading: float,
                 power: float) -> None:
        self.owner = owner
        self.bullet = bullet
        self.x = self.last_x = x
        self.y = self.last_y = y
        self.heading = heading
        self.power = power
        self.speed = rules.bullet_speed(power)
        self.step_x = self.speed * math.sin(heading)
        """One turn's move along x: Robocode's ``v * sin(heading)``, the same value every turn."""
        self.step_y = self.speed * math.cos(heading)
        self.state = "fired"
        self.active = True
        """Still flying: 'fired' or 'moving'."""
        self.frame = 0
        self.victim: _RobotPeer | None = None
        self.victim_dx = self.victim_dy = 0.0
        """Where on its victim a bullet hit, from the victim's centre: its explosion is drawn there as the victim
        moves on (Robocode's paint position)."""
        self.exposed = True
        """Some robot may hold ``bullet``: its controller made it, or an event carried it. The engine's own bullet
        object of a controller that made none reaches a robot only in the event of its hit."""

    def hit(self, state: str) -> None:
        """The bullet hit something ('hit_wall', 'hit_victim', 'hit_bullet'); its explosion starts."""
        self.state = state
        self.active = False
        self.frame = 0
        self.exposed = True  # every hit is told in an event that carries the bullet

    def sync(self) -> None:
        """Update the bot-side bullet object, as Robocode's bullet status updates do (if anyone can see it)."""
        if not self.exposed:
            return
        bullet = self.bullet
        bullet.x = self.x
        bullet.y = self.y
        bullet.is_active = self.active
        if self.victim is not None:
            bullet.victim = self.victim.name


class _RobotPeer:
    """The engine's side of one robot: its physical state and its per-turn move (Robocode's ``RobotPeer``)."""

    __slots__ = ("index", "name", "controller", "kind", "stats", "x", "y", "box_x", "box_y", "heading",
                 "gun_heading", "radar_heading", "last_heading", "last_gun_heading", "last_radar_heading",
                 "velocity", "energy", "gun_heat", "commands", "alive", "is_winner", "in_collision",
                 "is_overdriving", "scan", "turned_radar_with_gun", "scan_arc", "energy_drained", "finished",
                 "skipped_turns", "busy_turns", "events", "state", "sentry", "droid", "team", "teammates", "leader",
                 "takes_wall_damage", "begin_think")

    def __init__(self, index: int, name: str, controller: Controller, robot_count: int) -> None:
        self.index = index
        self.name = name
        self.controller = controller
        self.kind = controller.kind
        self.begin_think = getattr(controller, "begin_think", None)
        """A sandboxed bot's controller's ``begin_think`` (see ``_wake_robots``), or None; looked up once."""
        self.takes_wall_damage = self.kind.takes_wall_damage
        """Its kind's rule (an enum property), read once: a wall or obstacle hit costs it energy."""
        self.sentry = bool(getattr(controller, "is_sentry", False))
        """A sentry robot (Robocode's ``BorderSentry``): it stays in the border area and does not count to win."""
        self.stats = RobotStatistics(name, robot_count, sentry=self.sentry)
        self.droid = bool(getattr(controller, "is_droid", False))
        """A droid (Robocode's ``Droid``): 20 energy more, and no radar."""
        self.team: str | None = None
        """The robot's team (Robocode's indexed team name, 'MyFirstTeam (1)'), or None."""
        self.teammates: tuple[str, ...] = ()
        self.leader = False
        """The first member of its team: 100 energy more; its death costs each living teammate 30."""
        self.x = self.y = 0.0
        self.box_x = self.box_y = 0.0
        self.heading = self.gun_heading = self.radar_heading = 0.0
        self.last_heading = self.last_gun_heading = self.last_radar_heading = 0.0
        self.velocity = 0.0
        self.energy = rules.START_ENERGY
        self.gun_heat = rules.INITIAL_GUN_HEAT
        self.commands = Commands()
        self.alive = True
        self.is_winner = False
        self.in_collision = False
        self.is_overdriving = False
        self.scan = False
        self.turned_radar_with_gun = False
        self.scan_arc = (0.0, 0.0)
        self.energy_drained = False
        self.finished = False
        self.skipped_turns = 0
        self.busy_turns = 0
        self.events: list[Event] = []
        self.state = "active"


class Battle:
    """A battle between robots driven by controllers; run it with :meth:`run` or turn by turn.

    >>> battle = Battle(BattleSettings(num_rounds=1), controllers, seed=1)   # doctest: +SKIP
    >>> results = battle.run()                                                 # doctest: +SKIP
    """

    def __init__(self, settings: BattleSettings, controllers: Sequence[Controller], seed: int | None = None,
                 positions: Sequence[InitialPosition | None] | None = None,
                 data_dir: Path | None = None,
                 obstacles: Sequence[Sequence[tuple[float, float]]] | None = None,
                 teams: Sequence[str | None] | None = None) -> None:
        if not controllers:
            raise ValueError("a battle needs at least one robot")
        self.settings = settings
        # the settings the turn pipeline reads every turn, held as fields (C fields in the compiled build)
        self._width, self._height = float(settings.width), float(settings.height)
        self._gun_cooling_rate = settings.gun_cooling_rate
        self._num_rounds = settings.num_rounds
        self._turn_time_limit = settings.turn_time_limit
        self._inactivity_time = settings.inactivity_time
        self._victory_lap_turns = settings.victory_lap_turns
        self._turn_cap = settings.max_turns_per_round or 0  # 0: no cap
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.positions = list(positions) if positions else []
        self.data_dir = data_dir
        names = _unique_names([c.name for c in controllers])
        count = len(controllers)
        self.robots = [_RobotPeer(i, names[i], c, count) for i, c in enumerate(controllers)]
        self.teams = self._form_teams(list(teams) if teams else [])
        self.space = ArenaSpace(settings.width, settings.height)
        for _ in self.robots:
            self.space.add_tank(-100.0, -100.0)
        self.obstacles = tuple(tuple((float(x), float(y)) for x, y in vertices) for vertices in obstacles or ())
        """Static obstacles: robots stop on them like on walls, bullets end on them, radar cannot see through."""
        for vertices in self.obstacles:
            if len(vertices) < 2:
                raise ValueError(f"an obstacle needs at least two vertices, not {vertices}")
            self.space.add_obstacle(list(vertices))
        self.bullets: list[_BulletPeer] = []
        self.round_num = -1
        self.time = 0
        self.total_turns = 0
        self.end_timer = 0
        self.inactive_turn_count = 0
        self.inactivity_energy = 0.0
        self.round_over = True
        self.results: BattleResults | None = None
        self.round_results: list[RoundResult] = []
        self.faults: list[BotFault] = []
        self.errors: list[HandlerError] = []
        self.handler_exceptions: dict[str, int] = {}
        self._dead_this_turn: list[_RobotPeer] = []
        self._halting = False
        self._uniforms = memoryview(np.empty(0))
        """The block of uniform draws being used up: a memoryview, whose items are floats (a typed C buffer in the
        compiled build: no float object per draw)."""
        self._uniform_pos = 0
        self._watchdog = Watchdog(settings.hang_timeout, settings.hang_backstop)
        self._observers: list[Callable[[TurnSnapshot], None]] = []
        self._bullet_ids = 0
        self._painting = False
        self._sentries = any(r.sentry for r in self.robots)
        self._hide_names = settings.hide_enemy_names

    # --- public API ---------------------------------------------------------------------------------------------
    def set_painting(self, enabled: bool = True) -> None:
        """Turn the robots' painting on or off (off by default, as in Robocode): bots with ``on_paint`` get it
        called every turn, and what they paint comes with the snapshots (``TurnSnapshot.paint``).

        Controllers that cannot paint (no ``set_painting`` method) are left alone.
        """
        self._painting = bool(enabled)
        robot: _RobotPeer
        for robot in self.robots:
            set_painting = getattr(robot.controller, "set_painting", None)
            if set_painting is not None:
                set_painting(self._painting)

    @property
    def painting(self) -> bool:
        """Whether the robots' painting is on."""
        return self._painting

    def send_interactive_event(self, event: Event) -> None:
        """A keyboard or mouse event from a window (``arena.events.KeyPressedEvent``, ...): every robot still
        playing gets it with its next turn, stamped with the current turn, as Robocode's interactive robots do."""
        event = dataclasses.replace(event, time=self.time)
        robot: _RobotPeer
        for robot in self.robots:
            if robot.alive:
                self._add_event(robot, event)

    def add_observer(self, observer: Callable[[TurnSnapshot], None]) -> None:
        """Call ``observer`` with a snapshot after every turn (and once at the start of each round)."""
        self._observers.append(observer)

    def run(self, on_round: Callable[[RoundResult], None] | None = None) -> BattleResults:
        """Play every round and return the results; ``on_round`` is called as each round ends.

        A ``KeyboardInterrupt`` raised by a bot's own code is that bot's fault; the user's Ctrl-C stops the battle.
        """
        with watching_for_interrupts(), self._watchdog:
            while self.round_num + 1 < self.settings.num_rounds:
                self.start_round()
                while not self.round_over:
                    self.step()
                if on_round is not None:
                    on_round(self.round_results[-1])
        return self.finish()

    def start_round(self) -> None:
        """Place the robots and start their code for a new round."""
        self.round_num += 1
        self.time = 0
        self.end_timer = 0
        self.inactive_turn_count = 0
        self.inactivity_energy = 0.0
        self.bullets = []
        self.round_over = False
        self._halting = False
        self._dead_this_turn = []
        robot: _RobotPeer
        for robot in self.robots:
            self._place(robot)
        for robot in self.robots:
            robot.stats.reset_round()
        with self._watchdog:
            for robot in self._shuffled(self.robots):
                self._start_robot(robot)
        self._notify()

    def step(self) -> None:
        """Play one turn of the current round."""
        if self.round_over:
            raise RuntimeError("the round is over; call start_round() first")
        self.time += 1
        self.total_turns += 1
        self._load_commands()
        self._update_bullets()
        self._move_robots()
        self._scan_robots()
        self._handle_dead_robots()
        if (self._contestants_alive(None) if self.teams else self._robots_alive()) <= 1:
            self._shutdown_turn()
        self.inactive_turn_count += 1
        if self.end_timer > self._victory_lap_turns or (self._turn_cap and self.time >= self._turn_cap):
            self.round_over = True
        if self.round_over:
            self._finish_round()
        else:
            if self._watchdog._depth:  # run() watches the whole battle: entering again would only count
                self._wake_robots()
            else:
                with self._watchdog:
                    self._wake_robots()
            if self._halting:  # as in Robocode, a halted robot's last commands still reach the engine
                robot: _RobotPeer
                for robot in self.robots:
                    self._stop_robot(robot)
        self._notify()

    def close(self) -> None:
        """End every bot still running, as when a battle is dropped before its end; its round is then over.

        A bot's code is ended without its last events (controllers with a ``close()`` method, such as the
        Robocode-style bots'). Dropping a battle frees its bots too; ``close()`` frees them now.
        """
        self.round_over = True
        robot: _RobotPeer
        with self._watchdog:
            for robot in self.robots:  # every controller, finished or not: a sandboxed bot's process lives on
                robot.finished = True
                close = getattr(robot.controller, "close", None)
                if close is None:
                    continue
                self._watchdog.start("", False)
                try:
                    close()
                except BaseException as exc:  # noqa: BLE001 - one bot's last words must not keep the others running
                    if isinstance(exc, KeyboardInterrupt) and user_interrupted():
                        raise
                finally:
                    self._watchdog.stop()

    def finish(self) -> BattleResults:
        """The battle's results (after the last round)."""
        robot_rows = rank_results([r.stats for r in self.robots])
        if self.teams:  # Robocode's contestants: each team where its first robot stands, and the robots in none
            stats = {r.name: r.stats for r in self.robots}
            contestants = []
            for robot in self.robots:
                if robot.team is None:
                    contestants.append(robot.stats)
                elif robot.leader:
                    contestants.append(team_statistics(robot.team, [stats[n] for n in self.teams[robot.team]]))
            rows, members = rank_results(contestants), robot_rows
        else:
            rows, members = robot_rows, []
        self.results = BattleResults(self.settings, self.seed, rows, list(self.round_results), list(self.faults),
                                     list(self.errors), dict(self.handler_exceptions),
                                     {team: list(names) for team, names in self.teams.items()}, members)
        for robot in self.robots:
            close = getattr(robot.controller, "close", None)
            if close is not None:
                close()
        return self.results

    def snapshot(self) -> TurnSnapshot:
        """The current state of the battle, for drawing, recording and observation."""
        robots = tuple(
            RobotSnapshot(r.name, r.x, r.y, r.heading, r.gun_heading, r.radar_heading, r.velocity, r.energy,
                          r.gun_heat, r.alive, r.scan_arc[0], r.scan_arc[1], r.commands.colors.body,
                          r.commands.colors.gun, r.commands.colors.radar, r.commands.colors.bullet,
                          r.commands.colors.scan)
            for r in self.robots)
        bullets = tuple(BulletSnapshot(b.owner.index, *self._paint_position(b), b.heading, b.power, b.state, b.frame,
                                       None if b.victim is None else b.victim.index) for b in self.bullets)
        paint = tuple(getattr(r.controller, "paint_ops", ()) if r.alive else () for r in self.robots) \
            if self._painting else ()
        return TurnSnapshot(self.round_num, self.time, robots, bullets, self.obstacles, paint)

    @staticmethod
    def _paint_position(bullet: _BulletPeer) -> tuple[float, float]:
        """Where a bullet is drawn: where it is, or once it hit a robot, the same spot on the robot as it moves."""
        if bullet.state == "hit_victim" and bullet.victim is not None:
            return bullet.victim.x + bullet.victim_dx, bullet.victim.y + bullet.victim_dy
        return bullet.x, bullet.y

    def round_score(self, index: int) -> float:
        """Robot ``index``'s Robocode score so far in the current round (what reward functions read)."""
        return self.robots[index].stats.round_score

    @property
    def names(self) -> list[str]:
        """The robots' names in battle order (duplicates numbered as Robocode does)."""
        return [r.name for r in self.robots]

    def _form_teams(self, team_names: list[str | None]) -> dict[str, list[str]]:
        """Put the robots in their teams (``team_names``: one per robot, None for none), named and led as in
        Robocode: 'Name (k)' for the k-th team, its first robot the leader. Returns each team's members."""
        if team_names and len(team_names) != len(self.robots):
            raise ValueError(f"{len(team_names)} team names for {len(self.robots)} robots: give one per robot "
                             f"(None for a robot in no team)")
        order = list(dict.fromkeys(t for t in team_names if t is not None))
        labels = {team: f"{team} ({i + 1})" for i, team in enumerate(order)}
        members: dict[str, list[str]] = {label: [] for label in labels.values()}
        robot: _RobotPeer
        for robot, team in zip(self.robots, team_names, strict=False):
            if team is not None:
                robot.team = labels[team]
                members[robot.team].append(robot.name)
        for robot in self.robots:
            if robot.team is not None:
                names = members[robot.team]
                robot.leader = names[0] == robot.name
                robot.teammates = tuple(n for n in names if n != robot.name)
        return members

    def _contestants_alive(self, team):  # noqa: ANN001, ANN202 - typed in battle.pxd (a C method)
        """Robocode's active contestants: robots in no team and teams (but ``team``, a name or None) with a robot
        alive."""
        teams = set()
        count = 0
        robot: _RobotPeer
        for robot in self.robots:
            if robot.alive and not robot.sentry:
                if robot.team is None:
                    count += 1
                elif robot.team != team:
                    teams.add(robot.team)
        return count + len(teams)

    def _robots_alive(self) -> int:
        """Robots alive that are not sentries (what ``RobotStatus.others`` counts from)."""
        count = 0
        robot: _RobotPeer
        for robot in self.robots:
            if robot.alive and not robot.sentry:
                count += 1
        return count

    # --- randomness ---------------------------------------------------------------------------------------------
    def _uniform(self) -> float:
        """The next uniform [0, 1) draw of the battle's generator (drawn in blocks for speed)."""
        if self._uniform_pos >= len(self._uniforms):
            self._uniforms = memoryview(self.rng.random(1024))
            self._uniform_pos = 0
        value = self._uniforms[self._uniform_pos]
        self._uniform_pos += 1
        return value

    def _shuffled(self, items: list) -> list:
        """A random permutation of ``items`` (Fisher-Yates on the battle's generator)."""
        out = list(items)
        n = len(out)
        if n < 2:
            return out
        pos = self._shuffle_draws(n)
        uniforms = self._uniforms
        for i in range(n - 1, 0, -1):
            u = uniforms[pos]
            j = int(u * (i + 1))
            pos += 1
            out[i], out[j] = out[j], out[i]
        return out

    def _shuffle_draws(self, n) -> int:  # noqa: ANN001 - typed in battle.pxd (a C method)
        """Take the n - 1 draws of a shuffle of n >= 2 items; returns where they start in the block (refilled first
        if it has fewer than n left)."""
        if self._uniform_pos + n > len(self._uniforms):
            self._uniforms = memoryview(self.rng.random(max(1024, n)))  # more than 1,024 bullets can be in flight
            self._uniform_pos = 0
        start = self._uniform_pos
        self._uniform_pos += n - 1
        return start

    # --- round start ------------------------------------------------------------------------------------------
    def _place(self, robot: _RobotPeer) -> None:
        width, height = self.settings.width, self.settings.height
        placed = False
        fixed = self.positions[robot.index] if robot.index < len(self.positions) else None
        if fixed is not None:
            x, y, heading = fixed
            robot.x = x if x is not None else rules.ROBOT_SIZE + self._uniform() * (width - 2 * rules.ROBOT_SIZE)
            robot.y = y if y is not None else rules.ROBOT_SIZE + self._uniform() * (height - 2 * rules.ROBOT_SIZE)
            robot.heading = math.radians(heading) if heading is not None else _TWO_PI * self._uniform()
            placed = self._valid_spot(robot)
        if not placed:
            border = self.settings.sentry_border_size
            for _ in range(1000):
                u, v = self._uniform(), self._uniform()
                if robot.sentry:  # RobotPeer.initializeRound: on a random bar of the border area
                    move_x, move_y = width - rules.ROBOT_SIZE, height - rules.ROBOT_SIZE
                    if self._uniform() <= width / (width + height):
                        robot.x = _HALF + u * move_x
                        robot.y = _HALF + ((border - rules.ROBOT_SIZE) * (v * 2.0 - 1.0) + move_y) % move_y
                    else:
                        robot.y = _HALF + v * move_y
                        robot.x = _HALF + ((border - rules.ROBOT_SIZE) * (u * 2.0 - 1.0) + move_x) % move_x
                elif self._sentries:  # the others start in the safe zone inside the border
                    robot.x = border + rules.ROBOT_SIZE + u * (width - 2 * border - 2 * rules.ROBOT_SIZE)
                    robot.y = border + rules.ROBOT_SIZE + v * (height - 2 * border - 2 * rules.ROBOT_SIZE)
                else:
                    robot.x = rules.ROBOT_SIZE + u * (width - 2 * rules.ROBOT_SIZE)
                    robot.y = rules.ROBOT_SIZE + v * (height - 2 * rules.ROBOT_SIZE)
                robot.heading = _TWO_PI * self._uniform()
                if self._valid_spot(robot):
                    break
        robot.gun_heading = robot.radar_heading = robot.heading
        robot.box_x, robot.box_y = robot.x, robot.y
        self.space.move_tank(robot.index, robot.x, robot.y)
        robot.velocity = 0.0
        robot.energy = (rules.START_ENERGY + (rules.SENTRY_EXTRA_ENERGY if robot.sentry else 0.0)
                        + (rules.LEADER_EXTRA_ENERGY if robot.leader else 0.0)
                        + (rules.DROID_EXTRA_ENERGY if robot.droid else 0.0))
        robot.gun_heat = rules.INITIAL_GUN_HEAT
        robot.alive = True
        robot.state = "active"
        robot.is_winner = False
        robot.in_collision = False
        robot.is_overdriving = False
        robot.scan = False
        robot.turned_radar_with_gun = False
        robot.scan_arc = (robot.radar_heading, 0.0)
        robot.energy_drained = False
        robot.finished = False
        robot.skipped_turns = 0
        robot.busy_turns = 0
        robot.events = []
        colors = robot.commands.colors
        robot.commands = Commands(colors=colors)

    def _valid_spot(self, robot: _RobotPeer) -> bool:
        if self.obstacles and self.space.box_hits_obstacle(robot.x, robot.y):
            return False
        other: _RobotPeer
        for other in self.robots:
            if other is not robot and other.index < robot.index and geometry.boxes_overlap(
                    robot.x, robot.y, other.box_x, other.box_y):
                return False
        return True

    def _statics(self, robot: _RobotPeer) -> RobotStatics:
        s = self.settings
        data_dir = None if self.data_dir is None else self.data_dir / robot.name.replace("/", "_")
        return RobotStatics(robot.name, robot.index, float(s.width), float(s.height), s.gun_cooling_rate,
                            s.num_rounds, s.inactivity_time, len(self.robots), data_dir, s.sentry_border_size,
                            robot.team, _robocode_teammate_names(self.robots, robot))

    def _start_robot(self, robot: _RobotPeer) -> None:
        status = self._status(robot, self._robots_alive())
        self._call_controller(robot, robot.controller.start_round, (self._statics(robot), robot.commands, status),
                              True)

    # --- the turn pipeline ------------------------------------------------------------------------------------
    def _load_commands(self) -> None:
        """Step 2: take each robot's commands (robot index order) and fire."""
        robot: _RobotPeer
        for robot in self.robots:
            if not robot.alive:
                continue
            commands = robot.commands
            commands.validate()
            if commands.scan:
                robot.scan = True
                commands.scan = False
            power = commands.fire_power
            if power is not None:
                self._fire(robot, power, commands.fire_assist_angle, commands.fire_bullet)
                commands.fire_power = None
                commands.fire_assist_angle = None
                commands.fire_bullet = None

    def _fire(self, robot: _RobotPeer, power: float, assist_angle: float | None, bullet: object) -> None:
        if robot.gun_heat > 0 or robot.energy == 0:
            return
        power = rules.clamp_bullet_power(power, robot.energy)
        self._update_energy(robot, -power)
        robot.gun_heat += rules.gun_heat(power)
        if assist_angle is not None and robot.turned_radar_with_gun and robot.kind is RobotKind.ROBOT:
            heading = assist_angle
        else:
            heading = robot.gun_heading
        supplied = isinstance(bullet, Bullet)
        if not supplied:
            self._bullet_ids += 1
            bullet = Bullet(heading, robot.x, robot.y, power, robot.name, bullet_id=self._bullet_ids)
        bullet.heading_radians = heading
        bullet.power = power
        peer = _BulletPeer(robot, bullet, robot.x, robot.y, heading, power)
        peer.exposed = supplied
        self.bullets.append(peer)

    def _update_bullets(self) -> None:
        """Step 3: move every bullet one step and test it against walls, robots and bullets."""
        if not self.bullets:
            return
        width, height = self._width, self._height
        radius = _BULLET_RADIUS
        bullet: _BulletPeer
        for bullet in self._shuffled(self.bullets):
            bullet.frame += 1
            if bullet.active:
                bullet.last_x, bullet.last_y = bullet.x, bullet.y
                bullet.x += bullet.step_x
                bullet.y += bullet.step_y
                if (bullet.x - radius <= 0 or bullet.y - radius <= 0 or bullet.x + radius >= width
                        or bullet.y + radius >= height):
                    bullet.hit("hit_wall")
                    self._add_event(bullet.owner, BulletMissedEvent(time=self.time, bullet=bullet.bullet))
                if bullet.active and self.obstacles:
                    self._check_bullet_hits_obstacle(bullet)
                if bullet.active:
                    self._check_bullet_hits_robot(bullet)
                if bullet.active:
                    self._check_bullet_hits_bullet(bullet)
            if bullet.active:
                if bullet.state == "fired" and bullet.frame > 0:
                    bullet.state = "moving"
            elif bullet.frame >= _BULLET_EXPLOSION_TURNS:
                bullet.state = "inactive"
            bullet.sync()
        kept = []
        for bullet in self.bullets:  # a loop, not a comprehension: ``bullet`` is typed (a C field read) only here
            if bullet.state != "inactive":
                kept.append(bullet)
        self.bullets = kept

    def _check_bullet_hits_obstacle(self, bullet: _BulletPeer) -> None:
        x0, y0, x1, y1 = bullet.last_x, bullet.last_y, bullet.x, bullet.y  # this turn's flight
        alpha = self.space.segment_hits_obstacle(x0, y0, x1, y1)
        if alpha is None:
            return
        bullet.x, bullet.y = x0 + alpha * (x1 - x0), y0 + alpha * (y1 - y0)
        bullet.hit("hit_wall")
        self._add_event(bullet.owner, BulletMissedEvent(time=self.time, bullet=bullet.bullet))

    def _check_bullet_hits_robot(self, bullet: _BulletPeer) -> None:
        x0, y0, x1, y1 = bullet.last_x, bullet.last_y, bullet.x, bullet.y  # this turn's flight
        owner = bullet.owner
        hit = []
        r: _RobotPeer
        for r in self.robots:  # a loop, not a comprehension: ``r`` is typed (C field reads) only here
            if (r.alive and r is not owner and geometry.segment_box_bounds_overlap(x0, y0, x1, y1, r.box_x, r.box_y)
                    and self.space.segment_hits_tank(r.index, x0, y0, x1, y1, r.box_x, r.box_y)):
                hit.append(r)
        if not hit:
            return
        victim: _RobotPeer = hit[0] if len(hit) == 1 else self._shuffled(hit)[0]
        bullet.hit("hit_victim")
        bullet.victim = victim
        damage = rules.bullet_damage(bullet.power)
        if owner.sentry and (victim.sentry or self._in_safe_zone(bullet.x, bullet.y)):
            damage = 0.0  # a sentry hurts no sentry, and no robot in the safe zone
        score = min(damage, victim.energy)
        self._update_energy(victim, -damage)
        scored = not victim.sentry and (owner.team is None or owner.team != victim.team)  # no score for team fire
        if scored:
            owner.stats.score_bullet_damage(victim.name, score)
        if victim.energy <= 0 and victim.alive:
            self._kill(victim)
            if scored:
                owner.stats.score_bullet_kill(victim.name, self._team_statistics(owner))
        if not victim.sentry:
            self._update_energy(owner, rules.bullet_hit_bonus(bullet.power))
        bullet.sync()
        self._add_event(victim, HitByBulletEvent(
            time=self.time, bearing_radians=rules.normal_relative_angle_float(bullet.heading + _PI - victim.heading),
            bullet=bullet.bullet))
        self._add_event(owner, BulletHitEvent(time=self.time, name=self._name_for(owner, victim),
                                              energy=victim.energy, bullet=bullet.bullet))
        if abs(bullet.last_x - victim.box_x) <= _HALF and abs(bullet.last_y - victim.box_y) <= _HALF:
            bullet.x, bullet.y = bullet.last_x, bullet.last_y
        bullet.victim_dx, bullet.victim_dy = bullet.x - victim.x, bullet.y - victim.y

    def _check_bullet_hits_bullet(self, bullet: _BulletPeer) -> None:
        """The first bullet (in random order, of three or more) that ``bullet`` meets and it are both hit."""
        bullets = self.bullets
        other: _BulletPeer
        if len(bullets) > 2:
            for other in bullets:
                if self._bullets_meet(bullet, other):
                    bullets = self._shuffled(bullets)
                    break
            else:  # it meets none, in any order: only the shuffle's draws are taken, not its list
                self._shuffle_draws(len(bullets))
                return
        for other in bullets:
            if self._bullets_meet(bullet, other):
                b: _BulletPeer
                for b in (bullet, other):
                    b.hit("hit_bullet")
                    b.x, b.y = b.last_x, b.last_y
                    b.sync()
                self._add_event(bullet.owner, BulletHitBulletEvent(time=self.time, bullet=bullet.bullet,
                                                                   hit_bullet=other.bullet))
                self._add_event(other.owner, BulletHitBulletEvent(time=self.time, bullet=other.bullet,
                                                                  hit_bullet=bullet.bullet))
                return

    def _bullets_meet(self, bullet: _BulletPeer, other: _BulletPeer) -> bool:
        """Whether ``bullet``'s flight this turn crosses ``other``'s last one (another robot's bullet still flying)."""
        if other is bullet or not other.active or other.owner is bullet.owner:
            return False
        ax0, ay0, ax1, ay1 = bullet.last_x, bullet.last_y, bullet.x, bullet.y  # this turn's flight
        # a bullet still flying: its last flight (this turn's, if it has moved yet)
        bx0, by0, bx1, by1 = other.last_x, other.last_y, other.x, other.y
        if (max(ax0, ax1) < min(bx0, bx1) or max(bx0, bx1) < min(ax0, ax1)
                or max(ay0, ay1) < min(by0, by1) or max(by0, by1) < min(ay0, ay1)):
            return False  # the segments' bounding boxes are apart
        if not geometry.segments_intersect(ax0, ay0, ax1, ay1, bx0, by0, bx1, by1):
            return False
        # a sentry's bullets do not meet others inside the safe zone
        return not ((bullet.owner.sentry or other.owner.sentry) and self._in_safe_zone(bullet.x, bullet.y))

    def _move_robots(self) -> None:
        """Step 4a: move every robot (random order), with wall and robot collisions and the inactivity zap."""
        zap = _INACTIVITY_ZAP if self.inactive_turn_count > self._inactivity_time else 0.0
        robot: _RobotPeer
        for robot in self._shuffled(self.robots):
            self._perform_move(robot, zap)

    def _perform_move(self, robot: _RobotPeer, zap: float) -> None:
        if not robot.alive:
            return
        commands = robot.commands
        robot.state = "active"
        robot.gun_heat = max(0.0, robot.gun_heat - self._gun_cooling_rate)
        robot.last_heading, robot.last_gun_heading, robot.last_radar_heading = (
            robot.heading, robot.gun_heading, robot.radar_heading)
        last_x, last_y = robot.x, robot.y
        if not robot.in_collision and commands.body_turn_remaining != 0:
            self._update_heading(robot, commands)
        if commands.gun_turn_remaining != 0 or robot.gun_heading != robot.last_gun_heading:
            self._update_gun_heading(robot, commands)
        if commands.radar_turn_remaining != 0 or robot.radar_heading != robot.last_radar_heading:
            self._update_radar_heading(robot, commands)
        self._update_movement(robot, commands)
        self._check_wall_collision(robot, commands)
        if robot.sentry:
            self._check_sentry_outside_border(robot, commands)
        if self.obstacles:
            self._check_obstacle_collision(robot, commands, last_x, last_y)
        self._check_robot_collision(robot, commands)
        if not robot.scan:
            robot.scan = (robot.last_heading != robot.heading or robot.last_gun_heading != robot.gun_heading
                          or robot.last_radar_heading != robot.radar_heading or last_x != robot.x
                          or last_y != robot.y)
        if robot.alive and zap:
            self._zap(robot, zap)

    def _update_heading(self, robot: _RobotPeer, commands: Commands) -> None:
        remaining = commands.body_turn_remaining
        if remaining == 0:
            return
        step = rules.turn_step_float(remaining, min(commands.max_turn_rate, rules.turn_rate_float(robot.velocity)))
        robot.heading += step
        robot.gun_heading += step
        robot.radar_heading += step
        if commands.adjust_gun_for_body_turn:
            commands.gun_turn_remaining -= step
        if commands.adjust_radar_for_body_turn:
            commands.radar_turn_remaining -= step
        commands.body_turn_remaining = 0.0 if step == remaining else remaining - step
        if commands.body_turn_remaining == 0:
            robot.heading = rules.normal_near_absolute_angle_float(robot.heading)
        else:
            robot.heading = rules.normal_absolute_angle_float(robot.heading)

    def _update_gun_heading(self, robot: _RobotPeer, commands: Commands) -> None:
        remaining = commands.gun_turn_remaining
        if remaining != 0:
            step = rules.turn_step_float(remaining, _GUN_TURN_RATE)
            robot.gun_heading += step
            robot.radar_heading += step
            if commands.adjust_radar_for_gun_turn:
                commands.radar_turn_remaining -= step
            commands.gun_turn_remaining = 0.0 if step == remaining else remaining - step
        robot.gun_heading = rules.normal_absolute_angle_float(robot.gun_heading)

    def _update_radar_heading(self, robot: _RobotPeer, commands: Commands) -> None:
        remaining = commands.radar_turn_remaining
        if remaining != 0:
            step = rules.turn_step_float(remaining, _RADAR_TURN_RATE)
            robot.radar_heading += step
            commands.radar_turn_remaining = 0.0 if step == remaining else remaining - step
        robot.radar_heading = rules.normal_absolute_angle_float(robot.radar_heading)

    def _update_movement(self, robot: _RobotPeer, commands: Commands) -> None:
        distance = commands.distance_remaining
        if distance == 0 and robot.velocity == 0:  # standing still: Robocode's update changes nothing else
            robot.is_overdriving = False
            return
        velocity = rules.new_velocity_float(robot.velocity, distance, commands.max_velocity)
        robot.velocity = velocity
        if abs(velocity) < _NEAR_DELTA and robot.is_overdriving:
            distance = 0.0
            robot.is_overdriving = False
        if distance * velocity >= 0 or math.isnan(distance * velocity):
            robot.is_overdriving = rules.stopping_distance_float(velocity) > abs(distance)
        commands.distance_remaining = distance - velocity
        if velocity != 0:
            robot.x += velocity * math.sin(robot.heading)
            robot.y += velocity * math.cos(robot.heading)
            self._update_box(robot)

    def _update_box(self, robot: _RobotPeer) -> None:
        robot.box_x, robot.box_y = robot.x, robot.y
        self.space.move_tank(robot.index, robot.x, robot.y)

    def _check_wall_collision(self, robot: _RobotPeer, commands: Commands) -> None:
        """Robocode's wall test (``RobotPeer.checkWallCollision``): every violated wall, the last one's bearing."""
        width, height = self._width, self._height
        x, y, heading = robot.x, robot.y, robot.heading
        if _HALF <= x <= width - _HALF and _HALF <= y <= height - _HALF:
            return
        fix_x = fix_y = 0.0
        wall = ""
        if x > width - _HALF:
            fix_x, wall = width - _HALF - x, "east"
        if x < _HALF:
            fix_x, wall = _HALF - x, "west"
        if y > height - _HALF:
            fix_y, wall = height - _HALF - y, "north"
        if y < _HALF:
            fix_y, wall = _HALF - y, "south"
        self._add_event(robot, HitWallEvent(time=self.time, bearing_radians=rules.wall_bearing(heading, wall)))
        fix_x, fix_y = _along_heading(heading, fix_x, fix_y)
        robot.x = min(max(x + fix_x, _HALF), width - _HALF)
        robot.y = min(max(y + fix_y, _HALF), height - _HALF)
        if robot.takes_wall_damage:
            self._set_energy(robot, robot.energy - rules.wall_hit_damage(robot.velocity), reset_inactivity=False)
        self._update_box(robot)
        commands.distance_remaining = 0.0
        robot.velocity = 0.0
        robot.state = "hit_wall"

    def _in_safe_zone(self, x: float, y: float) -> bool:
        """Inside the area the sentries' border surrounds."""
        border = self.settings.sentry_border_size
        return border < x < self._width - border and border < y < self._height - border

    def _check_sentry_outside_border(self, robot: _RobotPeer, commands: Commands) -> None:
        """A sentry that drove into the safe zone is stopped at its edge like at a wall
        (``RobotPeer.checkSentryOutsideBorder``)."""
        border = self.settings.sentry_border_size
        half = int(_HALF)
        min_x, min_y = border - half, border - half
        max_x, max_y = int(self._width) - border + half, int(self._height) - border + half
        x, y, heading = robot.x, robot.y, robot.heading
        if not (min_x < x < max_x and min_y < y < max_y):
            return
        fix_x = fix_y = 0.0
        if x - min_x <= rules.MAX_VELOCITY:
            fix_x, angle = min_x - x, _HALF_PI - heading
        elif max_x - x <= rules.MAX_VELOCITY:
            fix_x, angle = max_x - x, 3 * _HALF_PI - heading
        elif y - min_y <= rules.MAX_VELOCITY:
            fix_y, angle = min_y - y, -heading
        elif max_y - y <= rules.MAX_VELOCITY:
            fix_y, angle = max_y - y, _PI - heading
        else:
            return
        self._add_event(robot, HitWallEvent(time=self.time,
                                            bearing_radians=rules.normal_relative_angle_float(angle)))
        fix_x, fix_y = _along_heading(heading, fix_x, fix_y)
        x, y = x + fix_x, y + fix_y
        if x - min_x <= rules.MAX_VELOCITY:
            x = float(min_x)
        elif max_x - x <= rules.MAX_VELOCITY:
            x = float(max_x)
        if y - min_y <= rules.MAX_VELOCITY:
            y = float(min_y)
        elif max_y - y <= rules.MAX_VELOCITY:
            y = float(max_y)
        robot.x, robot.y = x, y
        if robot.takes_wall_damage:
            self._set_energy(robot, robot.energy - rules.wall_hit_damage(robot.velocity), reset_inactivity=False)
        self._update_box(robot)
        commands.distance_remaining = 0.0
        robot.velocity = 0.0
        robot.state = "hit_wall"

    def _check_obstacle_collision(self, robot: _RobotPeer, commands: Commands, last_x: float,
                                  last_y: float) -> None:
        """An obstacle stops a robot like a wall: back to where it was, with a HitWallEvent and wall damage."""
        shape = self.space.box_hits_obstacle(robot.box_x, robot.box_y)
        if shape is None:
            return
        point = shape.point_query((robot.x, robot.y)).point
        bearing = math.atan2(point[0] - robot.x, point[1] - robot.y) - robot.heading
        self._add_event(robot, HitWallEvent(time=self.time, bearing_radians=rules.normal_relative_angle_float(bearing)))
        if robot.takes_wall_damage:
            self._set_energy(robot, robot.energy - rules.wall_hit_damage(robot.velocity), reset_inactivity=False)
        robot.x, robot.y = last_x, last_y
        self._update_box(robot)
        commands.distance_remaining = 0.0
        robot.velocity = 0.0
        robot.state = "hit_wall"

    def _check_robot_collision(self, robot: _RobotPeer, commands: Commands) -> None:
        robot.in_collision = False
        other: _RobotPeer
        for other in self.robots:
            if other is robot or not other.alive or not geometry.boxes_overlap(robot.box_x, robot.box_y,
                                                                               other.box_x, other.box_y):
                continue
            angle = math.atan2(other.x - robot.x, other.y - robot.y)
            bearing = rules.normal_relative_angle_float(angle - robot.heading)
            velocity = robot.velocity
            if not ((velocity > 0 and -_HALF_PI < bearing < _HALF_PI)
                    or (velocity < 0 and (bearing < -_HALF_PI or bearing > _HALF_PI))):
                continue
            robot.in_collision = True
            robot.x -= velocity * math.sin(robot.heading)
            robot.y -= velocity * math.cos(robot.heading)
            robot.velocity = 0.0
            commands.distance_remaining = 0.0
            scored = not other.sentry and (robot.team is None or robot.team != other.team)  # no score for team fire
            if scored:
                robot.stats.score_ram_damage(other.name)
            self._update_energy(robot, -rules.ROBOT_HIT_DAMAGE)
            self._update_energy(other, -rules.ROBOT_HIT_DAMAGE)
            if other.energy == 0 and other.alive:
                self._kill(other)
                if scored:
                    robot.stats.score_ram_kill(other.name, self._team_statistics(robot))
            self._add_event(robot, HitRobotEvent(time=self.time, name=self._name_for(robot, other),
                                                 bearing_radians=bearing, energy=other.energy, is_my_fault=True))
            self._add_event(other, HitRobotEvent(
                time=self.time, name=self._name_for(other, robot),
                bearing_radians=rules.normal_relative_angle_float(_PI + angle - other.heading), energy=robot.energy,
                is_my_fault=False))
        if robot.in_collision:
            robot.state = "hit_robot"

    def _zap(self, robot: _RobotPeer, amount: float) -> None:
        if robot.energy == 0:
            self._kill(robot)
            return
        robot.energy -= amount
        if robot.energy < 0.1:
            robot.energy = 0.0
            robot.commands.distance_remaining = 0.0
            robot.commands.body_turn_remaining = 0.0

    def _scan_robots(self) -> None:
        """Step 4c: every robot whose radar or body moved (or that called scan) sweeps its radar."""
        robot: _RobotPeer
        for robot in self._shuffled(self.robots):
            if not robot.alive:
                continue
            robot.turned_radar_with_gun = False
            if robot.scan and not robot.droid:  # a droid has no radar
                self._scan(robot)
                robot.turned_radar_with_gun = (robot.last_gun_heading == robot.last_radar_heading
                                               and robot.gun_heading == robot.radar_heading)
                robot.scan = False
            else:
                robot.scan = False
                robot.scan_arc = (robot.radar_heading, 0.0)
            if robot.team is not None:
                self._dispatch_messages(robot)

    def _dispatch_messages(self, robot: _RobotPeer) -> None:
        """Step 4c, after the robot's scan: the messages it sent with its last commands reach its living
        teammates, each as a MessageEvent of this turn (Robocode's ``checkDispatchToMember``): a broadcast reaches
        every other member, a message to a name every member whose name starts with it (itself included).
        Only members that read the sender's message format get it (``message_format``: 'pickle' for Python
        robots, 'java' for Java robots)."""
        take = getattr(robot.controller, "take_messages", None)
        if take is None:
            return
        member: _RobotPeer
        message_format = getattr(robot.controller, "message_format", _PICKLE)
        for recipient, data in take():
            for member in self.robots:
                if member.team != robot.team or not member.alive:
                    continue
                if getattr(member.controller, "message_format", _PICKLE) != message_format:
                    continue
                if member is robot if recipient is None else not (
                        member.name.startswith(recipient) or member.controller.name.startswith(recipient)):
                    continue
                self._add_event(member, MessageEvent(time=self.time, sender=robot.name, data=data))

    def _scan(self, robot: _RobotPeer) -> None:
        start = robot.last_radar_heading
        sweep = robot.radar_heading - start
        if sweep < -_PI:
            sweep += _TWO_PI
        elif sweep > _PI:
            sweep -= _TWO_PI
        robot.scan_arc = (start, sweep)
        other: _RobotPeer
        for other in self.robots:
            if other is robot or not other.alive:
                continue
            if geometry.sector_intersects_box(robot.x, robot.y, _RADAR_SCAN_RADIUS, start, sweep, other.box_x,
                                     other.box_y) and not (
                    self.obstacles and self.space.segment_hits_obstacle(robot.x, robot.y, other.x, other.y)):
                dx, dy = other.x - robot.x, other.y - robot.y
                self._add_event(robot, _scanned_event((
                    self.time, self._name_for(robot, other), other.energy,
                    rules.normal_relative_angle_float(math.atan2(dx, dy) - robot.heading), hypot(dx, dy), other.heading,
                    other.velocity, other.sentry)))

    def _handle_dead_robots(self) -> None:
        """Step 5: placings, RobotDeathEvents and survival points for the robots that died this turn."""
        if not self._dead_this_turn:
            return
        dead: _RobotPeer
        for dead in self._shuffled(self._dead_this_turn):
            if dead.team is None:
                remaining = (self._contestants_alive(None) if self.teams else
                             sum(1 for r in self.robots if r.alive and r is not dead and not r.sentry))
                dead.stats.score_death(remaining, dead.is_winner)
            elif not any(r.alive and r.team == dead.team for r in self.robots):  # a team places with its last
                dead.stats.score_death(self._contestants_alive(dead.team), dead.is_winner)
            for robot in self._shuffled(self.robots):
                if robot.alive:
                    self._add_event(robot, RobotDeathEvent(time=self.time, name=self._name_for(robot, dead)))
                    if robot.team is None or robot.team != dead.team:
                        robot.stats.score_survival()
        self._dead_this_turn = []

    def _shutdown_turn(self) -> None:
        """Step 6: the round's end condition holds; the first time, reward the survivor."""
        if self.end_timer == 0:
            ended = RoundEndedEvent(time=self.time, round=self.round_num, turns=self.time,
                                    total_turns=self.total_turns)
            robot: _RobotPeer
            leader_won = False
            winning_team = None
            for robot in self._shuffled(self.robots):
                self._add_event(robot, ended)
                if robot.alive and not robot.is_winner and not robot.sentry:
                    robot.stats.score_last_survivor(len(robot.teammates))
                    if robot.stats.is_active and (robot.team is None or robot.leader):
                        robot.stats.firsts += 1
                    robot.is_winner = True
                    self._add_event(robot, WinEvent(time=self.time))
                    if robot.team is not None:
                        if robot.leader:
                            leader_won = True
                        else:
                            winning_team = robot.team
            if not leader_won and winning_team is not None:  # the team's first goes to its (dead) leader
                for robot in self.robots:
                    if robot.team == winning_team and robot.leader and robot.stats.is_active:
                        robot.stats.firsts += 1
        self._halting = self.end_timer > rules.TURNS_BEFORE_HALT
        self.end_timer += 1

    def _wake_robots(self) -> None:
        """Steps 8-9: publish each robot's status and let it think (random order)."""
        alive = self._robots_alive()
        robot: _RobotPeer
        waiting: list[_RobotPeer] = []
        for robot in self._shuffled(self.robots):
            if robot.finished:
                continue
            if not robot.alive:
                self._stop_robot(robot)
                continue
            if robot.busy_turns > 0:
                robot.busy_turns -= 1
                robot.skipped_turns += 1
                robot.stats.skipped_turns += 1
                self._add_event(robot, SkippedTurnEvent(time=self.time, skipped_turn=self.time))
                if robot.skipped_turns > rules.MAX_SKIPPED_TURNS:
                    self._punish(robot, "skipped-turns",
                                 f"skipped more than {rules.MAX_SKIPPED_TURNS} turns in a row")
                continue
            status = self._status(robot, alive)
            events = robot.events
            robot.events = []
            begin = robot.begin_think
            if begin is None:
                self._call_controller(robot, robot.controller.think, (status, events), False)
            else:  # a bot in another process: every such bot thinks at once, then each answer is collected
                begin(status, events)
                waiting.append(robot)
        for robot in waiting:
            self._call_controller(robot, robot.controller.end_think, (), False)

    def _call_controller(self, robot: _RobotPeer, call: Callable[..., None], args: tuple,
                         first_turn: bool) -> None:
        """Run a robot's code with the watchdog armed; turn its faults into disabling, not crashes.

        The turn time limit counts the CPU time of the call (``turn_cpu_time`` when the controller reports it).
        """
        controller = robot.controller
        watchdog = self._watchdog
        hung: str | None = None
        watchdog.start(robot.name, self._turn_time_limit is not None)  # untimed: two clock reads fewer
        try:
            try:
                call(*args)
            except BotTimeout as exc:
                if watchdog.tripped is None:  # raised by the bot itself, not by the watchdog
                    controller.failure = f"{type(exc).__name__}: {exc}"
            except RobotHung as exc:  # a sandbox stopped its bot
                controller.failure = None
                hung = str(exc)
            except Exception:
                controller.failure = traceback.format_exc(limit=-_TRACEBACK_FRAMES)
            finally:
                used = watchdog.stop()
        except BotTimeout:  # raised as the bot handed back control, before the watchdog was told
            used = watchdog.stop()
        if watchdog.tripped is not None or hung is not None:
            self._punish(robot, "hang", f"{robot.name} {watchdog.tripped or hung}")
            return
        if controller.failure is not None:
            self._disable(robot, controller.failure)
            return
        limit = self._turn_time_limit
        if limit is not None:
            reported = getattr(controller, "turn_cpu_time", None)
            if reported is not None:
                used = reported
            allowance = limit * (10 if first_turn or self.time <= 1 else 1)
            if used > allowance:
                robot.busy_turns = int(used / limit)
            else:
                robot.skipped_turns = 0

    def _disable(self, robot: _RobotPeer, detail: str) -> None:
        """An exception in bot code: energy drained to 0, the bot's code stops, the battle goes on."""
        self.faults.append(BotFault(self.round_num, self.time, robot.name, "exception", detail))
        robot.controller.failure = None
        if robot.alive:
            self._set_energy(robot, 0.0, reset_inactivity=True)
            robot.energy_drained = True
        self._stop_robot(robot)

    def _punish(self, robot: _RobotPeer, reason: str, detail: str) -> None:
        """A hung bot or one that skipped too many turns: halted, dead, and no score this round."""
        self.faults.append(BotFault(self.round_num, self.time, robot.name, reason, detail))
        robot.alive = False
        robot.state = "dead"
        robot.stats.set_inactive()
        robot.controller.failure = None
        self._stop_robot(robot)

    def _stop_robot(self, robot: _RobotPeer) -> None:
        if robot.finished:
            return
        robot.finished = True
        events = robot.events
        robot.events = []
        watchdog = self._watchdog
        watchdog.start(robot.name, False)
        try:
            try:
                robot.controller.round_over(events)
            except BotTimeout:
                pass
            except RobotHung as exc:
                self.faults.append(BotFault(self.round_num, self.time, robot.name, "hang",
                                            f"{robot.name} {exc} (in its last event handlers)"))
            except BaseException as exc:  # noqa: BLE001 - a bot's last words must not end the battle
                if isinstance(exc, KeyboardInterrupt) and user_interrupted():
                    raise
                robot.controller.failure = traceback.format_exc(limit=-_TRACEBACK_FRAMES)
            finally:
                watchdog.stop()
        except BotTimeout:  # raised as the bot handed back control, before the watchdog was told
            watchdog.stop()
        if watchdog.tripped is not None:
            self.faults.append(BotFault(self.round_num, self.time, robot.name, "hang",
                                        f"{robot.name} {watchdog.tripped} (in its last event handlers)"))
            robot.controller.failure = None
        if robot.controller.failure is not None:
            self.faults.append(BotFault(self.round_num, self.time, robot.name, "exception",
                                        robot.controller.failure))
            robot.controller.failure = None
        self._take_handler_errors(robot)

    def _take_handler_errors(self, robot: _RobotPeer) -> None:
        """Count the exceptions the robot's handlers raised this round, keeping the first few in full."""
        take = getattr(robot.controller, "take_handler_errors", None)
        if take is None:
            return
        count, errors = take()
        if not count:
            return
        before = self.handler_exceptions.get(robot.name, 0)
        self.handler_exceptions[robot.name] = before + count
        for turn, event, exception in errors[:max(0, MAX_KEPT_HANDLER_ERRORS - before)]:
            self.errors.append(HandlerError(self.round_num, turn, robot.name, event, exception))

    def _finish_round(self) -> None:
        robot: _RobotPeer
        for robot in self.robots:
            if self.round_num == self.settings.num_rounds - 1:
                self._add_event(robot, BattleEndedEvent(time=self.time))
            self._stop_robot(robot)
        winners = list(dict.fromkeys(r.name if r.team is None else r.team for r in self.robots if r.is_winner))
        scores = {r.name: r.stats.round_score for r in self.robots}
        for robot in self.robots:
            robot.stats.finish_round()
        self.round_results.append(RoundResult(self.round_num, self.time, winners[0] if len(winners) == 1 else None,
                                              scores))

    # --- energy, death, events ----------------------------------------------------------------------------------
    def _update_energy(self, robot: _RobotPeer, delta: float) -> None:
        if (not robot.finished and not robot.energy_drained) or delta < 0:
            self._set_energy(robot, robot.energy + delta, reset_inactivity=True)

    def _set_energy(self, robot: _RobotPeer, energy: float, reset_inactivity: bool) -> None:
        if reset_inactivity and robot.energy != energy:
            self._reset_inactive_turn_count(robot.energy - energy)
        robot.energy = energy
        if energy < 0.01:
            robot.energy = 0.0
            robot.commands.distance_remaining = 0.0
            robot.commands.body_turn_remaining = 0.0

    def _reset_inactive_turn_count(self, energy_loss: float) -> None:
        if energy_loss < 0:
            return
        self.inactivity_energy += energy_loss
        while self.inactivity_energy >= rules.INACTIVITY_ENERGY_STEP:
            self.inactivity_energy -= rules.INACTIVITY_ENERGY_STEP
            self.inactive_turn_count = 0

    def _kill(self, robot: _RobotPeer) -> None:
        self._reset_inactive_turn_count(10.0)
        if robot.alive:
            self._add_event(robot, DeathEvent(time=self.time))
            if robot.leader:  # Robocode: a team that loses its leader loses 30 energy per robot alive
                mate: _RobotPeer
                for mate in self.robots:
                    if mate.alive and mate is not robot and mate.team == robot.team:
                        self._update_energy(mate, -rules.LEADER_DEATH_DAMAGE)
            self._dead_this_turn.append(robot)
        self._update_energy(robot, -robot.energy)
        robot.alive = False
        robot.state = "dead"

    def _add_event(self, robot: _RobotPeer, event: Event) -> None:
        if robot.finished:
            return
        if len(robot.events) > _MAX_EVENT_QUEUE and not event.CRITICAL:
            return
        robot.events.append(event)

    def _team_statistics(self, robot: _RobotPeer) -> list | None:
        """The statistics of ``robot``'s team, in battle order (``TeamPeer``), or None for a robot in no team."""
        if robot.team is None:
            return None
        return [r.stats for r in self.robots if r.team == robot.team]

    def _name_for(self, viewer: _RobotPeer, other: _RobotPeer) -> str:
        if self._hide_names and (viewer.team is None or viewer.team != other.team):
            return f"#{other.index + 1}"
        return other.name

    def _status(self, robot: _RobotPeer, alive) -> RobotStatus:
        """The robot's status for its next turn; ``alive`` (an int) robots are alive in the battle.

        ``alive`` has no annotation: Cython reads ``int`` as a Python int, which its declaration in battle.pxd
        (a C method) cannot spell.
        """
        c = robot.commands
        others = alive - (1 if robot.alive and not robot.sentry else 0)
        sentries = sum(1 for r in self.robots if r.alive and r.sentry) if self._sentries else 0
        return _named(RobotStatus, (  # once per robot per turn
            robot.energy, robot.x, robot.y, robot.heading, robot.gun_heading, robot.radar_heading, robot.velocity,
            c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining, c.distance_remaining, robot.gun_heat,
            others, sentries, self.round_num, self._num_rounds, self.time))

    def _notify(self) -> None:
        if self._observers:
            snapshot = self.snapshot()
            for observer in self._observers:
                observer(snapshot)


def _along_heading(heading: float, fix_x: float, fix_y: float) -> tuple[float, float]:
    """Robocode's wall-hit back-off: the push out of a wall turned to lie along the robot's heading."""
    if math.fmod(heading, _HALF_PI) != 0:
        tan_heading = math.tan(heading)
        if fix_x == 0:
            fix_x = fix_y * tan_heading
        elif fix_y == 0:  # noqa: SIM114 - the branches mirror Robocode's, in its order
            fix_y = fix_x / tan_heading
        elif abs(fix_x / tan_heading) > abs(fix_y):
            fix_y = fix_x / tan_heading
        elif abs(fix_y * tan_heading) > abs(fix_x):
            fix_x = fix_y * tan_heading
    return fix_x, fix_y


def _robocode_teammate_names(robots: list, robot: _RobotPeer) -> tuple[str, ...] | None:
    """The teammates a team robot is told of (``getTeammates``), named as Robocode 1.9.3.9's
    ``Battle.createPeers`` names them: each class's copies numbered in battle order, 'MyFirstDroid (1)',
    'MyFirstDroid (2)', ..., and the leader 'MyFirstLeader (1)'; only names equal to the robot's own are left out.

    The robots themselves are named by battle index ('MyFirstDroid (2)' is the battle's second robot, see
    :func:`_unique_names`), so the list can miss a teammate's real name (``isTeammate`` is then False for it,
    and the sample leader has its team fire on its last droid, as in Robocode) and hold a name no robot has.
    None for a robot in no team."""
    if robot.team is None:
        return None
    counts: dict[str, int] = {}
    listed = []
    for other in robots:
        base = other.controller.name
        counts[base] = counts.get(base, 0) + 1
        if other.team == robot.team:
            listed.append(f"{base} ({counts[base]})")
    return tuple(name for name in listed if name != robot.name)


def _unique_names(names: list[str]) -> list[str]:
    """Robocode 1.9.3.9's duplicate names: every copy of a repeated name gets ' (battle index + 1)'."""
    counts: dict[str, int] = {}
    for name in names:
        counts[name] = counts.get(name, 0) + 1
    return [f"{name} ({i + 1})" if counts[name] > 1 else name for i, name in enumerate(names)]
