"""The robot-learning papers' tasks as Gymnasium environments: one tank with a laser, no opponent.

- :class:`WallFollowingEnv` (``tankarena/WallFollowing-v0``): keep a wall on one side at a good distance
  (``000`` and ``002``), with the reward functions of ``002`` Table 4 as options.
- :class:`DoorTraversalEnv` (``tankarena/DoorTraversal-v0``): start in the shaded area and pass the door
  (``000`` Fig. 3).
- :class:`GoalSeekingEnv` (``tankarena/GoalSeeking-v0``): return trips between two points among obstacles
  (``001``).

The tank is an ``AdvancedRobot`` in a Robocode battle on a map of :mod:`arena.maps`. Every step holds one
discrete :class:`Motion` (a velocity and a turn rate) for ``turns_per_action`` turns (the control period T),
written into the engine's commands by a controller, as the duel environments do. Because a Robocode round
ends once a single tank is left, a motionless second tank waits in the map's closed ``parking`` spot.

Time: a turn is ``seconds_per_turn`` (0.1 s, a 10 Hz control loop) of simulated time; learning times are
reported from turn counts. Distances are in pixels; the tank is 36 px across.

Failures end an episode (terminated, reward -1): a collision (the engine's wall or obstacle hit, or optionally
an obstacle closer than ``collision_distance`` to the tank's centre, checked every turn), being trapped (the
centre moved less than ``trap_distance`` in ``trap_turns`` turns) and the task's own (the wall lost; too slow
through the door).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar, Literal

import gymnasium
import numpy as np
from gymnasium import spaces

from arena import rules
from arena.battle import Battle, BattleSettings
from arena.controller import Commands, RobotKind, RobotStatics
from arena.events import Event, HitWallEvent, RobotStatus
from arena.maps import Map, door_side, resolve_map
from arena.sensors import Laser, LaserSettings, angular_minima, wall_angle

SECONDS_PER_TURN = 0.1
"""Simulated seconds per turn unless a task says otherwise."""
TANK_LENGTH = rules.ROBOT_SIZE
"""The unit of the papers' distance classes here: one tank (36 px)."""


@dataclass(frozen=True, slots=True)
class Motion:
    """One discrete action: drive at ``velocity`` (px/turn, negative backwards) turning ``turn_rate`` deg/turn."""

    velocity: float
    turn_rate: float
    label: str = ""


def paper_actions(speed: float = 4.0, count: int = 8) -> tuple[Motion, ...]:
    """The ``002`` paper's actions at ``speed``: turn rates -180..180 deg/s scaled to the tank, and backwards.

    ``count=8``: turns of -180, -90, -45, 0, 45, 90, 180 deg/s at full speed and straight back; ``count=6``
    drops the +-180 turns (Table 3). 180 deg/s maps to Robocode's highest turn rate at that speed.
    """
    if count not in (6, 8):
        raise ValueError(f"the 002 paper's action sets have 8 or 6 actions, not {count}")
    top = math.degrees(rules.turn_rate(speed))
    rates = (-180, -90, -45, 0, 45, 90, 180) if count == 8 else (-90, -45, 0, 45, 90)
    motions = tuple(Motion(speed, top * r / 180, f"turn {r:+d}") for r in rates)
    return (*motions, Motion(-speed, 0.0, "back"))


def steering_actions(speed: float = 4.0, turn: float = 3.0) -> tuple[Motion, ...]:
    """The ``001`` paper's three commands: keep the heading, turn left or right a few degrees per turn."""
    return (Motion(speed, 0.0, "keep"), Motion(speed, -turn, "left"), Motion(speed, turn, "right"))


