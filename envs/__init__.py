"""Reinforcement-learning environments on the arena: PettingZoo (AEC and parallel) and Gymnasium.

A layer of its own between the bots and the learners (``arena`` <- ``bots`` <- ``envs`` <- ``brains``): the
environments put learner tanks into battles against the sample bots, and the learners in ``brains/`` share their
macro actions. ``arena.env``, ``arena.raw_env`` and ``arena.parallel_env`` are these same functions.

>>> from envs import parallel_env
>>> env = parallel_env(n_agents=2, opponents=["SpinBot"], action_mode="discrete")     # doctest: +SKIP
>>> import gymnasium, envs
>>> env = gymnasium.make("tankarena/Duel-v0", opponent="SpinBot")                  # doctest: +SKIP

Importing this package registers ``tankarena/Duel-v0`` with Gymnasium when Gymnasium is installed (the ``rl``
extra). The environments themselves, and PettingZoo, load on first use, so that the macro-action policy of
:mod:`envs.macro` (pure functions, shared with the learners in ``brains/``) needs neither library.
"""

import importlib
import importlib.util
from typing import Any

from arena import _compiled

_compiled.use_fresh_sources(__name__, __path__[0])

from envs.macro import Action, FireRule
from envs.rewards import SCORE_REWARD, STUDY_REWARD, RewardWeights

_LAZY = {
    "ArenaConfig": "core", "ArenaCore": "core", "LearnerController": "core",
    "ENV_ID": "gym_env", "DuelEnv": "gym_env", "register": "gym_env",
    "ArenaAECEnv": "pettingzoo_env", "ArenaParallelEnv": "pettingzoo_env", "env": "pettingzoo_env",
    "parallel_env": "pettingzoo_env", "raw_env": "pettingzoo_env",
}
"""Names served from their modules on first use."""


def __getattr__(name: str) -> Any:
    """The environments and their configuration, imported on first use."""
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'envs' has no attribute {name!r}")
    try:
        value = getattr(importlib.import_module(f"envs.{module}"), name)
    except ModuleNotFoundError as exc:
        if exc.name in ("gymnasium", "pettingzoo"):
            raise ModuleNotFoundError(f"the environments need {exc.name}: pip install 'tankarena[rl]'",
                                      name=exc.name) from None
        raise
    globals()[name] = value
    return value


if importlib.util.find_spec("gymnasium") is not None and importlib.util.find_spec("pettingzoo") is not None:
    importlib.import_module("envs.gym_env").register()

__all__ = [
    "ENV_ID", "SCORE_REWARD", "STUDY_REWARD", "Action", "ArenaAECEnv", "ArenaConfig", "ArenaCore",
    "ArenaParallelEnv", "DuelEnv", "FireRule", "LearnerController", "RewardWeights", "env", "parallel_env",
    "raw_env", "register",
]
