"""The ``001`` paper's self-supervised reactive navigator: Fuzzy ART, a neural associative memory, a verifier.

Each decision: the laser's seven overlapping groups give 14 signals (minima and rates of change,
:class:`arena.sensors.SonarGroups`); Fuzzy ART names the scene category (without learning); the goal's heading
falls into one of 24 sectors. Every action ``k`` is excited by ``w_ik`` (from the scene category ``i``) plus
``w_jk`` (from the goal sector ``j``). The most excited action goes to the *verifier*, which resets it if an
obstacle lies closer than ``safety_distance`` in the direction the action would take the tank. A reset makes the
situation *important*: only then does Fuzzy ART learn the scene (and grow), and ``w_ik`` is punished by ``eta``;
the next most excited action is tried; when every action is reset the *emergency stop* turns the tank on the
spot towards the freer side. An executed action's weight ``w_jk`` moves by ``eta * P``, ``P`` in [-1, 1] its
profit (how far it turned the tank towards the goal, :meth:`ReactiveNavigator.learn`). Each weight vector stays
in [0, 1] and is renormalised to unit euclidean length after every change.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from arena.sensors import SonarGroups
from brains.fuzzy_art import FuzzyART, FuzzyArtSettings
from envs.tasks import GoalSeekingEnv, Motion


@dataclass(frozen=True, slots=True)
class NavigatorSettings:
    """Parameters of a :class:`ReactiveNavigator`."""

    learning_speed: float = 0.1
    """eta in [0, 1]: the punishment of a reset and the scale of the profit's reinforcement."""
    safety_distance: float = 45.0
    """The verifier resets an action if an obstacle is closer than this (px) where it leads."""
    verifier_cone: float = 40.0
    """Degrees of the cone, centred on the direction an action leads, that the verifier watches."""
    lookahead: int = 10
    """Turns ahead the verifier looks: an action leads the heading ``turn_rate * lookahead`` degrees round."""
    side_clearance: float = 30.0
    """It also resets every forward action while anything in the front half is closer than this (px): the
    tank's square box reaches 25.5 px from its centre at the corners."""
    art: FuzzyArtSettings = field(default_factory=lambda: FuzzyArtSettings(vigilance=0.85, learning_rate=0.1))
    """The scene partitioner (complement coded, as in the paper)."""
    goal_sectors: int = 24
    """Sectors of goal heading."""
    emergency_turn: float = 10.0
    """Degrees per turn of the emergency stop's turn on the spot."""

    def __post_init__(self) -> None:
        if not 0 < self.learning_speed <= 1:
            raise ValueError(f"the learning speed eta must be in (0, 1], not {self.learning_speed}")
        if not self.safety_distance > 0:
            raise ValueError(f"the safety distance must be positive, not {self.safety_distance}")


def _normalised(vector: np.ndarray) -> np.ndarray:
    clipped = np.clip(vector, 0.0, 1.0)
    norm = float(np.linalg.norm(clipped))
    return clipped / norm if norm > 0 else np.full_like(vector, 1.0 / math.sqrt(len(vector)))


class AssociativeMemory:
    """Weights from scene categories and goal sectors to actions, each vector of unit length."""

    def __init__(self, n_actions: int, n_sectors: int, learning_speed: float) -> None:
        self.n_actions = n_actions
        self.learning_speed = learning_speed
        self.uniform = np.full(n_actions, 1.0 / math.sqrt(n_actions))
        self.scene: list[np.ndarray] = []
        """``w_i`` per scene category."""
        self.goal = np.tile(self.uniform, (n_sectors, 1))
        """``w_j`` per goal sector, one row each."""

    def excitation(self, category: int | None, sector: int) -> np.ndarray:
        """Each action's excitation: ``w_ik + w_jk`` (no scene term for an uncoded scene)."""
        scene = self.scene[category] if category is not None and category < len(self.scene) else 0.0
        return self.goal[sector] + scene

    def punish(self, category: int, action: int) -> None:
        """A reset: ``w_ik -= eta``, then renormalise ``w_i``."""
        while len(self.scene) <= category:
            self.scene.append(self.uniform.copy())
        w = self.scene[category].copy()
        w[action] -= self.learning_speed
        self.scene[category] = _normalised(w)

    def reinforce(self, sector: int, action: int, profit: float) -> None:
        """An executed action: ``w_jk += eta * P``, then renormalise ``w_j``."""
        w = self.goal[sector].copy()
        w[action] += self.learning_speed * profit
        self.goal[sector] = _normalised(w)


