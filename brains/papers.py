"""The robot-learning papers' experiments: conditions, repeated seeded runs, tables next to the papers' numbers.

Each :class:`Experiment` is a list of :class:`Condition` rows; a condition builds a fresh environment, agent and
learned criterion from a seed, and :func:`run_experiment` trains it ``repeats`` times (seeds ``seed``,
``seed + 1``, ...). Learning time is simulated time from the number of turns (``seconds_per_turn``).
``tankarena experiment NAME`` runs one (:func:`run`) and writes ``results.json``, ``table.md`` and ``plot.png``
(:func:`write_outputs`).
"""

from __future__ import annotations

import functools
import json
import math
import multiprocessing
import statistics
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

import numpy as np

from arena.maps import Map, StartArea, resolve_map
from arena.sensors import sector_minima
from bots.sandbox.confine import die_with_parent
from brains.assoc_memory import NavigatorSettings, ReactiveNavigator, navigator_actions, run_trials, unstable_trials
from brains.fuzzy_art import FuzzyArtSettings
from brains.grid import STUDY_320, STUDY_4096, GridStates
from brains.robot import (
    REWARD_WINDOW,
    Agent,
    ArtStates,
    BeamInputs,
    GridBuilder,
    LearnedCriterion,
    LearningRun,
    SectorInputs,
    SomStates,
    WallInputs,
    evaluate,
    train,
)
from brains.som import SelfOrganisingMap, SomSettings
from brains.stats import difference_interval, mann_whitney, mean_interval, wilson_interval
from brains.tabular import ALGORITHM_NAMES, EpsilonSchedule, TabularLearner, TraceSettings
from envs.tasks import (
    TANK_LENGTH,
    DoorTraversal,
    DoorTraversalEnv,
    GoalSeeking,
    GoalSeekingEnv,
    TankTaskEnv,
    WallFollowing,
    WallFollowingEnv,
    paper_actions,
)

PAPER_000 = TraceSettings("naive", learning_rate=0.288282, discount=0.9, trace_decay=0.869965)
"""The ``000`` paper's learning parameters (beta = 0.288282, gamma = 0.9, lambda = 0.869965)."""
ART_000 = FuzzyArtSettings(vigilance=0.9125, choice=1e-5, learning_rate=0.0025)
"""The ``000`` paper's Fuzzy ART parameters (alpha = 0.00001, beta = 0.0025, best rho = 0.9125)."""
SARSA_002 = TraceSettings("sarsa", learning_rate=0.2, discount=0.9, trace_decay=0.8)
"""SARSA(lambda) for the ``002`` paper (its best lambda, 0.8; alpha and gamma are not given there)."""
EXPLORATION = EpsilonSchedule(((0, 0.05), (3000, 0.01), (8000, 0.0)))
"""A decaying greedy threshold, piecewise over decisions as the ``002`` paper's."""
WALL_CRITERION = LearnedCriterion(turns_without_failure=2000, budget=150_000)
"""Wall following is learned after 2,000 turns (200 s) without a failure: about four laps of the room, over at
least four starts (:data:`WALL_TASK` ends an episode after 500 turns)."""
WALL_TASK = WallFollowing(max_turns=500)
"""Wall following in the room, each episode at most 500 turns, so that a learned policy has worked from several
starts."""
DOOR_CRITERION = LearnedCriterion(turns_without_failure=None, successes_in_a_row=10, budget=200_000)
"""Door traversal is learned after 10 traversals in a row from random starts."""

DOOR_GRID = GridStates(tuple((0.25,) for _ in range(8)))
"""A fixed grid for door traversal: each of the 8 inverted sector minima near (closer than 2 tank lengths) or
far, 256 states (the ``000`` paper's SOM had 221)."""

PAPER_CRITERION_002 = LearnedCriterion(turns_without_failure=500, budget=150_000)
"""The ``002`` paper's learned criterion: 250 steps (decisions, 500 turns here) without a failure."""
KINEMATICS_CRITERION = LearnedCriterion(turns_without_failure=1000, budget=200_000)
"""250 steps of 4 turns (:data:`PAPER_KINEMATICS_002`) without a failure."""
PAPER_TASK_002 = WallFollowing(max_turns=None)
"""The ``002`` paper's episodes: they last until a failure."""
PAPER_KINEMATICS_002 = replace(PAPER_TASK_002, actions=paper_actions(speed=1.0), turns_per_action=4,
                               seconds_per_turn=0.163 / 4)
"""The ``002`` robot's geometry in tank units: 0.3 m/s and 180 deg/s give a turning radius of 0.2 robot lengths
(a 0.45 m Pioneer); at 4 px/turn Robocode's top turn rate (7 deg/turn) gives 0.9 tank lengths, at 1 px/turn
(9.25 deg/turn) 0.17. Its step is 0.163 s (2,616 steps in 7:06) and 4 px (0.11 lengths): 4 turns of 1 px, 37
degrees at the top rate (the paper's 29)."""

Setup = tuple[TankTaskEnv, Agent, LearnedCriterion]
Progress = Callable[[int, int, str], None]
"""Told after each run: (runs done, runs in all, what the run did)."""


@dataclass(frozen=True)
class Condition:
    """One row of an experiment's table."""

    label: str
    build: Callable[[], Setup]
    paper: dict[str, str] = field(default_factory=dict)
    """The paper's numbers for this row, by column (``"time"``, ``"deviation"``, ``"states"``)."""
    x: float | None = None
    """Its position on the plot's x axis for sweeps (vigilance, lambda), None for bars."""
    group: str = ""
    """Sweeps: the curve the row belongs to."""
    key: str = ""
    """Rows with the same non-empty key are the same set-up in several experiments: each seed runs once."""


@dataclass(frozen=True)
class Claim:
    """One of a paper's ordering claims between two rows, tested on our runs."""

    text: str
    """The claim as the paper makes it."""
    first: str
    """The label of the row the paper finds faster (or as fast, for ``"similar"``)."""
    second: str
    kind: Literal["faster", "similar"] = "faster"
    """``"faster"``: one-sided U test that ``first`` learns in less time; ``"similar"``: two-sided, no
    difference expected."""


@dataclass(frozen=True)
class Report:
    """What an experiment produced: its markdown table, its data for ``results.json``, and its plot."""

    table: str
    data: dict[str, Any]
    draw: Callable[[Any], None]
    """Draws the plot on a matplotlib ``Axes``."""


@dataclass(frozen=True)
class Experiment:
    """A paper's comparison: rows of tabular-learner conditions, or a runner of its own."""

    name: str
    title: str
    paper: str
    conditions: Callable[[], list[Condition]] = list
    notes: str = ""
    x_label: str = ""
    plot_rewards: bool = False
    """Plot the mean reward per window of decisions against learning time (the ``002`` Fig. 8) instead."""
    success_label: str = "Greedy: 2,000 turns without failure"
    """What the greedy test after learning counts as a success (the table's column)."""
    runner: Callable[[Experiment, int, int, Progress | None, int], Report] | None = None
    """Runs the experiment itself (``repeats``, ``seed``, ``progress``, ``workers``) instead of training
    ``conditions``."""
    claims: tuple[Claim, ...] = ()
    """The paper's ordering claims, tested on the learning times."""


