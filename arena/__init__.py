"""The tankarena engine: classic Robocode 1.9.3.9 rules on a pymunk geometry layer.

Importing ``arena`` loads neither pygame nor torch: drawing and learning live elsewhere. The RL
environments (``arena.env``, ``arena.raw_env``, ``arena.parallel_env``; see ``arena.envs``) load PettingZoo
and Gymnasium on first use.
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
    """The PettingZoo constructors of ``arena.envs``, imported on first use."""
    if name in _ENVS:
        from arena import envs

        return getattr(envs, name)
    raise AttributeError(f"module 'arena' has no attribute {name!r}")
