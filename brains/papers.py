"""The robot-learning papers' experiments: conditions, repeated seeded runs, tables next to the papers' numbers.

Each :class:`Experiment` is a list of :class:`Condition` rows; a condition builds a fresh environment, agent and
learned criterion from a seed, and :func:`run_experiment` trains it ``repeats`` times (seeds ``seed``,
``seed + 1``, ...). Learning time is simulated time from the number of turns (``seconds_per_turn``).
``tankarena experiment NAME`` runs one (:func:`run`) and writes ``results.json``, ``table.md`` and ``plot.png``
(:func:`write_outputs`).
"""

from __future__ import annotations

import json
import math
import statistics
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from arena.sensors import sector_minima
from brains.assoc_memory import ReactiveNavigator, navigator_actions, run_trials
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
    WallInputs,
    evaluate,
    train,
)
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

Setup = tuple[TankTaskEnv, Agent, LearnedCriterion]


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
    runner: Callable[[Experiment, int, int, Callable[[str], None] | None], Report] | None = None
    """Runs the experiment itself (``repeats``, ``seed``, ``progress``) instead of training ``conditions``."""


def _wall_agent(settings: TraceSettings, states: str = "grid320", vigilance: float = 0.9125,
                coding: str = "complement", actions: int = 8) -> Callable[[WallFollowingEnv], Agent]:
    def make(env: WallFollowingEnv) -> Agent:
        n = len(env.settings.actions)
        learner = TabularLearner(n, settings)
        if states == "grid320":
            return Agent(WallInputs(), GridBuilder(STUDY_320), learner, EXPLORATION)
        if states == "grid4096":
            return Agent(SixSectors(), GridBuilder(STUDY_4096), learner, EXPLORATION)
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
        art = FuzzyArtSettings(vigilance=ART_000.vigilance, choice=ART_000.choice,
                               learning_rate=ART_000.learning_rate, coding=coding)  # type: ignore[arg-type]
        perception = SectorInputs(8) if beams == 8 else BeamInputs()
        return env, Agent(perception, ArtStates(beams, art), learner, EXPLORATION), DOOR_CRITERION
    return build


def _table1() -> list[Condition]:
    paper = {"q-learning": ("00:29:37", "00:13:59"), "watkins": ("00:21:35", "00:12:32"),
             "naive": ("00:17:21", "00:08:21"), "tbf": ("00:16:39", "00:08:14")}
    rows = []
    for algorithm, (time, deviation) in paper.items():
        settings = TraceSettings(algorithm, learning_rate=PAPER_000.learning_rate,  # type: ignore[arg-type]
                                 discount=PAPER_000.discount, trace_decay=PAPER_000.trace_decay)
        rows.append(Condition(ALGORITHM_NAMES[algorithm], _wall(_wall_agent(settings)),
                              {"time": time, "deviation": deviation}))
    return rows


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
        Condition("fixed grid, 8 sectors", _door(8, "grid"), {"time": "01:36:53", "deviation": "00:57:55",
                                                              "states": "221 (SOM)"}),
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


def _table1_002() -> list[Condition]:
    cave = replace(WALL_TASK, map="cave")
    return [Condition("room", _wall(_wall_agent(_sarsa())), {"time": "7:06 (auto_lab)", "quality": "good"}),
            Condition("cave", _wall(_wall_agent(_sarsa()), cave), {"time": "9:13", "quality": "good"})]


def _table2_002() -> list[Condition]:
    return [Condition("320 states (default)", _wall(_wall_agent(_sarsa())), {"time": "7:06"}),
            Condition("4096 states", _wall(_wall_agent(_sarsa(), "grid4096")), {"time": "6:30"})]


def _table3_002() -> list[Condition]:
    six = replace(WALL_TASK, actions=paper_actions(count=6))
    return [Condition("8 actions (default)", _wall(_wall_agent(_sarsa())), {"time": "7:06", "steps": "2616"}),
            Condition("6 actions", _wall(_wall_agent(_sarsa()), six), {"time": "14:10", "steps": "5674"})]


def _table4_002() -> list[Condition]:
    return [Condition(f"{label}", _wall(_wall_agent(_sarsa()), replace(WALL_TASK, reward=reward)),  # type: ignore[arg-type]
                      {"time": time})
            for label, reward, time in (("{-1, 0} (default)", "default", "7:06"),
                                        ("{-1, 0, +1}", "plus", "23:03"),
                                        ("{-1, 0, 0.5, 1}", "graded", "9:13"))]