SOM_SAMPLES = 4000
"""Inputs the ``000`` paper's SOM is trained on: 8 inverted sector minima with a wall within 3 tank lengths."""


def wall_readings(samples: int = SOM_SAMPLES, seed: int = 0, near: float = 3.0) -> np.ndarray:
    """The 8 inverted sector minima of a tank driven at random in the room, kept when an obstacle or wall is
    within ``near`` tank lengths (the ``000`` paper's "readings collected when the robot was moved close to a
    wall"); the room's starts are near its walls and every failure restarts there."""
    rng = np.random.default_rng(seed)
    env = WallFollowingEnv(WallFollowing(max_turns=200))
    perception = SectorInputs(8)
    env.reset(seed=int(rng.integers(2**63)))
    kept: list[np.ndarray] = []
    while len(kept) < samples:
        _, _, terminated, truncated, _ = env.step(int(rng.integers(len(env.settings.actions))))
        if terminated or truncated:
            env.reset()
        if env.readings.min() < near * TANK_LENGTH:
            kept.append(perception(env))
    return np.array(kept)


@functools.cache
def wall_som(seed: int = 0) -> SelfOrganisingMap:
    """The fixed 220-neuron SOM (20 x 11) of the ``000`` paper, trained once per process on :func:`wall_readings`."""
    rng = np.random.default_rng(seed)
    som = SelfOrganisingMap(8, SomSettings(), rng)
    som.train(wall_readings(seed=seed))
    return som


def _wall_agent(settings: TraceSettings, states: str = "grid320", vigilance: float = 0.9125,
                coding: str = "complement", actions: int = 8) -> Callable[[WallFollowingEnv], Agent]:
    def make(env: WallFollowingEnv) -> Agent:
        n = len(env.settings.actions)
        learner = TabularLearner(n, settings)
        if states == "grid320":
            return Agent(WallInputs(), GridBuilder(STUDY_320), learner, EXPLORATION)
        if states == "grid4096":
            return Agent(SixSectors(), GridBuilder(STUDY_4096), learner, EXPLORATION)
        if states == "som":
            return Agent(SectorInputs(8), SomStates(wall_som()), learner, EXPLORATION)
        art = FuzzyArtSettings(vigilance=vigilance, choice=ART_000.choice, learning_rate=ART_000.learning_rate,
                               coding=coding)  # type: ignore[arg-type]
        return Agent(SectorInputs(8), ArtStates(8, art), learner, EXPLORATION)
    return make


@dataclass(frozen=True, slots=True)
class SixSectors:
    """The ``002`` paper's 4096-state input: six 30-degree sectors, each its minimum in tank lengths."""

    def __call__(self, env: TankTaskEnv) -> np.ndarray:
        return sector_minima(env.laser.angles, env.readings, 6) / TANK_LENGTH


def _wall(agent: Callable[[WallFollowingEnv], Agent], task: WallFollowing | None = None,
          criterion: LearnedCriterion = WALL_CRITERION) -> Callable[[], Setup]:
    def build() -> Setup:
        env = WallFollowingEnv(task or WALL_TASK)
        return env, agent(env), criterion
    return build


def _door(beams: int, states: str, coding: str = "complement") -> Callable[[], Setup]:
    def build() -> Setup:
        env = DoorTraversalEnv(DoorTraversal())
        learner = TabularLearner(len(env.settings.actions), PAPER_000)
        if states == "grid":
            return env, Agent(SectorInputs(8), GridBuilder(DOOR_GRID), learner, EXPLORATION), DOOR_CRITERION
        if states == "som":
            return env, Agent(SectorInputs(8), SomStates(wall_som()), learner, EXPLORATION), DOOR_CRITERION
        art = FuzzyArtSettings(vigilance=ART_000.vigilance, choice=ART_000.choice,
                               learning_rate=ART_000.learning_rate, coding=coding)  # type: ignore[arg-type]
        perception = SectorInputs(8) if beams == 8 else BeamInputs()
        return env, Agent(perception, ArtStates(beams, art), learner, EXPLORATION), DOOR_CRITERION
    return build


def _paper_settings(algorithm: str) -> TraceSettings:
    return TraceSettings(algorithm, learning_rate=PAPER_000.learning_rate,  # type: ignore[arg-type]
                         discount=PAPER_000.discount, trace_decay=PAPER_000.trace_decay)


def _table1() -> list[Condition]:
    paper = {"q-learning": ("00:29:37", "00:13:59"), "watkins": ("00:21:35", "00:12:32"),
             "naive": ("00:17:21", "00:08:21"), "tbf": ("00:16:39", "00:08:14")}
    rows = []
    for states, suffix in (("grid320", ""), ("som", ", SOM")):
        for algorithm, (time, deviation) in paper.items():
            rows.append(Condition(ALGORITHM_NAMES[algorithm] + suffix,
                                  _wall(_wall_agent(_paper_settings(algorithm), states)),
                                  {"time": time, "deviation": deviation}))
    return rows


def _table1_claims() -> tuple[Claim, ...]:
    claims = []
    for suffix in ("", ", SOM"):
        q, w, n, t = (ALGORITHM_NAMES[a] + suffix for a in ("q-learning", "watkins", "naive", "tbf"))
        claims += [Claim("Watkins' Q(lambda) is faster than Q-learning", w, q),
                   Claim("Naive Q(lambda) is faster than Watkins' Q(lambda)", n, w),
                   Claim("time before failure is faster than Q-learning", t, q),
                   Claim("time before failure is as fast as Naive Q(lambda)", t, n, "similar")]
    return tuple(claims)


def _table1_why() -> list[Condition]:
    """The cheapest readings of what the ``000`` paper leaves unstated, for time-before-failure against Q."""
    pessimistic = replace(_paper_settings("tbf"), initial_value=-math.exp(-1 / 50))
    traced = replace(_paper_settings("tbf"), tbf_traces=True)
    short = LearnedCriterion(turns_without_failure=500, budget=150_000)
    return [
        Condition("Time before failure, pessimistic start", _wall(_wall_agent(pessimistic))),
        Condition("Time before failure with traces", _wall(_wall_agent(traced))),
        Condition("Q-learning", _wall(_wall_agent(_paper_settings("q-learning")))),
        Condition("Naive Q(lambda)", _wall(_wall_agent(_paper_settings("naive")))),
        Condition("Time before failure with traces, 500-turn criterion", _wall(_wall_agent(traced), PAPER_TASK_002,
                                                                               short)),
        Condition("Q-learning, 500-turn criterion", _wall(_wall_agent(_paper_settings("q-learning")),
                                                         PAPER_TASK_002, short)),
        Condition("Time before failure, 500-turn criterion", _wall(_wall_agent(_paper_settings("tbf")),
                                                                  PAPER_TASK_002, short)),
        Condition("Naive Q(lambda), 500-turn criterion", _wall(_wall_agent(_paper_settings("naive")),
                                                              PAPER_TASK_002, short)),
        *[Condition(f"{label}, SOM", _wall(_wall_agent(settings, "som")))
          for label, settings in (("Time before failure with traces", traced),
                                  ("Q-learning", _paper_settings("q-learning")),
                                  ("Naive Q(lambda)", _paper_settings("naive")))],
    ]


