"""The tankarena engine: classic Robocode 1.9.3.9 rules on a pymunk geometry layer.

Importing ``arena`` loads neither pygame nor torch: drawing and learning live elsewhere.
"""

from arena.battle import Battle, BattleResults, BattleSettings, BotFault, InitialPosition, RoundResult
from arena.controller import Colors, Commands, Controller, RobotKind, RobotStatics
from arena.scoring import RobotResult
from arena.snapshot import BulletSnapshot, RobotSnapshot, TurnSnapshot

__all__ = [
    "Battle", "BattleResults", "BattleSettings", "BotFault", "BulletSnapshot", "Colors", "Commands", "Controller",
    "InitialPosition", "RobotKind", "RobotResult", "RobotSnapshot", "RobotStatics", "RoundResult", "TurnSnapshot",
]
