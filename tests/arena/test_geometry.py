"""Geometry helpers against brute force and known answers."""

from __future__ import annotations

import math
import random

from arena.geometry import _angle_in_sweep, box_overlaps_polygon, sector_intersects_box, segment_intersects_box


def sampled_hit(cx, cy, radius, start, sweep, tx, ty, n=24) -> bool:
    """Does any sample point of the 36x36 box (or the sector's apex) lie in the sector?"""
    if abs(tx - cx) <= 18 and abs(ty - cy) <= 18:
        return True
    for i in range(n + 1):
        for j in range(n + 1):
            dx, dy = tx - 18 + 36 * i / n - cx, ty - 18 + 36 * j / n - cy
            if math.hypot(dx, dy) <= radius and _angle_in_sweep(math.atan2(dx, dy), start, sweep):
                return True
    return False


def test_radar_sector_never_misses_a_box_that_brute_force_sees():
    rng = random.Random(7)
    for _ in range(400):
        cx, cy = rng.uniform(100, 700), rng.uniform(100, 500)
        angle, distance = rng.uniform(0, 2 * math.pi), rng.choice([rng.uniform(0, 60), rng.uniform(0, 400),
                                                                     rng.uniform(1150, 1230)])
        tx, ty = cx + distance * math.sin(angle), cy + distance * math.cos(angle)
        start = rng.uniform(0, 2 * math.pi)
        sweep = rng.choice([rng.uniform(-math.pi, math.pi), rng.uniform(-0.2, 0.2)])
        if sampled_hit(cx, cy, 1200.0, start, sweep, tx, ty):
            assert sector_intersects_box(cx, cy, 1200.0, start, sweep, tx, ty), (cx, cy, tx, ty, start, sweep)


def test_radar_sector_known_cases():
    # straight ahead (north), 45 degrees of sweep to the right: a box at bearing 20 degrees is seen
    assert sector_intersects_box(400, 300, 1200, 0.0, math.radians(45), 400 + 200 * math.sin(0.35),
                                 300 + 200 * math.cos(0.35))
    # the same box behind the robot is not
    assert not sector_intersects_box(400, 300, 1200, 0.0, math.radians(45), 400, 100)
    # a radar that did not move sees what lies on its line, and only that
    assert sector_intersects_box(100, 300, 1200, math.pi / 2, 0.0, 500, 310)
    assert not sector_intersects_box(100, 300, 1200, math.pi / 2, 0.0, 500, 340)
    # beyond 1200 px nothing is seen
    assert not sector_intersects_box(0, 0, 1200, math.pi / 4, 0.3, 900, 900)
    # a box sitting on the scanner's centre is always seen
    assert sector_intersects_box(300, 300, 1200, 0.0, 0.0, 310, 290)


def test_segment_and_polygon_tests():
    assert segment_intersects_box(0, 0, 10, 10, 5, 5, 20, 20)
    assert segment_intersects_box(6, 6, 7, 7, 5, 5, 20, 20)  # wholly inside
    assert not segment_intersects_box(0, 0, 4, 10, 5, 5, 20, 20)
    square = [(0, 0), (10, 0), (10, 10), (0, 10)]
    assert box_overlaps_polygon(5, 5, 15, 15, square)
    assert not box_overlaps_polygon(10, 0, 20, 10, square)  # touching is not overlapping
    assert not box_overlaps_polygon(11, 11, 20, 20, [(0, 0), (10, 0), (0, 10)])  # past the diagonal