def _fig2() -> list[Condition]:
    rows = []
    for coding, group in (("raw", "no CC"), ("complement", "CC")):
        for vigilance in (0.85, 0.875, 0.9, 0.9125, 0.925, 0.95):
            rows.append(Condition(f"rho {vigilance} {group}",
                                  _wall(_wall_agent(PAPER_000, "art", vigilance, coding)), x=vigilance,
                                  group=group))
    return rows


def _table2() -> list[Condition]:
    return [
        Condition("SOM, 8 sectors", _door(8, "som"), {"time": "01:36:53", "deviation": "00:57:55",
                                                      "states": "221"}),
        Condition("fixed grid, 8 sectors", _door(8, "grid")),
        Condition("Fuzzy ART, 8 sectors, no CC", _door(8, "art", "raw"),
                  {"time": "NA", "deviation": "NA", "states": "63.22"}),
        Condition("Fuzzy ART, 8 sectors, CC", _door(8, "art"),
                  {"time": "01:37:12", "deviation": "01:00:55", "states": "94.87"}),
        Condition("Fuzzy ART, 181 beams, no CC", _door(181, "art", "raw"),
                  {"time": "01:57:48", "deviation": "01:05:31", "states": "134.33"}),
        Condition("Fuzzy ART, 181 beams, CC", _door(181, "art"),
                  {"time": "00:39:56", "deviation": "00:23:20", "states": "82.87"}),
    ]


def _sarsa(**options: Any) -> TraceSettings:
    values = {"algorithm": "sarsa", "learning_rate": SARSA_002.learning_rate, "discount": SARSA_002.discount,
              "trace_decay": SARSA_002.trace_decay, **options}
    return TraceSettings(**values)


def _default_002(label: str, paper: dict[str, str], **options: Any) -> Condition:
    """The ``002`` paper's default set-up (SARSA(0.8), 320 states, 8 actions, {-1, 0}): one run per seed."""
    return Condition(label, _wall(_wall_agent(_sarsa())), paper, key="002-default", **options)


def _table1_002() -> list[Condition]:
    cave = replace(WALL_TASK, map="cave")
    return [_default_002("room", {"time": "7:06 (auto_lab)", "quality": "good"}),
            Condition("cave", _wall(_wall_agent(_sarsa()), cave), {"time": "9:13", "quality": "good"})]


def _table2_002() -> list[Condition]:
    return [_default_002("320 states (default)", {"time": "7:06"}),
            Condition("4096 states", _wall(_wall_agent(_sarsa(), "grid4096")), {"time": "6:30"})]


def _table3_002() -> list[Condition]:
    six = replace(WALL_TASK, actions=paper_actions(count=6))
    return [_default_002("8 actions (default)", {"time": "7:06", "steps": "2616"}),
            Condition("6 actions", _wall(_wall_agent(_sarsa()), six), {"time": "14:10", "steps": "5674"})]


def _table4_002() -> list[Condition]:
    rows = [_default_002("{-1, 0} (default)", {"time": "7:06"})]
    return rows + [Condition(label, _wall(_wall_agent(_sarsa()), replace(WALL_TASK, reward=reward)),  # type: ignore[arg-type]
                             {"time": time})
                   for label, reward, time in (("{-1, 0, +1}", "plus", "23:03"), ("{-1, 0, 0.5, 1}", "graded", "9:13"))]


def _fig8_002() -> list[Condition]:
    return [_default_002(f"lambda {lam}", {}, x=lam, group="SARSA(lambda)") if lam == SARSA_002.trace_decay else
            Condition(f"lambda {lam}", _wall(_wall_agent(_sarsa(trace_decay=lam))), x=lam, group="SARSA(lambda)")
            for lam in (0.1, 0.3, 0.5, 0.7, 0.8, 0.9)]


def _one_start() -> Map:
    """The room with a single start, 60 px from its west wall heading north (the wall on the left), as the
    ``002`` paper resets its robot "to the start point"."""
    room = resolve_map("room")
    return replace(room, starts=(StartArea(60.0, 200.0, 60.0, 200.0),), start_headings=(0.0, 0.0))


def _criterion_002() -> list[Condition]:
    """The ``002`` set-ups under its own learned criterion: 250 steps without a failure, endless episodes."""
    def row(label: str, paper: dict[str, str], task: WallFollowing = PAPER_TASK_002, states: str = "grid320",
            **options: Any) -> Condition:
        return Condition(label, _wall(_wall_agent(_sarsa(**options), states), task, PAPER_CRITERION_002), paper)

    return [row("default (SARSA 0.8, 8 actions)", {"time": "7:06", "steps": "2616"}),
            row("6 actions", {"time": "14:10", "steps": "5674"},
                replace(PAPER_TASK_002, actions=paper_actions(count=6))),
            row("cave", {"time": "9:13"}, replace(PAPER_TASK_002, map="cave")),
            row("one start point", {"time": "7:06", "steps": "2616"}, replace(PAPER_TASK_002, map=_one_start())),
            row("4096 states", {"time": "6:30"}, states="grid4096"),
            row("{-1, 0, +1}", {"time": "23:03"}, replace(PAPER_TASK_002, reward="plus")),
            row("{-1, 0, 0.5, 1}", {"time": "9:13"}, replace(PAPER_TASK_002, reward="graded")),
            *[row(f"lambda {lam}", {}, trace_decay=lam) for lam in (0.1, 0.5, 0.9)],
            Condition("paper's kinematics, 8 actions", _wall(_wall_agent(_sarsa()), PAPER_KINEMATICS_002,
                                                             KINEMATICS_CRITERION), {"time": "7:06", "steps": "2616"}),
            Condition("paper's kinematics, 6 actions",
                      _wall(_wall_agent(_sarsa()), replace(PAPER_KINEMATICS_002, actions=paper_actions(1.0, 6)),
                            KINEMATICS_CRITERION), {"time": "14:10", "steps": "5674"})]


def clock(seconds: float) -> str:
    """``hh:mm:ss``, as the ``000`` paper writes its times."""
    total = round(seconds)
    return f"{total // 3600:02d}:{total % 3600 // 60:02d}:{total % 60:02d}"


