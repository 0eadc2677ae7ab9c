"""Turn-by-turn conformance with traces of the real Robocode 1.9.3.9 (fixtures made by record_traces.py).

Each fixture holds the first few hundred turns of one battle recorded in the real engine with fixed starting
positions and a fixed RANDOMSEED. We replay the same battle and compare every robot's position, headings,
velocity, energy and gun heat turn by turn. Robocode shuffles bullets, moves and scans with its own random
generator, which we cannot (and should not) reproduce; where the fixture says its turns depend on that order
(``order_dependent_turns``, found by recording the battle with other seeds), the comparison stops there.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from arena import BattleSettings
from bots import create_battle

FIXTURES = sorted((Path(__file__).resolve().parents[1] / "fixtures" / "robocode").glob("*.json"))
FIELDS = ("x", "y", "heading", "gun_heading", "radar_heading", "velocity", "energy", "gun_heat")
TOLERANCE = 1e-6


def replay(fixture: dict, turns: int) -> list:
    settings = fixture["settings"]
    battle = create_battle([name.split(".")[-1] for name in fixture["robots"]],
                           BattleSettings(width=settings["width"], height=settings["height"], num_rounds=1,
                                          gun_cooling_rate=settings["gun_cooling_rate"],
                                          inactivity_time=settings["inactivity_time"], turn_time_limit=None),
                           seed=fixture["seed"], positions=[tuple(p) for p in fixture["initial_positions"]])
    snaps = []
    battle.add_observer(snaps.append)
    battle.start_round()
    while not battle.round_over and battle.time < turns:
        battle.step()
    return snaps


def differs(ours: float, theirs: float, field: str) -> bool:
    if field.endswith("heading"):
        delta = abs(ours - theirs) % (2 * math.pi)
        return min(delta, 2 * math.pi - delta) > TOLERANCE
    return abs(ours - theirs) > TOLERANCE


@pytest.mark.skipif(not FIXTURES, reason="no Robocode fixtures: run tests/conformance/record_traces.py")
@pytest.mark.parametrize("path", FIXTURES, ids=[p.stem for p in FIXTURES])
def test_matches_the_real_robocode_turn_by_turn(path: Path) -> None:
    fixture = json.loads(path.read_text())
    order_dependent = fixture.get("order_dependent_turns") or []
    last = min(order_dependent) - 1 if order_dependent else fixture["turns"][-1]["turn"]
    snaps = {s.time: s for s in replay(fixture, last)}
    index = {name: i for i, name in enumerate(fixture["robot_fields"])}
    checked = 0
    for row in fixture["turns"]:
        turn = row["turn"]
        if turn > last:
            break
        ours = snaps.get(turn)
        assert ours is not None, f"{path.stem}: our round ended before turn {turn}"
        for robot, theirs in zip(ours.robots, row["robots"], strict=True):
            for field in FIELDS:
                expected = theirs[index[field]]
                actual = getattr(robot, field)
                assert not differs(actual, expected, field), (
                    f"{path.stem}: turn {turn}, {robot.name}.{field} is {actual!r}, Robocode has {expected!r}")
        checked += 1
    assert checked > 100, f"{path.stem}: only {checked} turns could be compared"