@dataclass(frozen=True)
class TaskSettings:
    """What every task shares: the map, the laser, the tank's motions, timing and the common failures."""

    map: str | Map = "room"
    """A built-in map name (``arena.maps.BUILTIN_MAPS``), a map file, or a :class:`arena.maps.Map`."""
    laser: LaserSettings = field(default_factory=LaserSettings)
    """The laser fan; the observation is its readings."""
    actions: tuple[Motion, ...] = field(default_factory=paper_actions)
    """The discrete actions."""
    turns_per_action: int = 2
    """Turns each action is held (the control period T)."""
    seconds_per_turn: float = SECONDS_PER_TURN
    """Simulated seconds per turn."""
    collision_distance: float | None = None
    """Also a collision: an obstacle or wall closer than this to the tank's centre (None: only the engine's
    wall and obstacle hits, when the tank's box touches them; the box's half side is 18)."""
    trap_turns: int = 300
    """Turns over which the tank must move ``trap_distance`` or be trapped (0: never trapped)."""
    trap_distance: float = 36.0
    """See ``trap_turns``."""
    max_turns: int | None = None
    """Turns after which an episode is truncated (None: never)."""
    collisions_fail: bool = True
    """A collision ends the episode as a failure; False: the engine stops the tank and it goes on (counted in
    ``info["collisions"]``)."""

    def __post_init__(self) -> None:
        if not self.actions:
            raise ValueError("a task needs at least one action")
        if self.turns_per_action < 1:
            raise ValueError(f"turns_per_action must be at least 1, not {self.turns_per_action}")
        if not self.seconds_per_turn > 0:
            raise ValueError(f"seconds_per_turn must be positive, not {self.seconds_per_turn}")
        if self.max_turns is not None and self.max_turns < 1:
            raise ValueError(f"max_turns must be at least 1 or None, not {self.max_turns}")
        for motion in self.actions:
            if abs(motion.velocity) > rules.MAX_VELOCITY:
                raise ValueError(f"action {motion}: a tank drives at most {rules.MAX_VELOCITY} px/turn")

    def seconds(self, turns: int) -> float:
        """Simulated time of ``turns`` turns."""
        return turns * self.seconds_per_turn


Reward = Literal["default", "plus", "graded"]
REWARDS: tuple[str, ...] = ("default", "plus", "graded")
"""The ``002`` paper's Table 4 reward functions: {-1, 0}, {-1, 0, +1} and {-1, 0, 0.5, 1}."""


@dataclass(frozen=True)
class WallFollowing(TaskSettings):
    """Wall following: sectors of the fan, distance classes, the reward function and the failures.

    Sectors (degrees from the heading, negative left): front -30..30, left -90..-30, right 30..90, and
    left-front -60..-30 (mirrored when following on the right). Distance classes of the followed side, in
    tank lengths: too close < ``too_close``, close < ``close``, medium < ``medium``, far < ``far``, else too far.
    Rewards (``reward``): ``"default"`` -1 when any sector is too close, else 0; ``"plus"`` also +1 when the
    side is medium; ``"graded"`` -1 too close, +1 medium, +0.5 close or far, else 0. Every failure is -1.
    """

    side: Literal["left", "right"] = "left"
    """The side the wall is kept on."""
    reward: Reward = "default"
    """One of :data:`REWARDS`."""
    too_close: float = 0.75
    close: float = 1.25
    medium: float = 2.0
    far: float = 3.0
    front_too_close: float = 1.0
    """Tank lengths ahead under which the front sector is too close."""
    lost_distance: float = 3.0
    """Tank lengths on the side beyond which the wall counts as lost ..."""
    lost_turns: int = 40
    """... once it has been found, when it stays lost this many turns in a row (a failure)."""

    def __post_init__(self) -> None:
        TaskSettings.__post_init__(self)
        if self.side not in ("left", "right"):
            raise ValueError(f"side is 'left' or 'right', not {self.side!r}")
        if self.reward not in REWARDS:
            raise ValueError(f"the reward is one of {', '.join(REWARDS)}, not {self.reward!r}")
        if not 0 < self.too_close < self.close < self.medium < self.far:
            raise ValueError("the distance classes must increase: too_close < close < medium < far")

    @property
    def sign(self) -> int:
        """-1 for the left side, +1 for the right (angles are clockwise)."""
        return -1 if self.side == "left" else 1