@dataclass
class ConditionResult:
    """All repeats of one condition."""

    condition: Condition
    runs: list[LearningRun]
    greedy_success: list[float]
    greedy_collision_free: list[float]

    @property
    def learned(self) -> list[LearningRun]:
        return [r for r in self.runs if r.learned]

    def summary(self) -> dict[str, Any]:
        """Mean and deviation of the learning time over the runs that learned, states, learned share."""
        times = [r.seconds for r in self.learned]
        return {"label": self.condition.label, "learned": len(self.learned), "runs": len(self.runs),
                "mean_seconds": statistics.fmean(times) if times else None,
                "std_seconds": statistics.stdev(times) if len(times) > 1 else None,
                "median_seconds": statistics.median(times) if times else None,
                "mean_interval": mean_interval(times),
                "mean_turns": statistics.fmean([r.turns for r in self.learned]) if times else None,
                "mean_decisions": statistics.fmean([r.decisions for r in self.learned]) if times else None,
                "mean_states": statistics.fmean([r.states for r in self.runs]),
                "greedy_success": statistics.fmean(self.greedy_success) if self.greedy_success else None,
                "greedy_collision_free": (statistics.fmean(self.greedy_collision_free)
                                          if self.greedy_collision_free else None),
                "x": self.condition.x, "group": self.condition.group, "paper": self.condition.paper}


RunOutcome = tuple[LearningRun, float | None, float | None]
"""A run, and if it learned the greedy test's success and collision-free shares."""

_CACHE: dict[tuple[str, int], RunOutcome] = {}
"""Runs of keyed conditions by (key, seed), so that a set-up shared by several experiments runs once."""
_JOBS: list[Condition] = []
"""The conditions of the experiment being run; forked workers inherit them (their builders are closures)."""


def _run_one(condition: Condition, seed: int, test_seed: int) -> RunOutcome:
    env, agent, criterion = condition.build()
    run = train(env, agent, criterion, seed)
    if not run.learned:
        return run, None, None
    episodes, turns = (20, 1500) if isinstance(env, DoorTraversalEnv) else (5, 2000)
    test_env = type(env)(replace(env.settings, max_turns=None))
    outcome = evaluate(test_env, agent, episodes, turns, test_seed)
    return run, outcome.success_rate, outcome.collision_free


def _run_job(index: int, seed: int, test_seed: int) -> RunOutcome:
    return _run_one(_JOBS[index], seed, test_seed)


def run_experiment(experiment: Experiment, repeats: int, seed: int, progress: Progress | None = None,
                   workers: int = 1) -> list[ConditionResult]:
    """Train every condition ``repeats`` times (seeds ``seed + repeat``); after each run that learned, test the
    greedy policy. ``workers`` > 1 runs the repeats in that many forked processes."""
    conditions = experiment.conditions()
    jobs = [(i, repeat) for i in range(len(conditions)) for repeat in range(repeats)]
    outcomes: dict[tuple[int, int], RunOutcome] = {}
    todo = []
    for i, repeat in jobs:
        key = (conditions[i].key, seed + repeat)
        if conditions[i].key and key in _CACHE:
            outcomes[(i, repeat)] = _CACHE[key]
        else:
            todo.append((i, repeat))
    done = len(jobs) - len(todo)

    def finished(i: int, repeat: int, outcome: RunOutcome) -> None:
        nonlocal done
        outcomes[(i, repeat)] = outcome
        if conditions[i].key:
            _CACHE[(conditions[i].key, seed + repeat)] = outcome
        done += 1
        if progress is not None:
            run = outcome[0]
            progress(done, len(jobs), f"{conditions[i].label} #{repeat + 1}: "
                     f"{'learned' if run.learned else 'not learned'} in {clock(run.seconds)} ({run.turns} turns, "
                     f"{run.states} states)")

    if workers > 1 and len(todo) > 1:
        _JOBS[:] = conditions
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"),
                                 initializer=die_with_parent) as pool:
            futures = {pool.submit(_run_job, i, seed + repeat, seed + 10_000 + repeat): (i, repeat)
                       for i, repeat in todo}
            for future in as_completed(futures):
                finished(*futures[future], future.result())
    else:
        for i, repeat in todo:
            finished(i, repeat, _run_one(conditions[i], seed + repeat, seed + 10_000 + repeat))
    results = []
    for i, condition in enumerate(conditions):
        mine = [outcomes[(i, repeat)] for repeat in range(repeats)]
        results.append(ConditionResult(condition, [m[0] for m in mine], [m[1] for m in mine if m[1] is not None],
                                       [m[2] for m in mine if m[2] is not None]))
    return results


def _interval(values: tuple[float, float] | None, format: Callable[[float], str] = clock) -> str:
    return f"[{format(values[0])}, {format(values[1])}]" if values is not None else "-"


def table(experiment: Experiment, results: list[ConditionResult], seconds_per_turn: float = 0.1) -> str:
    """A markdown table: our learning time (mean with its 95% interval, deviation, median), learned share with
    its 95% interval, decisions and states, the paper's numbers; then the paper's claims, tested."""
    paper_columns = list(dict.fromkeys(k for r in results for k in r.condition.paper))
    head = ["Condition", "Learned [95% CI]", "Learning time [95% CI]", "SD", "Median", "Steps", "States",
            "Greedy: ok / no collision", *[f"Paper: {c}" for c in paper_columns]]
    lines = [f"**{experiment.paper}: {experiment.title}**", "", "| " + " | ".join(head) + " |",
             "|" + "---|" * len(head)]
    for result in results:
        s = result.summary()
        low, high = wilson_interval(s["learned"], s["runs"])
        mean = clock(s["mean_seconds"]) if s["mean_seconds"] is not None else "NA"
        std = clock(s["std_seconds"]) if s["std_seconds"] is not None else "NA"
        median = clock(s["median_seconds"]) if s["median_seconds"] is not None else "NA"
        decisions = f"{s['mean_decisions']:.0f}" if s["mean_decisions"] is not None else "NA"
        greedy = (f"{100 * s['greedy_success']:.0f}% / {100 * s['greedy_collision_free']:.0f}%"
                  if s["greedy_success"] is not None else "-")
        cells = [s["label"], f"{s['learned']}/{s['runs']} [{100 * low:.0f}%, {100 * high:.0f}%]",
                 f"{mean} {_interval(s['mean_interval'])}", std, median, decisions, f"{s['mean_states']:.1f}",
                 greedy, *[result.condition.paper.get(c, "") for c in paper_columns]]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append(f"Learning time: simulated time to the learned criterion ({seconds_per_turn} s per turn unless a "
                 "row says otherwise), mean over the runs that learned, with a 95% percentile-bootstrap interval "
                 "of that mean; SD their standard deviation; learned share with Wilson's 95% interval; steps: "
                 "decisions until learned (the 002 paper's steps). Greedy: the learned policy without exploration "
                 f"or learning from new random starts, ok = {experiment.success_label.removeprefix('Greedy: ')} "
                 "(wall following: 5 runs of 2,000 turns; doors: 20 starts), averaged over the runs that learned. "
                 + experiment.notes)
    claims = claim_rows(experiment, results)
    if claims:
        lines += ["", "| Paper's claim | Test | p | Difference of means [95% CI] | Verdict |", "|---|---|---|---|---|"]
        lines += ["| " + " | ".join([c["claim"], c["test"], f"{c['p']:.3f}", c["difference"], c["verdict"]]) + " |"
                  for c in claims]
        lines += ["", "Tests on the learning time of every run: a run that never learned counts as its whole "
                  "budget (it ranks slowest). 'faster': one-sided Mann-Whitney U (normal approximation, tie "
                  "correction), supported at p < 0.05, contradicted when the opposite one-sided test has "
                  "p < 0.05; 'as fast': two-sided U test, consistent when p >= 0.05. Difference: first minus "
                  "second, bootstrap 95% interval (minutes)."]
    return "\n".join(lines) + "\n"


