"""Training tabular learners on the robot-learning tasks: perception, state builders, the loop, the criteria.

A learner sees the task through three pieces: a *perception* turns the environment's laser readings into a
vector (8 inverted sector minima, all 181 inverted beams, the ``002`` paper's sectors and wall angle); a
*state builder* turns that vector into a table row (a fixed :class:`~brains.grid.GridStates`, a trained
:mod:`brains.som` map, or a :class:`~brains.fuzzy_art.FuzzyART` that starts empty and grows); a
:class:`~brains.tabular.TabularLearner` picks and learns the actions. Any perception goes with any state
builder and any update rule, so the ``000`` paper's "Naive Q(lambda) + Fuzzy ART" is ``Agent(SectorInputs(8),
ArtStates(...), TabularLearner(..., TraceSettings("naive")))``.

:func:`train` runs an agent online until a :class:`LearnedCriterion` holds (the papers' learning time) or a
turn budget is spent, and reports a :class:`LearningRun`; :func:`evaluate` runs the greedy policy.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from arena.sensors import sector_minima
from brains.fuzzy_art import FuzzyART, FuzzyArtSettings
from brains.grid import GridStates
from brains.som import SelfOrganisingMap
from brains.tabular import EpsilonSchedule, TabularLearner
from envs.tasks import TANK_LENGTH, TankTaskEnv, WallFollowingEnv


def inverted(readings: np.ndarray, scale: float = TANK_LENGTH / 2) -> np.ndarray:
    """Readings as proximities in (0, 1]: ``scale / max(d, scale)`` (1 at the tank's side, 0.09 at 200 px)."""
    return scale / np.maximum(readings, scale)


class Perception(Protocol):
    """Turns what the environment senses into the state builder's input vector."""

    def __call__(self, env: TankTaskEnv) -> np.ndarray:
        """The input vector for the environment's current readings."""
        ...


@dataclass(frozen=True, slots=True)
class SectorInputs:
    """The ``000`` paper's input: the fan in ``n_sectors`` equal sectors, each its lowest reading, inverted."""

    n_sectors: int = 8

    def __call__(self, env: TankTaskEnv) -> np.ndarray:
        return inverted(sector_minima(env.laser.angles, env.readings, self.n_sectors))


@dataclass(frozen=True, slots=True)
class BeamInputs:
    """Every beam's reading, inverted (the ``000`` paper's 181-beam door traversal)."""

    def __call__(self, env: TankTaskEnv) -> np.ndarray:
        return inverted(env.readings)


@dataclass(frozen=True, slots=True)
class WallInputs:
    """The ``002`` paper's inputs: front, far side, side and side-front minima (tank lengths) and wall angle."""

    def __call__(self, env: TankTaskEnv) -> np.ndarray:
        if not isinstance(env, WallFollowingEnv):
            raise TypeError("WallInputs reads the wall-following sectors: use it with WallFollowingEnv")
        return env.features


class StateBuilder(Protocol):
    """Turns an input vector into a table row."""

    @property
    def n_states(self) -> int:
        """States so far."""
        ...

    def state(self, inputs: np.ndarray) -> int:
        """The row of ``inputs`` (a growing builder may create it)."""
        ...


@dataclass
class GridBuilder:
    """A fixed grid as a state builder."""

    grid: GridStates

    @property
    def n_states(self) -> int:
        return self.grid.n_states

    def state(self, inputs: np.ndarray) -> int:
        return self.grid.index(inputs)


@dataclass
class SomStates:
    """A trained, fixed self-organising map as a state builder: the best-matching neuron is the state."""

    som: SelfOrganisingMap

    @property
    def n_states(self) -> int:
        return self.som.n_states

    def state(self, inputs: np.ndarray) -> int:
        return self.som.winner(inputs)


@dataclass
class ArtStates:
    """Fuzzy ART as a state builder: every input is learned, new situations become new states."""

    n_inputs: int
    settings: FuzzyArtSettings = field(default_factory=FuzzyArtSettings)
    art: FuzzyART = field(init=False)

    def __post_init__(self) -> None:
        self.art = FuzzyART(self.n_inputs, self.settings)

    @property
    def n_states(self) -> int:
        return self.art.n_categories

    def state(self, inputs: np.ndarray) -> int:
        return self.art.learn(inputs)


@dataclass
class Agent:
    """Perception, state builder and tabular learner, with the exploration schedule."""

    perception: Perception
    states: StateBuilder
    learner: TabularLearner
    schedule: EpsilonSchedule = field(default_factory=lambda: EpsilonSchedule.constant(0.0))

    def observe(self, env: TankTaskEnv) -> int:
        """The state the environment is in now."""
        return self.states.state(self.perception(env))


@dataclass(frozen=True, slots=True)
class LearnedCriterion:
    """When a task counts as learned, and how long to try.

    Learned when the tank has run ``turns_without_failure`` turns in a row without a failure (wall following:
    the ``002`` paper's 250 steps of its small room, longer here) or, if ``successes_in_a_row`` is set, when
    that many episodes in a row succeeded (door traversal). ``budget`` turns without it: not learned.
    """

    turns_without_failure: int | None = 2000
    successes_in_a_row: int | None = None
    budget: int = 200_000

    def __post_init__(self) -> None:
        if self.turns_without_failure is None and self.successes_in_a_row is None:
            raise ValueError("a learned criterion needs turns_without_failure or successes_in_a_row")
        if self.budget < 1:
            raise ValueError(f"the turn budget must be positive, not {self.budget}")


REWARD_WINDOW = 200
"""Decisions per window of :attr:`LearningRun.window_rewards` (the ``002`` paper averages over 200 steps)."""


@dataclass
class LearningRun:
    """What one training run measured."""

    learned: bool
    turns: int
    """Turns until the criterion held (the learning time), or the whole budget if it never did."""
    seconds: float
    """Simulated time of those turns."""
    decisions: int
    episodes: int
    failures: dict[str, int]
    states: int
    """States the state builder had at the end (Fuzzy ART: categories created)."""
    episode_turns: list[int]
    """Turns of each episode, in order (learning curves)."""
    outcomes: list[str]
    """How each episode ended: ``"success"``, a failure's name, ``"truncated"`` or ``"learned"``."""
    window_rewards: list[float]
    """Mean reward per decision over each window of :data:`REWARD_WINDOW` decisions (the ``002`` Fig. 8)."""

    def to_dict(self) -> dict[str, Any]:
        """JSON-able."""
        return {"learned": self.learned, "turns": self.turns, "seconds": self.seconds,
                "decisions": self.decisions, "episodes": self.episodes, "failures": self.failures,
                "states": self.states, "episode_turns": self.episode_turns, "outcomes": self.outcomes,
                "window_rewards": self.window_rewards}


def train(env: TankTaskEnv, agent: Agent, criterion: LearnedCriterion, seed: int) -> LearningRun:
    """Run the agent online (epsilon-greedy, learning every step) until ``criterion`` holds or the budget ends.

    After a failure the tank restarts at a new start; the streak of turns without failure carries over a
    success or a truncation. The learning time counts every turn since the start.
    """
    learner = agent.learner
    rng = np.random.default_rng(seed)
    env.reset(seed=int(rng.integers(2**63)))
    learner.rng = np.random.default_rng(rng.integers(2**63))
    decisions = episodes = streak = successes = 0
    failures: dict[str, int] = {}
    episode_turns: list[int] = []
    outcomes: list[str] = []
    window_rewards: list[float] = []
    window = 0.0
    start_turns = env.total_turns
    learned = False
    first = True
    while not learned and env.total_turns - start_turns < criterion.budget:
        if not first:
            env.reset()
        first = False
        episodes += 1
        learner.start_episode()
        state = agent.observe(env)
        learner.epsilon = agent.schedule.value(decisions)
        action = learner.act(state)
        while True:
            _, reward, terminated, truncated, info = env.step(action)
            decisions += 1
            window += reward
            if decisions % REWARD_WINDOW == 0:
                window_rewards.append(window / REWARD_WINDOW)
                window = 0.0
            next_state = agent.observe(env)
            learner.epsilon = agent.schedule.value(decisions)
            next_action = learner.act(next_state)
            failed = info["failure"] is not None
            learner.update(state, action, reward, next_state, next_action, terminated)
            streak = 0 if failed else streak + env.settings.turns_per_action
            if criterion.turns_without_failure is not None and streak >= criterion.turns_without_failure:
                learned = True
            if terminated or truncated or learned or env.total_turns - start_turns >= criterion.budget:
                break
            state, action = next_state, next_action
        episode_turns.append(env.turns)
        failure = info["failure"]
        if failure is not None:
            failures[failure] = failures.get(failure, 0) + 1
        outcomes.append(failure or ("success" if info["success"] else "learned" if learned else "truncated"))
        successes = successes + 1 if info["success"] else 0
        if criterion.successes_in_a_row is not None and successes >= criterion.successes_in_a_row:
            learned = True
    turns = env.total_turns - start_turns
    return LearningRun(learned, turns, env.settings.seconds(turns), decisions, episodes, failures,
                       agent.states.n_states, episode_turns, outcomes, window_rewards)


@dataclass
class Evaluation:
    """Greedy episodes after training."""

    episodes: int
    successes: int
    failures: dict[str, int]
    turns: list[int]

    @property
    def success_rate(self) -> float:
        """Share of episodes that succeeded (wall following: lasted ``max_turns`` without a failure)."""
        return self.successes / self.episodes if self.episodes else 0.0

    @property
    def collision_free(self) -> float:
        """Share of episodes without a collision."""
        return 1.0 - self.failures.get("collision", 0) / self.episodes if self.episodes else 0.0


def evaluate(env: TankTaskEnv, agent: Agent, episodes: int, max_turns: int, seed: int) -> Evaluation:
    """Run the greedy policy (no learning, no new states) for ``episodes`` episodes of at most ``max_turns``.

    Pass an environment without a shorter ``max_turns`` of its own (wall following succeeds by lasting).
    """
    failures: dict[str, int] = {}
    successes = 0
    lengths = []
    env.reset(seed=seed)
    for episode in range(episodes):
        if episode:
            env.reset()
        while True:
            inputs = agent.perception(env)
            state = _known_state(agent.states, inputs)
            action = agent.learner.greedy(state) if state is not None else 0
            _, _, terminated, truncated, info = env.step(action)
            if terminated or truncated or env.turns >= max_turns:
                break
        lengths.append(env.turns)
        if info["failure"] is not None:
            failures[info["failure"]] = failures.get(info["failure"], 0) + 1
        survived = info["failure"] is None and env.turns >= max_turns
        successes += bool(info["success"] or (survived and isinstance(env, WallFollowingEnv)))
    return Evaluation(episodes, successes, failures, lengths)


def _known_state(states: StateBuilder, inputs: np.ndarray) -> int | None:
    """The state of ``inputs`` without growing the builder (Fuzzy ART: the resonating or else closest category)."""
    if isinstance(states, ArtStates):
        return states.art.nearest(inputs)
    return states.state(inputs)