class ReactiveNavigator:
    """The whole ``001`` system, driving a :class:`envs.tasks.GoalSeekingEnv` one decision at a time.

    The environment's first actions are the steering commands the associator chooses from; two more on-the-spot
    turns (left, right) are the emergency stop's (:func:`navigator_actions` makes such a set).
    """

    def __init__(self, env: GoalSeekingEnv, settings: NavigatorSettings | None = None) -> None:
        self.settings = settings or NavigatorSettings()
        actions = env.settings.actions
        if len(actions) < 3 or actions[-2].velocity != 0 or actions[-1].velocity != 0:
            raise ValueError("the navigator needs steering actions followed by two turns on the spot "
                             "(left, right): use GoalSeeking(actions=navigator_actions())")
        self.n_steering = len(actions) - 2
        self.groups = SonarGroups(env.laser.angles, env.settings.laser.max_range)
        self.art = FuzzyART(14, self.settings.art)
        self.memory = AssociativeMemory(self.n_steering, self.settings.goal_sectors, self.settings.learning_speed)
        self.resets = 0
        self.emergency_stops = 0
        self._signals = np.zeros(14)
        self._sector = 0
        self._turning: int | None = None
        self._bearing = 0.0
        self._leg = 0

    def start_trial(self) -> None:
        """A new trial: the rates of change start afresh."""
        self.groups.reset()
        self._turning = None

    def leads_to(self, env: GoalSeekingEnv, action: int) -> float:
        """The direction (degrees from the heading) action ``action`` leads the tank to in ``lookahead`` turns."""
        return env.settings.actions[action].turn_rate * self.settings.lookahead

    def feasible(self, env: GoalSeekingEnv, action: int) -> bool:
        """The verifier: no obstacle closer than ``safety_distance`` in the cone the action leads into."""
        direction = self.leads_to(env, action)
        half = self.settings.verifier_cone / 2
        offsets = (env.laser.angles - direction + 180.0) % 360.0 - 180.0
        cone = env.readings[np.abs(offsets) <= half]
        if len(cone) and float(cone.min()) < self.settings.safety_distance:
            return False
        front = env.readings[np.abs(env.laser.angles) <= 90.0]
        return not len(front) or float(front.min()) >= self.settings.side_clearance

    def decide(self, env: GoalSeekingEnv) -> int:
        """The action for the environment's current readings (learning from resets on the way)."""
        self._signals = self.groups.update(env.readings)
        self._bearing, self._leg = env.goal_bearing(), env.leg
        self._sector = env.goal_sector() * self.settings.goal_sectors // env.task.goal_sectors
        category = self.art.classify(self._signals)
        excitation = self.memory.excitation(category, self._sector)
        important = False
        for action in np.argsort(-excitation, kind="stable"):
            if self.feasible(env, int(action)):
                self._turning = None
                return int(action)
            self.resets += 1
            if not important:  # an important situation: the partitioner learns it (and may grow)
                category = self.art.learn(self._signals)
                important = True
            self.memory.punish(category, int(action))  # type: ignore[arg-type]
        self.emergency_stops += 1
        return self._emergency(env)

    def _emergency(self, env: GoalSeekingEnv) -> int:
        """Stop and turn on the spot towards the side with more room, the same way until the way is free."""
        if self._turning is None:
            angles, readings = env.laser.angles, env.readings
            left = readings[(angles < 0) & (angles > -180)].mean()
            right = readings[(angles > 0) & (angles < 180)].mean()
            self._turning = len(env.settings.actions) - (2 if left >= right else 1)
        return self._turning

    def learn(self, env: GoalSeekingEnv, action: int) -> None:
        """Reinforce the executed steering action by its profit: how much it turned the tank towards the goal.

        ``P = (|b| - |b'|) / t`` clipped to [-1, 1], ``b`` and ``b'`` the goal's bearing before and after, ``t``
        the largest steering turn of a step. (Progress in distance would hardly tell the three commands apart:
        a turn of a few degrees costs almost none.) Nothing is learned on the step a goal is reached.
        """
        if action >= self.n_steering or env.leg != self._leg:
            return
        turn = max(abs(m.turn_rate) for m in env.settings.actions[: self.n_steering]) * env.settings.turns_per_action
        change = math.degrees(abs(self._bearing) - abs(env.goal_bearing()))
        profit = max(-1.0, min(1.0, change / turn)) if turn > 0 else 0.0
        self.memory.reinforce(self._sector, action, profit)


def navigator_actions(speed: float = 4.0, turn: float = 3.0, emergency_turn: float = 10.0) -> tuple[Motion, ...]:
    """The ``001`` paper's three steering commands, then the emergency stop's turns on the spot."""
    return (Motion(speed, 0.0, "keep"), Motion(speed, -turn, "left"), Motion(speed, turn, "right"),
            Motion(0.0, -emergency_turn, "stop, turn left"), Motion(0.0, emergency_turn, "stop, turn right"))


@dataclass
class Trial:
    """One return trip."""

    actions: int
    completed: bool
    failure: str | None
    categories: int
    resets: int


def run_trials(env: GoalSeekingEnv, navigator: ReactiveNavigator, trials: int, seed: int | None = None) -> list[Trial]:
    """Drive ``trials`` return trips, learning all along; the experience measure comes from their actions."""
    out = []
    for number in range(trials):
        env.reset(seed=seed if number == 0 else None)
        navigator.start_trial()
        actions = 0
        resets_before = navigator.resets
        while True:
            action = navigator.decide(env)
            _, _, terminated, truncated, info = env.step(action)
            actions += 1
            if info["failure"] is None:
                navigator.learn(env, action)
            if terminated or truncated:
                break
        out.append(Trial(actions, bool(info["success"]), info["failure"], navigator.art.n_categories,
                         navigator.resets - resets_before))
    return out


def experience(trials: list[Trial]) -> list[float]:
    """The ``001`` paper's relative increment of experience per trial: ``100 (1 - N_n / N_0)`` percent."""
    if not trials:
        return []
    first = trials[0].actions
    return [100.0 * (1.0 - t.actions / first) for t in trials]


def unstable_trials(increments: list[float], steady: int = 5, band: float = 10.0) -> int:
    """The ``001`` paper's unstable part X, in trials: those before the experience increment enters, for good,
    the band of ``band`` percentage points round its steady level (the median of the last ``steady`` trials).
    All of them when the last trial is outside it."""
    level = float(np.median(increments[-steady:]))
    inside = [abs(value - level) <= band for value in increments]
    settled = len(inside)
    while settled > 0 and inside[settled - 1]:
        settled -= 1
    return settled

