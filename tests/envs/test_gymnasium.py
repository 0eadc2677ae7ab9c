"""The Gymnasium environment: registration, Gymnasium's and Stable-Baselines3's checkers, seeding."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

from envs import ENV_ID, DuelEnv

MODES = [("continuous", "vector"), ("discrete", "vector"), ("discrete", "study")]


@pytest.mark.parametrize(("action_mode", "observation"), MODES)
def test_gymnasium_check_env(action_mode: str, observation: str) -> None:
    env = gymnasium.make(ENV_ID, opponent="SpinBot", action_mode=action_mode, observation=observation)
    check_env(env.unwrapped, skip_render_check=False)  # with a spec, so the render modes are checked too


@pytest.mark.parametrize(("action_mode", "observation"), MODES)
def test_sb3_check_env(action_mode: str, observation: str) -> None:
    sb3_check_env(DuelEnv(opponent="SpinBot", action_mode=action_mode, observation=observation), warn=True)


def test_make_by_id() -> None:
    env = gymnasium.make(ENV_ID, opponent="SpinBot", action_mode="discrete")
    assert env.spec is not None and env.spec.max_episode_steps == 3000
    observation, info = env.reset(seed=3)
    assert env.observation_space.contains(observation)
    assert info == {"round": 0, "turn": 0, "score": 0.0, "won": False}
    env.close()


def rollout(env: gymnasium.Env, seed: int, steps: int) -> list:
    env.action_space.seed(seed)
    trace = [env.reset(seed=seed)[0]]
    for _ in range(steps):
        observation, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        trace += [observation, reward]
        if terminated or truncated:
            break
    return trace


def test_same_seed_same_episode_different_seed_different_start() -> None:
    env = DuelEnv(opponent="SpinBot")
    first, again = rollout(env, 7, 200), rollout(env, 7, 200)
    assert all(np.array_equal(a, b) for a, b in zip(first, again, strict=True))
    assert not np.array_equal(rollout(env, 8, 0)[0], first[0])


def test_several_opponents() -> None:
    env = DuelEnv(opponent=["SittingDuck", "SpinBot"])
    observation, _ = env.reset(seed=1)
    assert observation.shape == (11 + 2 * 9,)
