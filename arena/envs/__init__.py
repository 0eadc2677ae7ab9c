"""Reinforcement-learning environments on the arena: PettingZoo (AEC and parallel) and Gymnasium.

>>> from arena.envs import parallel_env
>>> env = parallel_env(n_agents=2, opponents=["SpinBot"], action_mode="discrete")     # doctest: +SKIP
>>> import gymnasium, arena.envs
>>> env = gymnasium.make("tankarena/Duel-v0", opponent="SpinBot")                  # doctest: +SKIP

Importing this package registers ``tankarena/Duel-v0`` with Gymnasium. The macro-action policy of the discrete
mode lives in :mod:`arena.envs.macro` (pure functions, shared with the learners in ``brains/``).
"""

from arena import _compiled

_compiled.use_fresh_sources(__name__, __path__[0])

from arena.envs.core import ArenaConfig, ArenaCore, LearnerController
from arena.envs.gym_env import ENV_ID, DuelEnv, register
from arena.envs.macro import Action, FireRule
from arena.envs.pettingzoo_env import ArenaAECEnv, ArenaParallelEnv, env, parallel_env, raw_env
from arena.envs.rewards import SCORE_REWARD, STUDY_REWARD, RewardWeights

register()

__all__ = [
    "ENV_ID", "SCORE_REWARD", "STUDY_REWARD", "Action", "ArenaAECEnv", "ArenaConfig", "ArenaCore",
    "ArenaParallelEnv", "DuelEnv", "FireRule", "LearnerController", "RewardWeights", "env", "parallel_env",
    "raw_env", "register",
]