def _fig8_002() -> list[Condition]:
    return [Condition(f"lambda {lam}", _wall(_wall_agent(_sarsa(trace_decay=lam))), x=lam, group="SARSA(lambda)")
            for lam in (0.1, 0.3, 0.5, 0.7, 0.8, 0.9)]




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
                "mean_turns": statistics.fmean([r.turns for r in self.learned]) if times else None,
                "mean_states": statistics.fmean([r.states for r in self.runs]),
                "greedy_success": statistics.fmean(self.greedy_success) if self.greedy_success else None,
                "greedy_collision_free": (statistics.fmean(self.greedy_collision_free)
                                          if self.greedy_collision_free else None),
                "x": self.condition.x, "group": self.condition.group, "paper": self.condition.paper}


def run_experiment(experiment: Experiment, repeats: int, seed: int,
                   progress: Callable[[str], None] | None = None) -> list[ConditionResult]:
    """Train every condition ``repeats`` times; after each run that learned, test the greedy policy."""
    results = []
    for condition in experiment.conditions():
        runs, greedy, safe = [], [], []
        for repeat in range(repeats):
            env, agent, criterion = condition.build()
            run = train(env, agent, criterion, seed + repeat)
            runs.append(run)
            if run.learned:
                episodes, turns = (20, 1500) if isinstance(env, DoorTraversalEnv) else (5, 2000)
                test_env = type(env)(replace(env.settings, max_turns=None))
                outcome = evaluate(test_env, agent, episodes, turns, seed + 10_000 + repeat)
                greedy.append(outcome.success_rate)
                safe.append(outcome.collision_free)
            if progress is not None:
                progress(f"{condition.label} #{repeat + 1}: {'learned' if run.learned else 'not learned'} in "
                         f"{clock(run.seconds)} ({run.turns} turns, {run.states} states)")
        results.append(ConditionResult(condition, runs, greedy, safe))
    return results


def table(experiment: Experiment, results: list[ConditionResult], seconds_per_turn: float = 0.1) -> str:
    """A markdown table: our learning time (mean and deviation), learned share and states, the paper's."""
    paper_columns = list(dict.fromkeys(k for r in results for k in r.condition.paper))
    head = ["Condition", "Learning time", "Std. deviation", "Median", "Learned", "States", experiment.success_label,
            "without collision",
            *[f"Paper: {c}" for c in paper_columns]]
    lines = [f"**{experiment.paper}: {experiment.title}**", "", "| " + " | ".join(head) + " |",
             "|" + "---|" * len(head)]
    for result in results:
        s = result.summary()
        mean = clock(s["mean_seconds"]) if s["mean_seconds"] is not None else "NA"
        std = clock(s["std_seconds"]) if s["std_seconds"] is not None else "NA"
        median = clock(s["median_seconds"]) if s["median_seconds"] is not None else "NA"
        success = f"{100 * s['greedy_success']:.0f}%" if s["greedy_success"] is not None else "-"
        safe = f"{100 * s['greedy_collision_free']:.0f}%" if s["greedy_collision_free"] is not None else "-"
        cells = [s["label"], mean, std, median, f"{s['learned']}/{s['runs']}", f"{s['mean_states']:.1f}", success, safe,
                 *[result.condition.paper.get(c, "") for c in paper_columns]]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append(f"Learning time: simulated time to the learned criterion ({seconds_per_turn} s per turn), mean "
                 "over the runs that learned. Greedy: the learned policy without exploration or learning from new "
                 "random starts (wall following: 5 runs of 2,000 turns; doors: 20 starts), averaged over the runs "
                 "that learned. " + experiment.notes)
    return "\n".join(lines) + "\n"


def run(experiment: Experiment, repeats: int, seed: int, progress: Callable[[str], None] | None = None) -> Report:
    """Run an experiment and report its table, data and plot."""
    if experiment.runner is not None:
        return experiment.runner(experiment, repeats, seed, progress)
    results = run_experiment(experiment, repeats, seed, progress)
    data = {"experiment": experiment.name, "paper": experiment.paper, "repeats": repeats, "seed": seed,
            "conditions": [{**r.summary(), "runs": [run.to_dict() for run in r.runs]} for r in results]}
    draw = _plot_rewards if experiment.plot_rewards else _plot_times
    return Report(table(experiment, results), data, lambda ax: draw(experiment, results, ax))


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
    """Learning time (minutes, mean and deviation) per condition: bars, or curves over ``x`` for sweeps."""
    summaries = [r.summary() for r in results]
    minutes = [(s["mean_seconds"] or math.nan) / 60 for s in summaries]
    errors = [(s["std_seconds"] or 0.0) / 60 for s in summaries]
    if all(s["x"] is not None for s in summaries):
        for group in dict.fromkeys(s["group"] for s in summaries):
            rows = [i for i, s in enumerate(summaries) if s["group"] == group]
            ax.errorbar([summaries[i]["x"] for i in rows], [minutes[i] for i in rows],
                        yerr=[errors[i] for i in rows], marker="o", capsize=3, label=group)
        ax.set_xlabel(experiment.x_label)
        ax.legend()
    else:
        ax.bar(range(len(summaries)), minutes, yerr=errors, capsize=4, color="#4a6fa5")
        ax.set_xticks(range(len(summaries)), [s["label"] for s in summaries], rotation=15, ha="right",
                      fontsize=8)
    ax.set_ylabel("learning time (simulated minutes)")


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


