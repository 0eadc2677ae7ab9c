"""The tankarena engine: classic Robocode 1.9.3.9 rules on a pymunk geometry layer.

Importing ``arena`` loads neither pygame nor torch, nor any package above it (``bots``, ``envs``, ``brains``,
``tournaments``, ``tankarena``): the engine depends on nothing of the game built on it. The RL environments live
in the ``envs`` package, one layer up (they play the sample bots). ``arena.env``, ``arena.raw_env`` and
``arena.parallel_env`` are the same functions as ``envs.env``, ``envs.raw_env`` and ``envs.parallel_env``, kept
here for PettingZoo's ``module.env()`` habit: the one place where ``arena`` reaches up a layer, and only when one
of them is first looked up (``envs`` then loads PettingZoo and Gymnasium).
"""

from typing import Any

from arena import _compiled

_compiled.use_fresh_sources(__name__, __path__[0])

from arena.battle import Battle, BattleResults, BattleSettings, BotFault, HandlerError, InitialPosition, RoundResult
from arena.controller import Colors, Commands, Controller, RobotKind, RobotStatics
from arena.scoring import RobotResult
from arena.snapshot import BulletSnapshot, RobotSnapshot, TurnSnapshot

compiled_modules = _compiled.compiled_modules

__all__ = [
    "Battle", "BattleResults", "BattleSettings", "BotFault", "BulletSnapshot", "Colors", "Commands", "Controller",
    "HandlerError",
    "InitialPosition", "RobotKind", "RobotResult", "RobotSnapshot", "RobotStatics", "RoundResult", "TurnSnapshot",
    "compiled_modules",
]


_ENVS = ("env", "parallel_env", "raw_env")


def __getattr__(name: str) -> Any:
    """The PettingZoo constructors of ``envs``, imported on first use (importing ``arena`` never loads ``envs``)."""
    if name in _ENVS:
        import envs

        return getattr(envs, name)
    raise AttributeError(f"module 'arena' has no attribute {name!r}")