def claim_rows(experiment: Experiment, results: list[ConditionResult]) -> list[dict[str, Any]]:
    """Each of the experiment's claims tested: the test, p, the difference of means and a verdict."""
    by_label = {r.condition.label: r for r in results}
    rows = []
    for claim in experiment.claims:
        if claim.first not in by_label or claim.second not in by_label:
            continue
        a = [run.seconds for run in by_label[claim.first].runs]
        b = [run.seconds for run in by_label[claim.second].runs]
        minutes = difference_interval([v / 60 for v in a], [v / 60 for v in b])
        difference = (f"{(statistics.fmean(a) - statistics.fmean(b)) / 60:+.1f} min "
                      + (f"[{minutes[0]:+.1f}, {minutes[1]:+.1f}]" if minutes is not None else ""))
        if claim.kind == "faster":
            p = mann_whitney(a, b, "less").p
            reverse = mann_whitney(a, b, "greater").p
            verdict = ("supported" if p < 0.05 else f"contradicted: slower (p = {reverse:.3f})" if reverse < 0.05
                       else "not shown")
            test = f"U one-sided, n = {len(a)}, {len(b)}"
        else:
            p = mann_whitney(a, b, "two-sided").p
            verdict = "consistent (no difference found)" if p >= 0.05 else (
                "contradicted: faster" if statistics.median(a) < statistics.median(b) else "contradicted: slower")
            test = f"U two-sided, n = {len(a)}, {len(b)}"
        rows.append({"claim": f"{claim.text} ({claim.first} vs {claim.second})", "test": test, "p": p,
                     "difference": difference, "verdict": verdict})
    return rows


def run(experiment: Experiment, repeats: int, seed: int, progress: Progress | None = None,
        workers: int = 1) -> Report:
    """Run an experiment and report its table, data and plot."""
    if experiment.runner is not None:
        return experiment.runner(experiment, repeats, seed, progress, workers)
    results = run_experiment(experiment, repeats, seed, progress, workers)
    data = {"experiment": experiment.name, "paper": experiment.paper, "repeats": repeats, "seed": seed,
            "conditions": [{**r.summary(), "runs": [run.to_dict() for run in r.runs],
                            "greedy_runs": r.greedy_success, "greedy_collision_free_runs": r.greedy_collision_free}
                           for r in results],
            "claims": claim_rows(experiment, results)}
    return _report(experiment, results, data)


def _report(experiment: Experiment, results: list[ConditionResult], data: dict[str, Any]) -> Report:
    draw = _plot_rewards if experiment.plot_rewards else _plot_times
    return Report(table(experiment, results), data, lambda ax: draw(experiment, results, ax))


def rerender(experiment: Experiment, data: dict[str, Any]) -> Report:
    """The table and plot again from a ``results.json`` that :func:`run` wrote (no training); a file from before
    the greedy shares were kept per run stands each condition's mean in for its runs."""
    by_label = {c.label: c for c in experiment.conditions()}
    results = []
    for row in data["conditions"]:
        runs = [LearningRun(**run) for run in row["runs"]]
        greedy = row.get("greedy_runs", [row["greedy_success"]] if row["greedy_success"] is not None else [])
        safe = row.get("greedy_collision_free_runs",
                       [row["greedy_collision_free"]] if row["greedy_collision_free"] is not None else [])
        condition = by_label.get(row["label"], Condition(row["label"], lambda: None, row.get("paper", {}),  # type: ignore[arg-type,return-value]
                                                         row.get("x"), row.get("group", "")))
        results.append(ConditionResult(condition, runs, greedy, safe))
    return _report(experiment, results, {**data, "claims": claim_rows(experiment, results)})


def write_outputs(experiment: Experiment, report: Report, out: Path) -> list[Path]:
    """``results.json``, ``table.md`` and ``plot.png`` in ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "results.json", out / "table.md", out / "plot.png"]
    paths[0].write_text(json.dumps(report.data, indent=1) + "\n")
    paths[1].write_text(report.table)
    fig, ax = plt.subplots(figsize=(7, 4))
    report.draw(ax)
    ax.set_title(f"{experiment.paper}: {experiment.title}", fontsize=9)
    fig.tight_layout()
    fig.savefig(paths[2], dpi=100)
    plt.close(fig)
    return paths


def _plot_times(experiment: Experiment, results: list[ConditionResult], ax: Any) -> None:
    """Learning time (minutes, mean and its 95% interval) per condition: bars, or curves over ``x`` for sweeps."""
    summaries = [r.summary() for r in results]
    minutes = [(s["mean_seconds"] or math.nan) / 60 for s in summaries]
    bounds = [s["mean_interval"] or (s["mean_seconds"] or math.nan,) * 2 for s in summaries]
    errors = np.array([[m - b[0] / 60, b[1] / 60 - m] for m, b in zip(minutes, bounds, strict=True)]).T
    if all(s["x"] is not None for s in summaries):
        for group in dict.fromkeys(s["group"] for s in summaries):
            rows = [i for i, s in enumerate(summaries) if s["group"] == group]
            ax.errorbar([summaries[i]["x"] for i in rows], [minutes[i] for i in rows],
                        yerr=errors[:, rows], marker="o", capsize=3, label=group)
        ax.set_xlabel(experiment.x_label)
        ax.legend()
    else:
        ax.bar(range(len(summaries)), minutes, yerr=errors, capsize=4, color="#4a6fa5")
        ax.set_xticks(range(len(summaries)), [s["label"] for s in summaries], rotation=15, ha="right",
                      fontsize=8)
    ax.set_ylabel("learning time (simulated minutes, mean, 95% CI)")


def _plot_rewards(experiment: Experiment, results: list[ConditionResult], ax: Any) -> None:
    """Mean reward per decision over windows of 200 decisions, averaged over the runs, per condition."""
    for result in results:
        windows = [run.window_rewards for run in result.runs if run.window_rewards]
        if not windows:
            continue
        length = min(len(w) for w in windows)
        ax.plot(np.arange(1, length + 1) * REWARD_WINDOW, np.mean([w[:length] for w in windows], axis=0),
                label=result.condition.label)
    ax.set_xlabel("decisions (until the first run learned)")
    ax.set_ylabel(f"mean reward per decision (windows of {REWARD_WINDOW})")
    ax.legend(fontsize=8)


DISTURBANCE_NOISE = 4.0
"""The ``001`` experiment's disturbance after 15 trials: laser noise (px, standard deviation)."""