def _fig3_001(experiment: Experiment, repeats: int, seed: int, progress: Callable[[str], None] | None) -> Report:
    """Experience increment over repeated trials from scratch, then after a disturbance (a noisy laser)."""
    trials, after = 15, 15
    curves: dict[str, list[list[float]]] = {}
    rows = []
    for route in ROUTES_001:
        label = "-".join(route)
        for repeat in range(repeats):
            env = GoalSeekingEnv(GoalSeeking(actions=navigator_actions(), route=route))
            navigator = ReactiveNavigator(env)
            first = run_trials(env, navigator, trials, seed=seed + repeat)
            task = GoalSeeking(actions=navigator_actions(), route=route)
            disturbed = GoalSeekingEnv(replace(task, laser=replace(task.laser, noise=DISTURBANCE_NOISE)))
            second = run_trials(disturbed, navigator, after, seed=seed + 1000 + repeat)
            runs = first + second
            curve = [100.0 * (1.0 - t.actions / first[0].actions) for t in runs]
            curves.setdefault(label, []).append(curve)
            rows.append({"route": label, "repeat": repeat, "actions": [t.actions for t in runs],
                         "completed": [t.completed for t in runs], "categories": [t.categories for t in runs],
                         "resets": [t.resets for t in runs]})
            if progress is not None:
                progress(f"{label} #{repeat + 1}: first trial {first[0].actions} actions, steady "
                         f"{statistics.fmean(curve[trials - 5:trials]):.0f}%, after the disturbance "
                         f"{curve[trials]:.0f}% then {statistics.fmean(curve[-5:]):.0f}%; categories "
                         f"{first[-1].categories} then {second[-1].categories}")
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

    def draw(ax: Any) -> None:
        for label, runs in curves.items():
            ax.plot(range(1, trials + after + 1), np.median(runs, axis=0), marker=".", label=label)
        ax.axvline(trials + 0.5, color="grey", linestyle=":")
        ax.set_xlabel("trial")
        ax.set_ylabel("experience increment, median (%)")
        ax.legend()

    data = {"experiment": experiment.name, "paper": experiment.paper, "repeats": repeats, "seed": seed,
            "runs": rows}
    return Report("\n".join(lines) + "\n", data, draw)


EXPERIMENTS: dict[str, Experiment] = {
    e.name: e for e in (
        Experiment("000-table1", "Wall following with a fixed state grid: learning time per algorithm",
                   "000 Table 1", _table1,
                   "Fixed grid: the 002 paper's 320 hand-made states (the 000 paper used a 220-neuron SOM)."),
        Experiment("000-fig2", "Wall following, Naive Q(lambda) + Fuzzy ART: learning time against vigilance",
                   "000 Fig. 2", _fig2, "No CC: the inputs as they are (raw); normalised inputs (a / |a|) lose the "
                   "distance to the wall and never learned. Paper: valid range about [0.900, 0.950], best about "
                   "0.9125; complement coding helps away from the best vigilance.", "vigilance"),
        Experiment("000-table2", "Door traversal, Naive Q(lambda): fixed grid against Fuzzy ART",
                   "000 Table 2", _table2, "Learned: 10 traversals in a row; the paper's fixed states are a SOM.",
                   success_label="Greedy: doors passed"),
        Experiment("001-fig3", "Goal seeking, Fuzzy ART + associative memory: experience over trials",
                   "001 Fig. 3", notes="Paper: after an unstable start (X) the increment settles at a steady "
                   "level (Y); again after a disturbance, with more perceptual categories.", runner=_fig3_001),
        Experiment("002-table1", "Wall following, SARSA(lambda): the room against the irregular cave",
                   "002 Table 1", _table1_002),
        Experiment("002-table2", "Wall following, SARSA(lambda): state space size", "002 Table 2", _table2_002),
        Experiment("002-table3", "Wall following, SARSA(lambda): action set", "002 Table 3", _table3_002),
        Experiment("002-table4", "Wall following, SARSA(lambda): reward function", "002 Table 4", _table4_002),
        Experiment("002-fig8", "Wall following, SARSA(lambda): the effect of lambda", "002 Fig. 8",
                   _fig8_002, "Paper: lambda 0.1 learned fastest and 0.5 slowest (average reward).", "lambda",
                   plot_rewards=True),
    )
}
"""The experiments ``tankarena experiment`` runs, by name."""
