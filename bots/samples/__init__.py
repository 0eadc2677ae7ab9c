"""The classic Robocode sample bots, ported one per file, plus SmoothSpinBot."""

from __future__ import annotations

from arena import _compiled

_compiled.use_fresh_sources(__name__, __path__[0])

# Built-in name -> "module:Class" (what `bots.loader.load_bot_class` accepts).
SAMPLE_BOTS: dict[str, str] = {
    "SpinBot": "bots.samples.spin_bot:SpinBot",
    "Walls": "bots.samples.walls:Walls",
    "Tracker": "bots.samples.tracker:Tracker",
    "TrackFire": "bots.samples.track_fire:TrackFire",
    "Crazy": "bots.samples.crazy:Crazy",
    "Fire": "bots.samples.fire:Fire",
    "RamFire": "bots.samples.ram_fire:RamFire",
    "Corners": "bots.samples.corners:Corners",
    "SittingDuck": "bots.samples.sitting_duck:SittingDuck",
    "MyFirstRobot": "bots.samples.my_first_robot:MyFirstRobot",
    "VelociRobot": "bots.samples.veloci_robot:VelociRobot",
    "Target": "bots.samples.target:Target",
    "SmoothSpinBot": "bots.samples.smooth_spin_bot:SmoothSpinBot",
    "MyFirstJuniorRobot": "bots.samples.my_first_junior_robot:MyFirstJuniorRobot",
    "BorderGuard": "bots.samples.border_guard:BorderGuard",
    "MyFirstLeader": "bots.samples.my_first_leader:MyFirstLeader",
    "MyFirstDroid": "bots.samples.my_first_droid:MyFirstDroid",
}

# Built-in name -> one line for `tankarena bots`.
SAMPLE_DESCRIPTIONS: dict[str, str] = {
    "SpinBot": "Moves in a circle, firing hard when an enemy is detected.",
    "Walls": "Moves around the outer edge with the gun facing in.",
    "Tracker": "Locks onto a robot, moves close, fires when close.",
    "TrackFire": "Sits still; tracks and fires at the nearest robot it sees.",
    "Crazy": "Moves around in a crazy pattern, firing lightly.",
    "Fire": "Sits still, spins its gun around, moves when hit.",
    "RamFire": "Drives at robots trying to ram them; fires when it hits them.",
    "Corners": "Moves to a corner and swings its gun back and forth; tries a new corner after a bad death.",
    "SittingDuck": "Sits still doing nothing; counts its rounds and battles in a data file.",
    "MyFirstRobot": "Moves in a seesaw motion and spins the gun around at each end.",
    "VelociRobot": "RateControlRobot: drives forward and back at set rates with its gun spinning.",
    "Target": "Sits still; moves every time its energy drops by 20 (custom event).",
    "SmoothSpinBot": "SpinBot with wall smoothing: circles at v=5 and never drives into a wall.",
    "MyFirstJuniorRobot": "JuniorRobot: a seesaw spinning its gun, turning away when hit.",
    "BorderGuard": "Sentry (BorderSentry): guards the border, fires at the nearest predicted target; paints.",
    "MyFirstLeader": "TeamRobot: MyFirstTeam's leader; seesaws, scans and sends enemy positions to its droids.",
    "MyFirstDroid": "Droid (no radar): fires where MyFirstTeam's leader says an enemy is.",
}

SAMPLE_TEAMS: dict[str, tuple[str, ...]] = {
    "MyFirstTeam": ("MyFirstLeader", "MyFirstDroid", "MyFirstDroid", "MyFirstDroid", "MyFirstDroid"),
}
"""Built-in teams (``team:MyFirstTeam``): Robocode's sampleteam.MyFirstTeam, its leader first."""

OPPONENTS: tuple[str, ...] = tuple(name for name in SAMPLE_BOTS if name not in ("MyFirstJuniorRobot", "BorderGuard",
                                                                         "MyFirstLeader", "MyFirstDroid"))
"""The classic samples and SmoothSpinBot: the general opponents of the learning study. The junior, sentry and
team samples joined later and stay out, so that studies compare over the years (and a sentry never wins a round)."""


def describe(name: str) -> str:
    """The one-line description of the built-in bot `name` (exact name, as in SAMPLE_BOTS)."""
    return SAMPLE_DESCRIPTIONS[name]
