"""The tasks as a user meets them: failures, rewards, success, and seeded short runs in which learning helps."""

from __future__ import annotations

import math

import gymnasium
import numpy as np
import pytest
from typer.testing import CliRunner

from arena.sensors import LaserSettings
from brains.assoc_memory import ReactiveNavigator, experience, navigator_actions, run_trials, unstable_trials
from brains.fuzzy_art import FuzzyArtSettings
from brains.grid import STUDY_320
from brains.papers import Condition, Experiment, run, write_outputs
from brains.robot import Agent, ArtStates, BeamInputs, GridBuilder, LearnedCriterion, WallInputs, train
from brains.tabular import EpsilonSchedule, TabularLearner, TraceSettings
from envs.tasks import DoorTraversalEnv, GoalSeeking, GoalSeekingEnv, WallFollowing, WallFollowingEnv
from tankarena.cli import app

STRAIGHT = 3  # paper_actions(): turn -180, -90, -45, 0, ...


def test_driving_into_a_wall_is_a_collision_failure() -> None:
    env = WallFollowingEnv()
    env.reset(seed=1, options={"start": (100, 200, 270)})  # heading west, the wall 100 px away
    for _ in range(100):
        _, reward, terminated, truncated, info = env.step(STRAIGHT)
        if terminated:
            break
    assert terminated and not truncated and info["failure"] == "collision" and reward == -1.0
    assert info["x"] == pytest.approx(18, abs=8)


@pytest.mark.parametrize(("x", "rewards"), [(62, {"default": 0.0, "plus": 1.0, "graded": 1.0}),
                                            (40, {"default": 0.0, "plus": 0.0, "graded": 0.5}),
                                            (86, {"default": 0.0, "plus": 0.0, "graded": 0.5}),
                                            (25, {"default": -1.0, "plus": -1.0, "graded": -1.0})])
def test_the_002_reward_functions(x: float, rewards: dict[str, float]) -> None:
    for name, expected in rewards.items():
        env = WallFollowingEnv(reward=name)
        env.reset(seed=1, options={"start": (x, 200, 0)})  # heading north along the left wall
        _, reward, terminated, _, _ = env.step(STRAIGHT)
        assert not terminated and reward == expected, name


def test_losing_the_wall_is_a_failure_once_it_was_found() -> None:
    env = WallFollowingEnv(WallFollowing(lost_turns=10))
    env.reset(seed=1, options={"start": (60, 150, 0)})  # heading north along the left wall, then turning away
    failures = []
    for _ in range(100):
        _, _, terminated, _, info = env.step(STRAIGHT + 2)
        if terminated:
            failures.append(info["failure"])
            break
    assert failures == ["lost"]


def test_passing_the_door_is_a_success_and_the_environments_are_registered() -> None:
    env = gymnasium.make("tankarena/DoorTraversal-v0").unwrapped
    assert isinstance(env, DoorTraversalEnv)
    env.reset(seed=1, options={"start": (250, 200, 90)})
    for _ in range(40):
        _, reward, terminated, _, info = env.step(STRAIGHT)
        if terminated:
            break
    assert info["success"] and info["failure"] is None and reward == 1.0 and info["x"] > 340


def test_goal_seeking_sees_the_goal_and_switches_legs() -> None:
    env = GoalSeekingEnv(GoalSeeking(laser=LaserSettings(beams=24, fov=360, max_range=400.0)))
    x, y = env.map.goals["B"]
    heading = math.degrees(math.atan2(x - 80, y - 80))
    observation, info = env.reset(seed=1, options={"start": (80, 80, heading)})
    assert observation.shape == (26,) and info["goal_sector"] == 0 and observation[-2] == pytest.approx(0, abs=1e-6)
    assert observation[-1] == pytest.approx(math.hypot(x - 80, y - 80))
    env.reset(seed=1, options={"start": (x - 20, y, 0)})
    _, _, terminated, _, info = env.step(0)
    assert info["leg"] == 2 and not terminated  # reached B, now back to A


def test_seeded_runs_are_reproducible() -> None:
    def trajectory() -> list[float]:
        env = WallFollowingEnv()
        env.reset(seed=5)
        return [env.step(i % 8)[4]["x"] for i in range(50)]

    assert trajectory() == trajectory()


def wall_agent(env: WallFollowingEnv, algorithm: str = "sarsa") -> Agent:
    learner = TabularLearner(len(env.settings.actions), TraceSettings(algorithm, learning_rate=0.2))  # type: ignore[arg-type]
    return Agent(WallInputs(), GridBuilder(STUDY_320), learner, EpsilonSchedule(((0, 0.05), (2000, 0.0))))