ROUTES_001 = (("A", "B", "A"), ("C", "D", "C"), ("A", "D", "A"))
"""Three return trips across the ``field`` map (the paper's solid, dashed and dotted curves)."""


FIG3_TRIALS = 15
"""Trials before the ``001`` disturbance, and again after it."""


def _increments(actions: list[int]) -> list[float]:
    """The ``001`` experience increment per trial, ``100 (1 - N_n / N_0)`` percent, from each trial's actions."""
    return [100.0 * (1.0 - a / actions[0]) for a in actions]


def _each_job(job: Callable[..., dict[str, Any]], jobs: list[tuple[Any, ...]], workers: int,
              finished: Callable[[dict[str, Any]], None]) -> None:
    """``job(*args)`` for each of ``jobs``, in ``workers`` forked processes if more than one; ``finished`` gets each
    result as it comes."""
    if workers > 1:
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork"),
                                 initializer=die_with_parent) as pool:
            for future in as_completed([pool.submit(job, *args) for args in jobs]):
                finished(future.result())
    else:
        for args in jobs:
            finished(job(*args))


def _fig3_job(route: tuple[str, ...], repeat: int, seed: int) -> dict[str, Any]:
    """One ``001`` repeat on one route: 15 trials from scratch, then 15 with a noisy laser."""
    task = GoalSeeking(actions=navigator_actions(), route=route)
    env = GoalSeekingEnv(task)
    navigator = ReactiveNavigator(env)
    first = run_trials(env, navigator, FIG3_TRIALS, seed=seed + repeat)
    disturbed = GoalSeekingEnv(replace(task, laser=replace(task.laser, noise=DISTURBANCE_NOISE)))
    runs = first + run_trials(disturbed, navigator, FIG3_TRIALS, seed=seed + 1000 + repeat)
    return {"route": "-".join(route), "repeat": repeat, "actions": [t.actions for t in runs],
            "completed": [t.completed for t in runs], "categories": [t.categories for t in runs],
            "resets": [t.resets for t in runs]}


def _fig3_001(experiment: Experiment, repeats: int, seed: int, progress: Progress | None,
              workers: int = 1) -> Report:
    """Experience increment over repeated trials from scratch, then after a disturbance (a noisy laser)."""
    trials = after = FIG3_TRIALS
    jobs = [(route, repeat) for route in ROUTES_001 for repeat in range(repeats)]
    rows: list[dict[str, Any]] = []

    def finished(row: dict[str, Any]) -> None:
        rows.append(row)
        if progress is not None:
            curve = _increments(row["actions"])
            progress(len(rows), len(jobs),
                     f"{row['route']} #{row['repeat'] + 1}: first trial {row['actions'][0]} actions, steady "
                     f"{statistics.fmean(curve[trials - 5:trials]):.0f}%, after the disturbance "
                     f"{curve[trials]:.0f}% then {statistics.fmean(curve[-5:]):.0f}%; categories "
                     f"{row['categories'][trials - 1]} then {row['categories'][-1]}")

    _each_job(_fig3_job, [(route, repeat, seed) for route, repeat in jobs], workers, finished)
    rows.sort(key=lambda r: (ROUTES_001.index(tuple(r["route"].split("-"))), r["repeat"]))
    curves: dict[str, list[list[float]]] = {}
    for row in rows:
        curves.setdefault(row["route"], []).append(_increments(row["actions"]))
    head = ["Route", "N0 (actions)", "Trial 2", "Trial 5", "Steady (trials 11-15)", "First after disturbance",
            "Steady after (26-30)", "Categories before", "after", "Stuck trials"]
    lines = [f"**{experiment.paper}: {experiment.title}**", "", "| " + " | ".join(head) + " |",
             "|" + "---|" * len(head)]
    for label, runs in curves.items():
        median = np.median(runs, axis=0)
        mine = [r for r in rows if r["route"] == label]
        stuck = sum(not done for r in mine for done in r["completed"])
        cells = [label, f"{statistics.median(r['actions'][0] for r in mine):.0f}", f"{median[1]:.0f}%",
                 f"{median[4]:.0f}%", f"{np.median(median[10:15]):.0f}%", f"{median[15]:.0f}%",
                 f"{np.median(median[-5:]):.0f}%",
                 f"{statistics.fmean(r['categories'][trials - 1] for r in mine):.1f}",
                 f"{statistics.fmean(r['categories'][-1] for r in mine):.1f}",
                 f"{stuck} of {len(mine) * (trials + after)}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", f"Medians over {repeats} repeats (categories: means). Experience increment: 100 (1 - N_n / N_0) %, "
              f"N_n the actions of trial n. Disturbance after trial 15: the laser gets Gaussian noise of "
              f"{DISTURBANCE_NOISE:g} px. Stuck: trials not done in 6,000 turns (oscillating in front of an "
              "obstacle, the paper's Fig. 4). " + experiment.notes]
    lines += ["", "| Route | Steady gain, trials 11-15 [95% CI] | Claim: a positive steady level | Gain after the "
              "disturbance, trials 26-30 [95% CI] | Claim: recovers (26-30 above trial 16) |", "|---|---|---|---|---|"]
    claims = []
    for label, runs in curves.items():
        before = [statistics.fmean(c[10:15]) for c in runs]
        later = [statistics.fmean(c[-5:]) for c in runs]
        first_after = [c[trials] for c in runs]
        low_high = mean_interval(before)
        later_interval = mean_interval(later)
        positive = "supported" if low_high is not None and low_high[0] > 0 else "not shown"
        recovery = mann_whitney(later, first_after, "greater").p
        claims.append({"route": label, "steady": statistics.fmean(before), "steady_interval": low_high,
                       "after": statistics.fmean(later), "after_interval": later_interval, "recovery_p": recovery})
        lines.append(f"| {label} | {statistics.fmean(before):.0f}% {_interval(low_high, '{:.0f}%'.format)} | "
                     f"{positive} | {statistics.fmean(later):.0f}% {_interval(later_interval, '{:.0f}%'.format)} | "
                     f"{'supported' if recovery < 0.05 else 'not shown'} (one-sided U, p = {recovery:.3f}) |")
    lines += ["", "Means over the repeats with 95% bootstrap intervals; positive steady level: the interval's lower "
              "end above 0."]

    def draw(ax: Any) -> None:
        for label, runs in curves.items():
            ax.plot(range(1, trials + after + 1), np.median(runs, axis=0), marker=".", label=label)
        ax.axvline(trials + 0.5, color="grey", linestyle=":")
        ax.set_xlabel("trial")
        ax.set_ylabel("experience increment, median (%)")
        ax.legend()

    data = {"experiment": experiment.name, "paper": experiment.paper, "repeats": repeats, "seed": seed,
            "runs": rows, "claims": claims}
    return Report("\n".join(lines) + "\n", data, draw)


