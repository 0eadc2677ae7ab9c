"""PettingZoo's own compliance tests on the AEC and parallel environments, in both action modes."""

from __future__ import annotations

import types

import pytest
from pettingzoo.test import (
    api_test,
    max_cycles_test,
    parallel_api_test,
    parallel_seed_test,
    render_test,
    seed_test,
)

import arena
from envs import env, parallel_env

MODES = ["continuous", "discrete"]


def config(action_mode: str) -> dict:
    """Two learners and a bot that shoots back, short episodes."""
    return {"n_agents": 2, "opponents": ["SpinBot"], "action_mode": action_mode, "max_cycles": 200}


@pytest.mark.parametrize("action_mode", MODES)
def test_api(action_mode: str) -> None:
    api_test(env(**config(action_mode)), num_cycles=200)


@pytest.mark.parametrize("action_mode", MODES)
def test_parallel_api(action_mode: str) -> None:
    parallel_api_test(parallel_env(**config(action_mode)), num_cycles=200)


@pytest.mark.parametrize("action_mode", MODES)
def test_seed(action_mode: str) -> None:
    seed_test(lambda: env(**config(action_mode)), num_cycles=100)


@pytest.mark.parametrize("action_mode", MODES)
def test_parallel_seed(action_mode: str) -> None:
    parallel_seed_test(lambda: parallel_env(**config(action_mode)), num_cycles=100)


def test_max_cycles() -> None:
    module = types.SimpleNamespace(
        env=lambda **kwargs: env(n_agents=2, opponents=["SittingDuck"], **kwargs),
        parallel_env=lambda **kwargs: parallel_env(n_agents=2, opponents=["SittingDuck"], **kwargs))
    max_cycles_test(module)


def test_render() -> None:
    render_test(lambda render_mode=None: env(opponents=["SittingDuck"], render_mode=render_mode))


def test_rgb_array_is_the_battlefield() -> None:
    e = parallel_env(opponents=["SittingDuck"], render_mode="rgb_array")
    e.reset(seed=1)
    frame = e.render()
    assert frame.shape == (600, 800, 3) and frame.dtype.name == "uint8"
    e.close()


def test_arena_exposes_the_constructors() -> None:
    assert arena.env is env and arena.parallel_env is parallel_env
    assert arena.raw_env(opponents=["SittingDuck"]).metadata["name"] == "tankarena_v0"


def test_the_constructors_play_with_no_arguments() -> None:
    """PettingZoo's first step: env() as it is. One agent against SpinBot; two agents fight each other alone."""
    api_test(arena.env(), num_cycles=50)
    parallel_api_test(arena.parallel_env(), num_cycles=50)
    e = arena.raw_env()
    e.reset(seed=3)
    assert e.agents == ["agent_0"] and e.unwrapped.config.opponents == ("SpinBot",)
    assert arena.parallel_env(n_agents=2).config.opponents == ()
    with pytest.raises(ValueError, match="at least two tanks"):
        arena.parallel_env(opponents=())