def test_wall_following_is_learned_and_then_holds() -> None:
    env = WallFollowingEnv()
    agent = wall_agent(env)
    run_ = train(env, agent, LearnedCriterion(turns_without_failure=800, budget=30_000), seed=3)
    assert run_.learned and run_.episode_turns[-1] >= 800
    assert np.mean(run_.episode_turns[-5:]) > 3 * np.mean(run_.episode_turns[:5])


def test_door_traversal_with_fuzzy_art_on_181_beams_passes_the_door_more_often() -> None:
    env = DoorTraversalEnv()
    learner = TabularLearner(len(env.settings.actions), TraceSettings("naive", learning_rate=0.288282,
                                                                      trace_decay=0.869965))
    agent = Agent(BeamInputs(), ArtStates(181, FuzzyArtSettings()), learner, EpsilonSchedule(((0, 0.05),)))
    run_ = train(env, agent, LearnedCriterion(None, successes_in_a_row=10, budget=30_000), seed=0)
    third = len(run_.outcomes) // 3
    early, late = run_.outcomes[:third], run_.outcomes[-third:]
    assert late.count("success") >= early.count("success") + 5
    assert 20 < run_.states < 1000  # Fuzzy ART grew the state space from nothing


def test_the_navigator_gains_experience_without_collisions() -> None:
    env = GoalSeekingEnv(GoalSeeking(actions=navigator_actions()))
    navigator = ReactiveNavigator(env)
    trials = run_trials(env, navigator, 6, seed=0)
    assert all(t.completed for t in trials) and env.collisions == 0
    assert np.mean(experience(trials)[3:]) > 20  # later trials need fewer actions than the first
    assert navigator.art.n_categories <= navigator.resets  # categories are learned only in important situations
    scene = navigator.memory.scene + [navigator.memory.goal[0]]
    assert all(np.linalg.norm(w) == pytest.approx(1.0) for w in scene)


def test_the_unstable_part_ends_where_the_curve_stays_near_its_steady_level() -> None:
    # steady level: the median of the last five, 10; -15 and 30 lie outside the 10-point band, 0 and 13 inside
    assert unstable_trials([0, -15, 13, 30, 10, 11, 9, 12, 10]) == 4
    assert unstable_trials([0, 10, 10, 10, 10, 10]) == 0  # settled from the first trial
    assert unstable_trials([0, 50, -20, 10, 10, 10, 10, 40]) == 8  # the last trial is outside: never settled


def tiny_experiment() -> Experiment:
    def build() -> tuple:
        env = WallFollowingEnv()
        return env, wall_agent(env, "q-learning"), LearnedCriterion(200, budget=3000)

    return Experiment("tiny", "A tiny check", "000 Table 1",
                      lambda: [Condition("Q-learning", build, {"time": "00:29:37"})])


def test_an_experiment_writes_its_table_and_plot(tmp_path) -> None:  # noqa: ANN001 - pytest fixture
    tiny = tiny_experiment()
    report = run(tiny, repeats=2, seed=0)
    paths = write_outputs(tiny, report, tmp_path)
    assert [p.exists() for p in paths] == [True, True, True]
    assert "| Q-learning |" in report.table and "00:29:37" in report.table and "Paper: time" in report.table


def test_the_experiment_command_lists_and_refuses_unknown_names() -> None:
    runner = CliRunner()
    listed = runner.invoke(app, ["experiment", "list"])
    assert listed.exit_code == 0 and "000-table1" in listed.output and "001-fig3" in listed.output
    wrong = runner.invoke(app, ["experiment", "000-table9"])
    assert wrong.exit_code == 2 and "choose one of" in wrong.output


@pytest.mark.parametrize("terminal", [True, False])
def test_the_experiment_command_renders_its_table_on_a_terminal_and_prints_markdown_elsewhere(
        tmp_path, monkeypatch, terminal) -> None:  # noqa: ANN001 - pytest fixtures
    import brains.papers
    import tankarena.common

    monkeypatch.setitem(brains.papers.EXPERIMENTS, "tiny", tiny_experiment())
    monkeypatch.setattr(tankarena.common, "stdout_is_terminal", lambda: terminal)
    result = CliRunner().invoke(app, ["experiment", "tiny", "--repeats", "1", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    markdown = (tmp_path / "table.md").read_text()
    if terminal:  # drawn: no markdown pipes or rules left, the rows still there
        assert "| Q-learning |" not in result.stdout and "|---" not in result.stdout
        assert "Q-learning" in result.stdout and "00:29:37" in result.stdout
    else:
        assert result.stdout.startswith(markdown)
