"""Resetting an environment with a new seed drops its battle mid-round; the bots of that battle are freed."""

from __future__ import annotations

import gc

import greenlet
import gymnasium

import envs  # noqa: F401 - registers tankarena/Duel-v0
from envs import ArenaParallelEnv


def live_greenlets() -> int:
    gc.collect()
    return sum(1 for o in gc.get_objects() if isinstance(o, greenlet.greenlet))


def test_gymnasium_resets_with_a_seed_do_not_accumulate_greenlets():
    env = gymnasium.make("tankarena/Duel-v0", opponent="SpinBot")
    env.reset(seed=0)
    before = live_greenlets()
    for seed in range(1, 60):
        env.reset(seed=seed)
        env.step(env.action_space.sample())
    assert live_greenlets() <= before + 1
    env.close()
    assert live_greenlets() <= before


def test_pettingzoo_resets_and_close_free_the_bots():
    env = ArenaParallelEnv(n_agents=1, opponents=["Walls", "SpinBot"])
    env.reset(seed=0)
    before = live_greenlets()
    for seed in range(1, 40):
        env.reset(seed=seed)
        env.step({"agent_0": env.action_space("agent_0").sample()})
    assert live_greenlets() <= before + 2
    env.close()
    assert live_greenlets() <= before