@dataclass(frozen=True)
class DoorTraversal(TaskSettings):
    """Door traversal: success once the centre is ``beyond`` px past the door line; too slow is a failure."""

    map: str | Map = "door"
    beyond: float = 40.0
    """How far past the door's line the centre must get."""
    time_limit: int = 1500
    """Turns within which the door must be passed, else the episode fails (reward -1)."""
    success_reward: float = 1.0
    """Reward for passing the door (0: only failures teach, and an unexplored action looks as good as the
    door to an optimistic learner)."""


@dataclass(frozen=True)
class GoalSeeking(TaskSettings):
    """Goal seeking: drive from goal A to B and back (one trial); the observation adds the goal's bearing."""

    map: str | Map = "field"
    laser: LaserSettings = field(default_factory=lambda: LaserSettings(beams=72, fov=360, max_range=400.0))
    actions: tuple[Motion, ...] = field(default_factory=steering_actions)
    turns_per_action: int = 1
    trap_turns: int = 0
    collisions_fail: bool = False
    route: tuple[str, ...] = ("A", "B", "A")
    """The goals of a trial in order; the tank starts at the first."""
    time_limit: int = 6000
    """Turns within which a trial must be completed (a failure otherwise)."""
    goal_sectors: int = 24
    """Sectors of goal heading round the tank (the ``001`` paper's 24)."""