LEARNING_SPEEDS_001 = (0.03, 0.1, 0.3)
"""The ``001`` learning speeds eta tried (the paper gives none; ours is 0.1)."""


def _eta_job(route: tuple[str, ...], repeat: int, seed: int, eta: float) -> dict[str, Any]:
    """One ``001`` repeat at learning speed ``eta``: 15 trials from scratch (the seeds of :func:`_fig3_job`)."""
    env = GoalSeekingEnv(GoalSeeking(actions=navigator_actions(), route=route))
    settings = replace(NavigatorSettings(), learning_speed=eta)
    runs = run_trials(env, ReactiveNavigator(env, settings), FIG3_TRIALS, seed=seed + repeat)
    return {"route": "-".join(route), "repeat": repeat, "eta": eta, "actions": [t.actions for t in runs],
            "completed": [t.completed for t in runs], "categories": [t.categories for t in runs]}


def _eta_001(experiment: Experiment, repeats: int, seed: int, progress: Progress | None,
             workers: int = 1) -> Report:
    """The ``001`` paper's "the larger eta the larger X": the unstable part of the experience curve per eta."""
    jobs = [(route, repeat, eta) for eta in LEARNING_SPEEDS_001 for route in ROUTES_001 for repeat in range(repeats)]
    rows: list[dict[str, Any]] = []

    def finished(row: dict[str, Any]) -> None:
        curve = _increments(row["actions"])
        row["unstable"] = unstable_trials(curve)
        row["steady"] = statistics.fmean(curve[-5:])
        rows.append(row)
        if progress is not None:
            progress(len(rows), len(jobs), f"eta {row['eta']} {row['route']} #{row['repeat'] + 1}: first trial "
                     f"{row['actions'][0]} actions, X = {row['unstable']} trials, steady {row['steady']:.0f}%")

    _each_job(_eta_job, [(route, repeat, seed, eta) for route, repeat, eta in jobs], workers, finished)
    rows.sort(key=lambda r: (r["eta"], ROUTES_001.index(tuple(r["route"].split("-"))), r["repeat"]))
    by_eta = {eta: [r for r in rows if r["eta"] == eta] for eta in LEARNING_SPEEDS_001}
    head = ["eta", "Runs", "N0 (actions), median", "Unstable part X (trials) [95% CI]", "X, median",
            "Steady gain, trials 11-15 [95% CI]", "Categories after 15", "Stuck trials"]
    lines = [f"**{experiment.paper}: {experiment.title}**", "", "| " + " | ".join(head) + " |",
             "|" + "---|" * len(head)]
    for eta, mine in by_eta.items():
        unstable = [r["unstable"] for r in mine]
        steady = [r["steady"] for r in mine]
        stuck = sum(not done for r in mine for done in r["completed"])
        lines.append("| " + " | ".join([
            f"{eta:g}", str(len(mine)), f"{statistics.median(r['actions'][0] for r in mine):.0f}",
            f"{statistics.fmean(unstable):.1f} {_interval(mean_interval(unstable), '{:.1f}'.format)}",
            f"{statistics.median(unstable):g}",
            f"{statistics.fmean(steady):.0f}% {_interval(mean_interval(steady), '{:.0f}%'.format)}",
            f"{statistics.fmean(r['categories'][-1] for r in mine):.1f}",
            f"{stuck} of {len(mine) * FIG3_TRIALS}"]) + " |")
    lines += ["", f"Every route of 001-fig3 ({', '.join('-'.join(r) for r in ROUTES_001)}), {repeats} repeats each, "
              "pooled; the seeds of 001-fig3, so eta 0.1 repeats its first 15 trials. Unstable part X: the trials "
              "before the experience increment enters, for good, the band of 10 percentage points round its "
              "steady level (the median of trials 11-15); 15 when trial 15 is outside it. Means with 95% "
              "bootstrap intervals. " + experiment.notes, "",
              "| Paper's claim | Test | p | Verdict |", "|---|---|---|---|"]
    claims = []
    for small, large in ((0.03, 0.1), (0.1, 0.3), (0.03, 0.3)):
        a = [r["unstable"] for r in by_eta[large]]
        b = [r["unstable"] for r in by_eta[small]]
        p = mann_whitney(a, b, "greater").p
        reverse = mann_whitney(a, b, "less").p
        verdict = ("supported" if p < 0.05 else f"contradicted: smaller (p = {reverse:.3f})" if reverse < 0.05
                   else "not shown")
        claims.append({"claim": f"eta {large:g} has a larger X than eta {small:g}", "p": p, "verdict": verdict})
        lines.append(f"| the larger eta, the larger X (eta {large:g} against {small:g}) | U one-sided, n = {len(a)}, "
                     f"{len(b)} | {p:.3f} | {verdict} |")

    def draw(ax: Any) -> None:
        for eta, mine in by_eta.items():
            curves = [_increments(r["actions"]) for r in mine]
            ax.plot(range(1, FIG3_TRIALS + 1), np.median(curves, axis=0), marker=".", label=f"eta {eta:g}")
        ax.set_xlabel("trial")
        ax.set_ylabel("experience increment, median over routes and repeats (%)")
        ax.legend()

    data = {"experiment": experiment.name, "paper": experiment.paper, "repeats": repeats, "seed": seed,
            "runs": rows, "claims": claims}
    return Report("\n".join(lines) + "\n", data, draw)


def _lambda_claims(label: str, lambdas: tuple[float, ...] = (0.1, 0.3, 0.5, 0.7, 0.8, 0.9)) -> tuple[Claim, ...]:
    """The ``002`` Fig. 8: lambda 0.1 learns fastest, 0.5 slowest."""
    fastest = [Claim("lambda 0.1 learns fastest", label.format(0.1), label.format(lam))
               for lam in lambdas if lam != 0.1]
    slowest = [Claim("lambda 0.5 learns slowest", label.format(lam), label.format(0.5)) for lam in lambdas
               if lam not in (0.1, 0.5)]
    return tuple(fastest + slowest)


