"""A real client trains on the Gymnasium environment: Stable-Baselines3's PPO, a few thousand steps."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.monitor import Monitor

from envs import DuelEnv


@pytest.fixture
def one_thread() -> Iterator[None]:
    """Keep torch to one core on the shared machine."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.mark.usefixtures("one_thread")
def test_ppo_trains_against_sitting_duck() -> None:
    env = Monitor(DuelEnv(opponent="SittingDuck", turns_per_action=4))
    model = PPO("MlpPolicy", env, n_steps=512, batch_size=128, n_epochs=2, seed=0, device="cpu")
    model.learn(total_timesteps=3072)
    assert model.num_timesteps >= 3072
    assert len(env.get_episode_rewards()) >= 1  # whole episodes were played and scored
    observation, _ = env.reset(seed=1)
    action, _ = model.predict(observation, deterministic=True)
    assert env.action_space.contains(action)
