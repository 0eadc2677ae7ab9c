"""Behaviour of the sample bots that a Robocode user would notice, in short seeded battles."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import pytest

from arena import BattleResults, BattleSettings, InitialPosition, TurnSnapshot
from arena.events import Event, HitWallEvent, RobotStatus
from bots import BotController, create_battle
from bots.loader import load_bot_class
from bots.samples import SAMPLE_BOTS

W, H = 800, 600


class RecordingController(BotController):
    """A bot's controller that also counts the HitWallEvents the bot is sent."""

    def __init__(self, name: str) -> None:
        super().__init__(load_bot_class(name))
        self.wall_hits = 0

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Count the wall hits, then run the bot's turn."""
        self.wall_hits += sum(isinstance(e, HitWallEvent) for e in events)
        super().think(status, events)


def run_battle(
    bots: list[str | BotController],
    rounds: int = 1,
    seed: int = 1,
    positions: list[InitialPosition] | None = None,
    max_turns: int | None = None,
    data_dir: Path | None = None,
) -> tuple[list[TurnSnapshot], BattleResults]:
    """Run a battle on the default 800x600 field; return every snapshot and the results."""
    settings = BattleSettings(num_rounds=rounds, max_turns_per_round=max_turns, turn_time_limit=None)
    battle = create_battle(bots, settings, seed=seed, positions=positions, data_dir=data_dir)
    snapshots: list[TurnSnapshot] = []
    battle.add_observer(snapshots.append)
    return snapshots, battle.run()


def turned(a: float, b: float) -> float:
    """Degrees turned clockwise from heading a to heading b (radians), in [-180, 180)."""
    return (math.degrees(b - a) + 180) % 360 - 180


def wall_distance(x: float, y: float) -> float:
    """How far a robot's centre is from the nearest position it can reach against a wall (0 = touching)."""
    return min(x - 18, W - 18 - x, y - 18, H - 18 - y)


@pytest.mark.parametrize("name", list(SAMPLE_BOTS))
def test_every_sample_plays_a_round_without_failing(name: str, tmp_path: Path) -> None:
    bot = BotController(load_bot_class(name))
    _, results = run_battle([bot, "SpinBot"], seed=3, data_dir=tmp_path)
    assert results.faults == []
    assert bot.failure is None
    assert results.rounds[0].turns > 0


def test_sitting_duck_never_moves_and_counts_rounds_and_battles(tmp_path: Path) -> None:
    for battle in (1, 2):
        duck = BotController(load_bot_class("SittingDuck"))
        snapshots, _ = run_battle([duck, "SpinBot"], rounds=2, seed=battle, data_dir=tmp_path)
        for round_num in (0, 1):
            poses = {(r.x, r.y, r.heading, r.gun_heading, r.radar_heading) for s in snapshots
                     if s.round == round_num for r in s.robots[:1]}  # fmt: skip
            assert len(poses) == 1
        assert all(s.robots[0].velocity == 0 for s in snapshots)
        first = 2 * battle - 1
        assert duck.output == [
            f"[SittingDuck] I have been a sitting duck for {first} rounds, in {battle} battles.",
            f"[SittingDuck] I have been a sitting duck for {first + 1} rounds, in {battle} battles.",
        ]
    assert (tmp_path / "SittingDuck" / "count.dat").read_text().split() == ["4", "2"]


def test_sitting_duck_starts_again_after_a_corrupt_data_file(tmp_path: Path) -> None:
    (tmp_path / "SittingDuck").mkdir()
    (tmp_path / "SittingDuck" / "count.dat").write_text("not a number\n")
    duck = BotController(load_bot_class("SittingDuck"))
    run_battle([duck, "SpinBot"], data_dir=tmp_path)
    assert duck.output == ["[SittingDuck] I have been a sitting duck for 1 rounds, in 1 battles."]


def test_spin_bot_circles_at_speed_5_turning_6_25_degrees_a_turn() -> None:
    snapshots, _ = run_battle(
        ["SpinBot", "SittingDuck"], positions=[(400, 300, 90), (60, 60, 0)], max_turns=300
    )
    spin = [s.robots[0] for s in snapshots]
    turns = [turned(a.heading, b.heading) for a, b in zip(spin, spin[1:], strict=False)]
    # From rest the turn rate uses the previous turn's speed: 10 - 0.75 v.
    assert turns[:5] == pytest.approx([10, 9.25, 8.5, 7.75, 7.0])
    assert [r.velocity for r in spin[1:6]] == [1, 2, 3, 4, 5]
    assert turns[5:] == pytest.approx([6.25] * len(turns[5:]))
    assert all(r.velocity == 5 for r in spin[5:])
    # A circle of radius 5 / rad(6.25) = 45.8 px round a fixed centre.
    xs, ys = [r.x for r in spin[5:]], [r.y for r in spin[5:]]
    assert max(xs) - min(xs) == pytest.approx(2 * 45.8, abs=0.5)
    assert max(ys) - min(ys) == pytest.approx(2 * 45.8, abs=0.5)