EXPERIMENTS: dict[str, Experiment] = {
    e.name: e for e in (
        Experiment("000-table1", "Wall following with a fixed state grid: learning time per algorithm",
                   "000 Table 1", _table1,
                   "Rows without 'SOM': the 002 paper's 320 hand-made states; ', SOM': the 000 paper's fixed "
                   "grid, a 220-neuron SOM (20 x 11) trained on 8 inverted sector minima read near the room's walls.",
                   claims=_table1_claims()),
        Experiment("000-table1-why", "Wall following, fixed grid: readings of what the 000 paper leaves open",
                   "000 Table 1 (checks)", _table1_why,
                   "Pessimistic start: every new cell of time-before-failure starts at -exp(-1/50) (fails at "
                   "once) instead of 0 (never fails). With traces: naive Q(lambda)'s traces (lambda 0.869965) "
                   "added to time-before-failure learning (TraceSettings.tbf_traces). 500-turn "
                   "criterion: learned after 250 decisions without a "
                   "failure and endless episodes (the 002 paper's criterion) instead of 2,000 turns. ', SOM': "
                   "on the 220-neuron SOM of 000-table1 instead of the 320 hand-made states.",
                   claims=(Claim("traced time before failure is faster than Q-learning",
                                 "Time before failure with traces", "Q-learning"),
                           Claim("traced time before failure is as fast as Naive Q(lambda)",
                                 "Time before failure with traces", "Naive Q(lambda)", "similar"),
                           Claim("time before failure is faster than Q-learning (500-turn criterion)",
                                 "Time before failure, 500-turn criterion", "Q-learning, 500-turn criterion"),
                           Claim("time before failure is as fast as Naive Q(lambda) (500-turn criterion)",
                                 "Time before failure, 500-turn criterion", "Naive Q(lambda), 500-turn criterion",
                                 "similar"),
                           Claim("traced time before failure is faster than Q-learning (500-turn criterion)",
                                 "Time before failure with traces, 500-turn criterion",
                                 "Q-learning, 500-turn criterion"),
                           Claim("traced time before failure is as fast as Naive Q(lambda) (500-turn criterion)",
                                 "Time before failure with traces, 500-turn criterion",
                                 "Naive Q(lambda), 500-turn criterion", "similar"),
                           Claim("traced time before failure is faster than plain (500-turn criterion)",
                                 "Time before failure with traces, 500-turn criterion",
                                 "Time before failure, 500-turn criterion"),
                           Claim("traced time before failure is faster than Q-learning (SOM)",
                                 "Time before failure with traces, SOM", "Q-learning, SOM"),
                           Claim("traced time before failure is as fast as Naive Q(lambda) (SOM)",
                                 "Time before failure with traces, SOM", "Naive Q(lambda), SOM", "similar"))),
        Experiment("000-fig2", "Wall following, Naive Q(lambda) + Fuzzy ART: learning time against vigilance",
                   "000 Fig. 2", _fig2, "No CC: the inputs as they are (raw); normalised inputs (a / |a|) lose the "
                   "distance to the wall and never learned. Paper: valid range about [0.900, 0.950], best about "
                   "0.9125; complement coding helps away from the best vigilance.", "vigilance",
                   claims=(Claim("complement coding does not change the time at the best vigilance",
                                 "rho 0.9125 CC", "rho 0.9125 no CC", "similar"),
                           *[Claim("complement coding helps away from the best vigilance", f"rho {rho} CC",
                                   f"rho {rho} no CC") for rho in (0.85, 0.875, 0.925, 0.95)])),
        Experiment("000-table2", "Door traversal, Naive Q(lambda): fixed grid against Fuzzy ART",
                   "000 Table 2", _table2, "Learned: 10 traversals in a row. SOM: the wall-following SOM of "
                   "000-table1 (the paper used the same one); fixed grid: 8 sectors near/far, 256 states.",
                   success_label="Greedy: doors passed",
                   claims=(Claim("181 beams with CC learn faster than 8 sectors with CC", "Fuzzy ART, 181 beams, CC",
                                 "Fuzzy ART, 8 sectors, CC"),
                           Claim("8 sectors: Fuzzy ART with CC is equivalent to the SOM", "Fuzzy ART, 8 sectors, CC",
                                 "SOM, 8 sectors", "similar"),
                           Claim("181 beams: CC learns faster than no CC", "Fuzzy ART, 181 beams, CC",
                                 "Fuzzy ART, 181 beams, no CC"))),
        Experiment("001-fig3", "Goal seeking, Fuzzy ART + associative memory: experience over trials",
                   "001 Fig. 3", notes="Paper: after an unstable start (X) the increment settles at a steady "
                   "level (Y); again after a disturbance, with more perceptual categories.", runner=_fig3_001),
        Experiment("001-eta", "Goal seeking: the unstable part of the experience curve against the learning "
                   "speed eta", "001 (checks)", notes="Paper: the size of the unstable part X strongly depends on "
                   "eta; the larger eta, the larger X.", runner=_eta_001),
        Experiment("002-table1", "Wall following, SARSA(lambda): the room against the irregular cave",
                   "002 Table 1", _table1_002, claims=(Claim("the room is learned faster than the cave", "room",
                                                             "cave"),)),
        Experiment("002-table2", "Wall following, SARSA(lambda): state space size", "002 Table 2", _table2_002,
                   claims=(Claim("4096 states learn about as fast as 320 (6:30 against 7:06)", "4096 states",
                                 "320 states (default)", "similar"),)),
        Experiment("002-table3", "Wall following, SARSA(lambda): action set", "002 Table 3", _table3_002,
                   claims=(Claim("8 actions learn faster than 6", "8 actions (default)", "6 actions"),)),
        Experiment("002-table4", "Wall following, SARSA(lambda): reward function", "002 Table 4", _table4_002,
                   claims=(Claim("{-1, 0} learns faster than {-1, 0, +1}", "{-1, 0} (default)", "{-1, 0, +1}"),
                           Claim("{-1, 0, 0.5, 1} learns faster than {-1, 0, +1}", "{-1, 0, 0.5, 1}",
                                 "{-1, 0, +1}"),
                           Claim("{-1, 0} learns faster than {-1, 0, 0.5, 1}", "{-1, 0} (default)",
                                 "{-1, 0, 0.5, 1}"))),
        Experiment("002-fig8", "Wall following, SARSA(lambda): the effect of lambda", "002 Fig. 8",
                   _fig8_002, "Paper: lambda 0.1 learned fastest and 0.5 slowest (average reward).", "lambda",
                   plot_rewards=True, claims=_lambda_claims("lambda {}")),
        Experiment("002-criterion", "Wall following, SARSA(lambda), under the 002 paper's own learned criterion",
                   "002 (checks)", _criterion_002, "Learned: 250 decisions (500 turns, 50 s) without a failure; "
                   "episodes last until a failure (the paper's Section II.A.5), instead of 2,000 turns and "
                   "500-turn episodes. Paper's kinematics: 1 px/turn, 4 turns a step, 0.041 s a turn (its turning "
                   "radius and step in robot lengths, its 0.163 s step; see PAPER_KINEMATICS_002), learned "
                   "after 250 steps (1,000 turns) without a failure.",
                   claims=(Claim("8 actions learn faster than 6", "default (SARSA 0.8, 8 actions)", "6 actions"),
                           Claim("the room is learned faster than the cave", "default (SARSA 0.8, 8 actions)",
                                 "cave"),
                           Claim("{-1, 0} learns faster than {-1, 0, +1}", "default (SARSA 0.8, 8 actions)",
                                 "{-1, 0, +1}"),
                           Claim("8 actions learn faster than 6 (the paper's kinematics)",
                                 "paper's kinematics, 8 actions", "paper's kinematics, 6 actions"),
                           *_lambda_claims("lambda {}", (0.1, 0.5, 0.9)))),
    )
}
"""The experiments ``tankarena experiment`` runs, by name."""
