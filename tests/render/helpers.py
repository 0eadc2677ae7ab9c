"""Tiny bots and short seeded battles for the rendering and recording tests."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from arena import Battle, BattleResults, BattleSettings, TurnSnapshot
from bots import AdvancedRobot, BotController, Robot

BODY, GUN, RADAR = (200, 30, 30), (30, 200, 30), (230, 230, 40)


class Painted(AdvancedRobot):
    """Sits still in its own colours."""

    def run(self) -> None:
        self.set_colors(body=BODY, gun=GUN, radar=RADAR)
        while True:
            self.execute()


class Plain(AdvancedRobot):
    """Sits still in Robocode's default colours."""

    def run(self) -> None:
        while True:
            self.execute()


class Spinner(AdvancedRobot):
    """Circles and fires hard at whatever its radar sweeps over."""

    def run(self) -> None:
        while True:
            self.set_turn_right(10000)
            self.set_max_velocity(5)
            self.ahead(10000)

    def on_scanned_robot(self, event: object) -> None:
        self.fire(3)


class Turret(Robot):
    """Turns its gun (and radar) round and round and fires hard, fire-assisted, at whatever it sees."""

    def run(self) -> None:
        while True:
            self.turn_gun_right(30)

    def on_scanned_robot(self, event: object) -> None:
        self.fire(3)


def make_battle(bots: Sequence[type[Robot]], rounds: int = 1, seed: int = 7,
                positions: Sequence | None = None, max_turns: int | None = None) -> Battle:
    """A seeded battle without time limits, so that it plays the same under any load."""
    settings = BattleSettings(num_rounds=rounds, turn_time_limit=None, max_turns_per_round=max_turns)
    return Battle(settings, [BotController(bot) for bot in bots], seed=seed, positions=positions)


def play(battle: Battle) -> tuple[list[TurnSnapshot], BattleResults]:
    """Run a battle; its snapshots and results."""
    snapshots: list[TurnSnapshot] = []
    battle.add_observer(snapshots.append)
    return snapshots, battle.run()


@dataclass(frozen=True)
class Duel:
    """A recorded battle: what its observer saw, its results and the recording file."""

    snapshots: list[TurnSnapshot]
    results: BattleResults
    path: Path


_ROBOT = ('<robot id="{id}" vsName="{name}" state="{state}" energy="{energy}" x="{x}" y="{y}" '
          'bodyHeading="0.5" gunHeading="0.5" radarHeading="{radar}" gunHeat="0.0" velocity="{v}" '
          'name="sample.{name}" sName="{name}" bodyColor="FF0000FF" gunColor="FF00FF00" '
          'radarColor="FF000000" scanColor="FFFFFF00">'
          '<score name="sample.{name}" totalScore="{score}" totalFirsts="0"/></robot>')


def robocode_xml(turns: int = 3) -> str:
    """A tiny -recordXML trace: Walls sits, SpinBot turns its radar, is hit on turn 2 and dies on turn 2."""
    body = []
    for t in range(turns):
        dead = t >= 2
        robots = "".join([
            _ROBOT.format(id=0, name="SpinBot", state="DEAD" if dead else "ACTIVE",
                          energy=0.0 if dead else 100.0, x=100.0 + t, y=200.0, radar=0.5 + 0.3 * t, v=1.0,
                          score=0.0),
            _ROBOT.format(id=1, name="Walls", state="ACTIVE", energy=100.0, x=600.0, y=400.0, radar=0.0,
                          v=0.0, score=60.0 if dead else 0.0)])
        if dead:
            bullets = ('<bullet id="1-1" state="HIT_VICTIM" power="3.0" victim="0" x="101.0" y="200.0"/>'
                       '<bullet id="0-0" state="EXPLODED" power="1.0" x="101.0" y="200.0" '
                       'isExplosion="true"/>')
        else:
            bullets = '<bullet id="1-1" state="MOVING" power="3.0" x="300.0" y="300.0" heading="1.0"/>'
        body.append(f'<turn round="0" turn="{t}"><robots>{robots}</robots>'
                    f'<bullets>{bullets}</bullets></turn>')
    return ('<?xml version="1.0" encoding="UTF-8"?><record><recordInfo robotCount="2" roundsCount="1">'
            '<rules battlefieldWidth="800" battlefieldHeight="600" numRounds="1" gunCoolingRate="0.1" '
            f'inactivityTime="450"/><rounds><turns value="{turns}"/></rounds></recordInfo>'
            f'<turns>{"".join(body)}</turns></record>')