def test_walls_reaches_a_wall_then_runs_along_the_walls() -> None:
    snapshots, results = run_battle(
        ["Walls", "SittingDuck"], seed=2, positions=[(300, 250, 30), (400, 300, 0)]
    )
    walls = [s.robots[0] for s in snapshots]
    first = next(i for i, r in enumerate(walls) if wall_distance(r.x, r.y) < 1e-6)
    assert first > 0
    # From then on it is always touching a wall: its centre exactly 18 px from it.
    assert all(abs(wall_distance(r.x, r.y)) < 1e-6 for r in walls[first:])
    visited = set()
    for r in walls[first:]:
        for side, gap in (
            ("west", r.x - 18),
            ("east", W - 18 - r.x),
            ("south", r.y - 18),
            ("north", H - 18 - r.y),
        ):
            if abs(gap) < 1e-6:
                visited.add(side)
    assert visited == {"west", "east", "south", "north"}
    assert results.rounds[0].winner == "Walls"


def test_my_first_robot_seesaws_with_robocode_velocity_profile() -> None:
    snapshots, _ = run_battle(
        ["MyFirstRobot", "SittingDuck"], positions=[(400, 300, 0), (700, 100, 0)], max_turns=80
    )
    velocities = [s.robots[0].velocity for s in snapshots[1:]]
    ahead_100 = [1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8, 8, 8, 8, 7, 5, 3, 1]
    assert sum(ahead_100) == 100
    assert velocities[:18] == ahead_100
    assert velocities[18:37] == [0] * 19  # turnGunRight(360) takes 19 turns
    assert velocities[37:55] == [-v for v in ahead_100]  # back(100)
    assert snapshots[55].robots[0].y == pytest.approx(300)


SMOOTH_STARTS: list[InitialPosition] = [
    (36, 36, 225),  # in a corner, facing it
    (764, 36, 135),
    (36, 564, 315),
    (764, 564, 45),
    (400, 36, 180),  # against a wall, facing it
    (36, 300, 270),
    (764, 300, 90),
    (400, 564, 0),
    (60, 300, 180),  # alongside a wall: SpinBot's circle would cut through it
    (400, 40, 90),
]


@pytest.mark.parametrize("start", SMOOTH_STARTS)
def test_smooth_spin_bot_steers_off_the_walls_where_spin_bot_hits_them(start: InitialPosition) -> None:
    spin = RecordingController("SpinBot")
    run_battle([spin, "SittingDuck"], positions=[start, (250, 450, 0)], max_turns=300)
    assert spin.wall_hits > 0  # the start is a real test

    smooth = RecordingController("SmoothSpinBot")
    snapshots, _ = run_battle([smooth, "SittingDuck"], positions=[start, (250, 450, 0)], max_turns=300)
    assert smooth.wall_hits == 0
    assert all(wall_distance(s.robots[0].x, s.robots[0].y) > 0 for s in snapshots[1:])
    # ... and it has settled into SpinBot's circle: 6.25 deg a turn at speed 5.
    last = [s.robots[0] for s in snapshots[-60:]]
    assert [turned(a.heading, b.heading) for a, b in zip(last, last[1:], strict=False)] == pytest.approx(
        [6.25] * (len(last) - 1)
    )
    assert all(abs(r.velocity) == 5 for r in last)


@pytest.mark.parametrize("opponent", ["SpinBot", "RamFire", "Crazy"])
def test_smooth_spin_bot_never_hits_a_wall_in_a_battle(opponent: str) -> None:
    smooth = RecordingController("SmoothSpinBot")
    _, results = run_battle([smooth, opponent], rounds=4, seed=7)
    assert results.faults == []
    assert smooth.wall_hits == 0


def test_target_moves_only_after_losing_20_energy() -> None:
    target = BotController(load_bot_class("Target"))
    snapshots, _ = run_battle([target, "SpinBot"], seed=4, positions=[(400, 300, 0), (250, 300, 0)])
    robots = [s.robots[0] for s in snapshots if s.round == 0]
    moved = [i for i, (a, b) in enumerate(zip(robots, robots[1:], strict=False), 1)
             if (a.x, a.y, a.heading) != (b.x, b.y, b.heading)]  # fmt: skip
    assert moved, "Target was never hit hard enough to move"
    # It first moves (a 65 degree left turn) the turn after its energy fell to 80 or below.
    assert robots[moved[0] - 1].energy <= 80
    assert all(r.energy > 80 for r in robots[: moved[0] - 1])
    assert turned(robots[moved[0] - 1].heading, robots[moved[0]].heading) < 0
    assert target.output[0].startswith("[Target] Ouch, down to ")


def test_corners_moves_on_to_the_next_corner_after_each_poor_death_within_a_battle() -> None:
    for _battle in range(2):
        corners = BotController(load_bot_class("Corners"))
        _, results = run_battle([corners, "SpinBot"], rounds=6, seed=5)
        deaths = sum(r.winner != "Corners" for r in results.rounds)
        expected = [90, 180, -90, 0, 90, 180][:deaths]
        # The corner is a Java static: it lasts the battle, and each battle starts again at 0.
        assert corners.output == [
            f"[Corners] I died and did poorly... switching corner to {c}" for c in expected
        ]
