"""The bot API in both Robocode styles, and the sample bots.

Write a bot by subclassing :class:`Robot` (blocking calls), :class:`AdvancedRobot` (setters and ``execute()``) or
:class:`RateControlRobot`, :class:`TeamRobot` (teams, with :class:`Droid`), or :class:`JuniorRobot`; see
``docs/bot-api.md``.
"""

from arena import _compiled

_compiled.use_fresh_sources(__name__, __path__[0])

from bots import colors
from bots.battle import create_battle, make_controllers, parse_positions
from bots.junior import JuniorRobot
from bots.robot import (
    AdvancedRobot,
    BorderSentry,
    BotController,
    Condition,
    Droid,
    GunTurnCompleteCondition,
    MoveCompleteCondition,
    RadarTurnCompleteCondition,
    RateControlRobot,
    Robot,
    TurnCompleteCondition,
)
from bots.team import Team, TeamRobot

__all__ = [
    "AdvancedRobot", "BorderSentry", "BotController", "Condition", "Droid", "GunTurnCompleteCondition", "JuniorRobot",
    "MoveCompleteCondition", "RadarTurnCompleteCondition", "RateControlRobot", "Robot", "Team", "TeamRobot",
    "TurnCompleteCondition", "colors", "create_battle", "make_controllers", "parse_positions",
]