class TankTaskEnv(gymnasium.Env):
    """The machinery every task shares; see the subclasses for the tasks."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, settings: TaskSettings, render_mode: str | None = None) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        self.settings = settings
        self.map = resolve_map(settings.map)
        if self.map.parking is None:
            raise ValueError(f"map {self.map.name!r} has no parking spot for the idle second tank; add "
                             "'parking' (see arena.maps)")
        self.render_mode = render_mode
        self.laser = Laser(settings.laser)
        self.action_space = spaces.Discrete(len(settings.actions))
        self.observation_space = spaces.Box(0.0, settings.laser.max_range, (settings.laser.beams,),
                                            dtype=np.float32)
        self._edges = self.map.edges
        self._controller = TaskController()
        self._battle: Battle | None = None
        self._laser_rng = np.random.default_rng()
        self.readings = np.zeros(settings.laser.beams)
        self.turns = 0
        """Turns in this episode."""
        self.total_turns = 0
        """Turns since the environment was made (learning time)."""
        self.collisions = 0
        """Collisions in this episode."""
        self._trail: list[tuple[float, float]] = []
        self._renderer: Any = None

    # --- the episode --------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Put the tank at a start (``options={"start": (x, y, heading_deg)}`` to choose it)."""
        super().reset(seed=seed)
        if seed is not None or self._battle is None:
            self._laser_rng = np.random.default_rng(self.np_random.integers(2**63))
        start = (options or {}).get("start") or self._start()
        self._begin(tuple(float(v) for v in start))  # type: ignore[arg-type]
        return self._observe(), self._info(None)

    def _start(self) -> tuple[float, float, float]:
        return self.map.sample_start(self.np_random)

    def _begin(self, start: tuple[float, float, float]) -> None:
        settings = BattleSettings(width=self.map.width, height=self.map.height, num_rounds=1,
                                  inactivity_time=10**9, turn_time_limit=None)
        parked = self.map.parking
        assert parked is not None
        battle = Battle(settings, [self._controller, ParkedController()], seed=int(self.np_random.integers(2**63)),
                        positions=[start, (*parked, 0.0)], obstacles=self.map.obstacles)
        battle.start_round()
        self._battle = battle
        self.turns = 0
        self.collisions = 0
        self._trail = [(start[0], start[1])]
        self._on_reset()

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """Hold one action for ``turns_per_action`` turns; observation, reward, terminated, truncated, info."""
        battle = self._battle
        if battle is None:
            raise RuntimeError("call reset() before step()")
        index = int(action)
        if not 0 <= index < len(self.settings.actions):
            raise ValueError(f"an action is 0..{len(self.settings.actions) - 1}, not {action!r}")
        motion = self.settings.actions[index]
        failure: str | None = None
        for _ in range(self.settings.turns_per_action):
            self._controller.drive(motion)
            battle.step()
            self.turns += 1
            self.total_turns += 1
            failure = self._turn_failure()
            if failure is not None or self._turn_success():
                break
        observation = self._observe()
        failure = failure or self._step_failure()
        reward, success = self._outcome(failure)
        limit = self.settings.max_turns
        truncated = failure is None and not success and limit is not None and self.turns >= limit
        return observation, reward, failure is not None or success, truncated, self._info(failure, success)

    @property
    def position(self) -> tuple[float, float, float]:
        """The tank's x, y and heading (radians)."""
        status = self._controller.status
        assert status is not None
        return status.x, status.y, status.heading_radians

    def clearance(self) -> float:
        """Distance from the tank's centre to the nearest wall or obstacle edge."""
        x, y, _ = self.position
        e = self._edges
        ax, ay, bx, by = e[:, 0], e[:, 1], e[:, 2], e[:, 3]
        abx, aby = bx - ax, by - ay
        t = np.clip(((x - ax) * abx + (y - ay) * aby) / np.maximum(abx * abx + aby * aby, 1e-12), 0.0, 1.0)
        return float(np.min(np.hypot(ax + t * abx - x, ay + t * aby - y)))

    def _turn_failure(self) -> str | None:
        limit = self.settings.collision_distance
        if self._controller.hit_wall or (limit is not None and self.clearance() < limit):
            self.collisions += 1
            if self.settings.collisions_fail:
                return "collision"
        x, y, _ = self.position
        self._trail.append((x, y))
        window = self.settings.trap_turns
        if window and len(self._trail) > window:
            old_x, old_y = self._trail[-window - 1]
            if max(abs(x - old_x), abs(y - old_y)) < self.settings.trap_distance:
                return "trapped"
            del self._trail[: len(self._trail) - window - 1]
        return None

    def _observe(self) -> np.ndarray:
        x, y, heading = self.position
        self.readings = self.laser.scan(self._battle.space, x, y, heading, ignore_tank=0,  # type: ignore[union-attr]
                                        rng=self._laser_rng if self.settings.laser.noise else None)
        return self.readings.astype(np.float32)

    def _info(self, failure: str | None, success: bool = False) -> dict[str, Any]:
        x, y, heading = self.position
        return {"failure": failure, "success": success, "turns": self.turns, "total_turns": self.total_turns,
                "collisions": self.collisions, "x": x, "y": y, "heading": heading}

    # --- what each task defines ---------------------------------------------------------------------------------
    def _on_reset(self) -> None:
        """Task state at the start of an episode."""

    def _turn_success(self) -> bool:
        """The task succeeded during this turn (ends the action early)."""
        return False

    def _step_failure(self) -> str | None:
        """The task's own failure after a step."""
        return None

    def _outcome(self, failure: str | None) -> tuple[float, bool]:
        """Reward and success after a step."""
        return (-1.0 if failure else 0.0), False

    # --- drawing ----------------------------------------------------------------------------------------------
    def render(self) -> np.ndarray | None:
        """The map, the tank and its laser beams (at most 37 drawn) as an RGB array (``render_mode="rgb_array"``)."""
        if self.render_mode is None:
            gymnasium.logger.warn("render() was called without a render_mode; pass render_mode='rgb_array'")
            return None
        battle = self._battle
        if battle is None:
            raise RuntimeError("call reset() before render()")
        from arena import render

        if self._renderer is None:
            self._renderer = render.Renderer(self.map.width, self.map.height)
        snapshot = battle.snapshot()
        x, y, heading = self.position
        every = max(1, len(self.readings) // 36)  # a fan of 181 beams is drawn as 37
        beams = render.Beams(x, y, heading, tuple(self.laser.angles[::every]), tuple(self.readings[::every]))
        return self._renderer.draw(snapshot, beams=[beams])


class TaskController:
    """The learner's tank: the engine's controller; the environment writes a motion into its commands."""

    kind = RobotKind.ADVANCED
    name = "learner"

    def __init__(self) -> None:
        self.failure: str | None = None
        self.commands = Commands()
        self.status: RobotStatus | None = None
        self.hit_wall = False

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """A new episode."""
        self.commands = commands
        self.status = status
        self.hit_wall = False

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Keep the status; remember wall hits."""
        self.status = status
        self.hit_wall = any(isinstance(e, HitWallEvent) for e in events)

    def round_over(self, events: Sequence[Event]) -> None:
        """Nothing to do."""

    def drive(self, motion: Motion) -> None:
        """Write one turn of ``motion`` into the commands."""
        c = self.commands
        c.max_velocity = abs(motion.velocity)
        c.distance_remaining = math.copysign(math.inf, motion.velocity) if motion.velocity else 0.0
        c.max_turn_rate = rules.MAX_TURN_RATE
        c.body_turn_remaining = math.radians(motion.turn_rate)


class ParkedController:
    """The idle second tank that keeps a one-tank round going: it never moves."""

    kind = RobotKind.ROBOT
    name = "parked"
    failure: str | None = None

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """Nothing to do."""

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Nothing to do."""

    def round_over(self, events: Sequence[Event]) -> None:
        """Nothing to do."""


# --- wall following -------------------------------------------------------------------------------------------
def wall_sectors(angles: np.ndarray, readings: np.ndarray, side: Literal["left", "right"] = "left",
                 max_range: float = 800.0) -> np.ndarray:
    """The ``002`` paper's state inputs: front, far side, followed side and side-front minima in tank lengths,
    then the followed wall's angle in degrees (positive: closing in on it; 90: no wall to fit)."""
    sign = -1 if side == "left" else 1
    sectors = [(-30.0, 30.0), (30.0, 90.0), (-90.0, -30.0), (-60.0, -30.0)]
    if sign > 0:
        sectors = [(-hi, -lo) for lo, hi in sectors]
    minima = angular_minima(angles, readings, sectors, max_range) / TANK_LENGTH
    lo, hi = (-90.0, -30.0) if sign < 0 else (30.0, 90.0)
    angle = wall_angle(angles, readings, lo, hi, 4 * TANK_LENGTH)
    closing = 90.0 if angle is None or minima[2] < 0.5 else -sign * angle
    return np.append(minima, closing)


class WallFollowingEnv(TankTaskEnv):
    """Keep a wall on one side at a good distance (the ``000`` and ``002`` papers).

    ``gymnasium.make("tankarena/WallFollowing-v0", reward="graded")`` or ``WallFollowingEnv(WallFollowing())``.

    ## Action space
    ``Discrete(len(actions))``: by default the ``002`` paper's 8 (:func:`paper_actions`: seven turn rates at
    4 px/turn and straight back), each held ``turns_per_action`` turns.

    ## Observation space
    ``Box(0, max_range, (beams,), float32)``: the laser's readings in pixels, beams from left to right
    (181 over 180 degrees by default). :func:`wall_sectors` and :func:`arena.sensors.sector_minima` reduce them.

    ## Rewards
    The ``002`` paper's Table 4 (``reward="default"``, ``"plus"``, ``"graded"``; see :class:`WallFollowing`);
    -1 on every failure.

    ## Starting state
    A random point of the map's start areas (``room``: near its walls), heading random.

    ## Episode end
    Terminated on a failure: a collision, trapped, or the wall lost for ``lost_turns`` turns after it was found
    (``info["failure"]`` says which). Truncated after ``max_turns`` turns if set. A paper's "learned" criterion
    (so many turns without a failure) is the training loop's, ``brains.robot.LearnedCriterion``.

    ## Version history
    - v0: first version.
    """

    def __init__(self, settings: WallFollowing | None = None, render_mode: str | None = None,
                 **options: Any) -> None:
        settings = replace(settings or WallFollowing(), **options)
        super().__init__(settings, render_mode)
        self.task: WallFollowing = settings
        self.features = np.zeros(5)
        self._found = False
        self._lost = 0

    def _on_reset(self) -> None:
        self._found = False
        self._lost = 0

    def _observe(self) -> np.ndarray:
        observation = super()._observe()
        self.features = wall_sectors(self.laser.angles, self.readings, self.task.side, self.task.laser.max_range)
        return observation

    def _step_failure(self) -> str | None:
        side = self.features[2]
        if side < self.task.far:
            self._found = True
        if self._found and side >= self.task.lost_distance:
            self._lost += self.settings.turns_per_action
            if self._lost >= self.task.lost_turns:
                return "lost"
        else:
            self._lost = 0
        return None

    def _outcome(self, failure: str | None) -> tuple[float, bool]:
        if failure:
            return -1.0, False
        t = self.task
        front, other, side, side_front, _ = self.features
        if front < t.front_too_close or min(side, other, side_front) < t.too_close:
            return -1.0, False
        if t.reward == "default":
            return 0.0, False
        medium = t.close <= side < t.medium
        if t.reward == "plus":
            return (1.0 if medium else 0.0), False
        if medium:
            return 1.0, False
        return (0.5 if t.too_close <= side < t.close or t.medium <= side < t.far else 0.0), False

    def _info(self, failure: str | None, success: bool = False) -> dict[str, Any]:
        info = super()._info(failure, success)
        info["side_distance"] = float(self.features[2] * TANK_LENGTH)
        return info


class DoorTraversalEnv(TankTaskEnv):
    """Start in the shaded area and pass the door (the ``000`` paper's Fig. 3).

    ## Spaces
    As :class:`WallFollowingEnv`: discrete motions; the laser's readings.

    ## Rewards and episode end
    0 per step; -1 and terminated on a failure: a collision, trapped, or the door not passed within
    ``time_limit`` turns ("slow"). Terminated with ``info["success"]`` and ``success_reward`` (+1) once the
    centre is ``beyond`` px past the door's line (for time-before-failure learning any reward >= 0 is no
    failure: a success is a state that never fails).

    ## Version history
    - v0: first version.
    """

    def __init__(self, settings: DoorTraversal | None = None, render_mode: str | None = None,
                 **options: Any) -> None:
        settings = replace(settings or DoorTraversal(), **options)
        super().__init__(settings, render_mode)
        if self.map.door is None:
            raise ValueError(f"map {self.map.name!r} has no door; door traversal needs one (see arena.maps)")
        self.task: DoorTraversal = settings
        self._start_sign = 1.0

    def _on_reset(self) -> None:
        x, y, _ = self.position
        self._start_sign = math.copysign(1.0, door_side(self.map.door, x, y))  # type: ignore[arg-type]

    def _turn_success(self) -> bool:
        x, y, _ = self.position
        return -self._start_sign * door_side(self.map.door, x, y) > self.task.beyond  # type: ignore[arg-type]

    def _step_failure(self) -> str | None:
        return "slow" if self.turns >= self.task.time_limit and not self._turn_success() else None

    def _outcome(self, failure: str | None) -> tuple[float, bool]:
        if failure:
            return -1.0, False
        success = self._turn_success()
        return (self.task.success_reward if success else 0.0), success


class GoalSeekingEnv(TankTaskEnv):
    """Return trips between goals among obstacles (the ``001`` paper): A to B and back is one trial.

    ## Spaces
    Actions: ``Discrete(3)`` by default, keep the heading, turn left, turn right (:func:`steering_actions`).
    Observation: the laser's readings (72 beams all round by default) followed by the goal's bearing relative
    to the heading (radians, clockwise) and its distance (px).

    ## Rewards and episode end
    The step's progress towards the current goal in px (the ``001`` profit before scaling); -1 on a failure
    (the trial not done within ``time_limit`` turns). A collision stops the tank (the engine's obstacle rule)
    and is counted in ``info["collisions"]``; with ``collisions_fail=True`` it is a failure instead. Reaching a
    goal switches to the next one of ``route``; reaching the last terminates with ``info["success"]``.
    ``info["goal_sector"]`` is the goal's heading sector (0 dead ahead, clockwise, ``goal_sectors`` of them).

    ## Version history
    - v0: first version.
    """

    def __init__(self, settings: GoalSeeking | None = None, render_mode: str | None = None,
                 **options: Any) -> None:
        settings = replace(settings or GoalSeeking(), **options)
        super().__init__(settings, render_mode)
        self.task: GoalSeeking = settings
        missing = [g for g in settings.route if g not in self.map.goals]
        if missing:
            raise ValueError(f"map {self.map.name!r} has no goal {missing[0]!r}; its goals are "
                             f"{sorted(self.map.goals) or 'none'}")
        beams = settings.laser.beams
        high = np.append(np.full(beams, settings.laser.max_range), [math.pi, 10_000.0]).astype(np.float32)
        low = np.append(np.zeros(beams), [-math.pi, 0.0]).astype(np.float32)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self.leg = 1
        self._distance = 0.0
        self._progress = 0.0

    def _start(self) -> tuple[float, float, float]:
        x, y = self.map.goals[self.task.route[0]]
        return x, y, float(self.np_random.uniform(0, 360))

    def _on_reset(self) -> None:
        self.leg = 1
        self._distance = self.goal_distance()

    @property
    def goal(self) -> tuple[float, float]:
        """The current goal."""
        return self.map.goals[self.task.route[min(self.leg, len(self.task.route) - 1)]]

    def goal_distance(self) -> float:
        """Distance from the centre to the current goal."""
        x, y, _ = self.position
        return math.hypot(self.goal[0] - x, self.goal[1] - y)

    def goal_bearing(self) -> float:
        """The current goal's bearing from the heading, radians in [-pi, pi), clockwise."""
        x, y, heading = self.position
        return rules.normal_relative_angle(math.atan2(self.goal[0] - x, self.goal[1] - y) - heading)

    def goal_sector(self) -> int:
        """The goal's heading sector: 0 straight ahead, counting clockwise."""
        n = self.task.goal_sectors
        return int(((self.goal_bearing() + math.pi / n) % (2 * math.pi)) / (2 * math.pi / n)) % n

    def _turn_success(self) -> bool:
        if self.goal_distance() <= self.map.goal_radius:
            if self.leg >= len(self.task.route) - 1:
                return True
            self.leg += 1
            self._distance = self.goal_distance()
        return False

    def _observe(self) -> np.ndarray:
        readings = super()._observe()
        return np.append(readings, [self.goal_bearing(), self.goal_distance()]).astype(np.float32)

    def _step_failure(self) -> str | None:
        return "slow" if self.turns >= self.task.time_limit else None

    def _outcome(self, failure: str | None) -> tuple[float, bool]:
        done = self.leg >= len(self.task.route) - 1 and self.goal_distance() <= self.map.goal_radius
        distance = self.goal_distance()
        self._progress = self._distance - distance
        self._distance = distance
        if failure:
            return -1.0, False
        return self._progress, done

    def _info(self, failure: str | None, success: bool = False) -> dict[str, Any]:
        info = super()._info(failure, success)
        info["goal_sector"] = self.goal_sector()
        info["leg"] = self.leg
        return info


TASK_ENVS = {"tankarena/WallFollowing-v0": "envs.tasks:WallFollowingEnv",
             "tankarena/DoorTraversal-v0": "envs.tasks:DoorTraversalEnv",
             "tankarena/GoalSeeking-v0": "envs.tasks:GoalSeekingEnv"}
"""The Gymnasium ids of the tasks and their classes."""


def register() -> None:
    """Register the task environments with Gymnasium (done when this module is imported)."""
    for env_id, entry_point in TASK_ENVS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(env_id, entry_point=entry_point)


register()
