"""The laser against geometry with known distances; the map format and the built-in maps."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from arena import Battle, BattleSettings
from arena.geometry import OBSTACLE_CATEGORY, WALL_CATEGORY, ArenaSpace
from arena.maps import BUILTIN_MAPS, Map, MapError, builtin_map, load_map, resolve_map
from arena.sensors import Laser, LaserSettings, SonarGroups, sector_minima, wall_angle
from envs.tasks import ParkedController

SQUARE = [(300.0, 250.0), (400.0, 250.0), (400.0, 350.0), (300.0, 350.0)]


def empty_space(obstacles: tuple = ()) -> ArenaSpace:
    space = ArenaSpace(800, 600)
    space.add_tank(100, 300)
    for vertices in obstacles:
        space.add_obstacle(list(vertices))
    return space


@pytest.mark.parametrize("method", ["numpy", "pymunk"])
def test_beams_measure_the_distances_to_walls_obstacles_and_tanks(method: str) -> None:
    laser = Laser(LaserSettings(beams=3, fov=180, method=method))  # type: ignore[arg-type]
    east = math.pi / 2
    space = empty_space()
    assert laser.scan(space, 100, 300, east, ignore_tank=0).tolist() == pytest.approx([300, 700, 300])
    space.add_obstacle(SQUARE)
    assert laser.scan(space, 100, 300, east, ignore_tank=0)[1] == pytest.approx(200)
    tank = empty_space()
    tank.add_tank(500, 300)
    assert laser.scan(tank, 100, 300, east, ignore_tank=0)[1] == pytest.approx(500 - 18 - 100)
    diagonal = Laser(LaserSettings(beams=1, fov=1, facing=-45, method=method))  # type: ignore[arg-type]
    assert diagonal.scan(empty_space(), 100, 100, 0.0, ignore_tank=0)[0] == pytest.approx(100 * math.sqrt(2))


def test_a_segment_obstacle_stops_beams_and_the_range_caps_them() -> None:
    laser = Laser(LaserSettings(beams=1, fov=1, max_range=150))
    space = empty_space([((200, 0), (200, 600))])
    assert laser.scan(space, 100, 300, math.pi / 2, ignore_tank=0)[0] == pytest.approx(100)
    assert laser.scan(space, 100, 300, 0.0, ignore_tank=0)[0] == pytest.approx(150)


def test_the_mask_picks_what_the_beams_see() -> None:
    laser = Laser(LaserSettings(beams=1, fov=1, mask=WALL_CATEGORY))
    assert laser.scan(empty_space([SQUARE]), 100, 300, math.pi / 2, 0)[0] == pytest.approx(700)
    only = Laser(LaserSettings(beams=1, fov=1, mask=OBSTACLE_CATEGORY, max_range=1000))
    assert only.scan(empty_space(), 100, 300, math.pi / 2, 0)[0] == pytest.approx(1000)


def test_both_casters_agree_in_the_cave_and_in_a_battle() -> None:
    cave = builtin_map("cave")
    battle = Battle(BattleSettings(cave.width, cave.height, turn_time_limit=None),
                    [ParkedController(), ParkedController()], seed=1,
                    positions=[(170, 170, 0), (480, 170, 0)], obstacles=cave.obstacles)
    battle.start_round()
    fast, slow = (Laser(LaserSettings(beams=361, fov=360, method=m)) for m in ("numpy", "pymunk"))  # type: ignore[arg-type]
    rng = np.random.default_rng(3)
    for _ in range(20):
        x, y, heading = rng.uniform(100, 700), rng.uniform(100, 500), rng.uniform(0, 2 * math.pi)
        assert np.allclose(fast.scan(battle.space, x, y, heading, 0), slow.scan(battle.space, x, y, heading, 0))


def test_noise_comes_from_the_generator_passed() -> None:
    laser = Laser(LaserSettings(beams=5, noise=2.0))
    space = empty_space()
    a = laser.scan(space, 100, 300, 0.0, 0, rng=np.random.default_rng(7))
    b = laser.scan(space, 100, 300, 0.0, 0, rng=np.random.default_rng(7))
    assert np.array_equal(a, b) and not np.allclose(a, Laser(LaserSettings(beams=5)).scan(space, 100, 300, 0.0, 0))
    with pytest.raises(ValueError, match="Generator"):
        laser.scan(space, 100, 300, 0.0, 0)


def test_sectors_groups_and_the_wall_angle() -> None:
    angles = LaserSettings(beams=181).angles
    assert angles[0] == -90 and angles[-1] == 90 and len(angles) == 181
    minima = sector_minima(angles, np.arange(181.0), 8)
    assert len(minima) == 8 and minima[0] == 0 and minima[-1] < 181 and list(minima) == sorted(minima)
    ring = LaserSettings(beams=24, fov=360).angles
    groups = SonarGroups(ring, max_range=100.0, max_change=10.0)
    first = groups.update(np.full(24, 50.0))
    assert first.tolist() == pytest.approx([0.5] * 7 + [0.5] * 7)
    closer = groups.update(np.full(24, 45.0))
    assert closer[:7].tolist() == pytest.approx([0.55] * 7) and closer[7:].tolist() == pytest.approx([0.75] * 7)
    # a straight wall 50 px to the left of a tank heading north, seen by the left beams
    left = angles[angles <= -30]
    readings = np.full(181, 800.0)
    readings[: len(left)] = 50 / np.cos(np.radians(left + 90))
    assert wall_angle(angles, readings, -90, -30, 200) == pytest.approx(0.0, abs=1e-6)


def test_maps_round_trip_through_json(tmp_path) -> None:  # noqa: ANN001 - pytest fixture
    for name in BUILTIN_MAPS:
        m = builtin_map(name)
        path = tmp_path / f"{name}.json"
        m.save(path)
        assert load_map(path) == m and resolve_map(str(path)) == m
        start = m.sample_start(np.random.default_rng(1))
        assert any(area.contains(start[0], start[1]) for area in m.starts) and m.box_is_free(start[0], start[1])
    assert json.loads((tmp_path / "room.json").read_text())["format"] == "tankarena-map-1"


def test_map_errors_say_what_is_wrong(tmp_path) -> None:  # noqa: ANN001 - pytest fixture
    with pytest.raises(MapError, match="not convex"):
        Map("bad", 600, 400, obstacles=(((0, 0), (100, 0), (10, 10), (100, 100)),))
    with pytest.raises(MapError, match="outside"):
        Map("bad", 600, 400, obstacles=(((0, 0), (700, 0)),))
    with pytest.raises(MapError, match="unknown keys"):
        Map.from_dict({"width": 600, "height": 400, "walls": []})
    with pytest.raises(MapError, match="built-in maps are"):
        resolve_map("no-such-map")
    (tmp_path / "x.json").write_text("{")
    with pytest.raises(MapError, match="not JSON"):
        load_map(tmp_path / "x.json")


def test_clearance_and_free_boxes() -> None:
    room = builtin_map("room")
    assert room.clearance(100, 200) == pytest.approx(100)
    assert room.clearance(300, 50) < 0  # inside the block
    assert room.box_is_free(100, 200) and not room.box_is_free(240, 50)
