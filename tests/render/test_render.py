"""The renderer draws what the snapshot says, where it says, and changes nothing."""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest

from arena.render import BACKGROUND, DEFAULT_BODY_COLOR, Renderer
from arena.snapshot import BulletSnapshot, TurnSnapshot
from tests.render.helpers import BODY, Painted, Plain, Spinner, make_battle, play

pytest.importorskip("pygame")


def start_of(bots, positions) -> TurnSnapshot:  # noqa: ANN001
    """The turn-0 snapshot of a battle with fixed starts."""
    snapshots, _ = play(make_battle(bots, positions=positions, max_turns=1))
    return snapshots[0]


def pixel(frame: np.ndarray, x: float, y: float, field_height: float, scale: float = 1.0) -> tuple[int, ...]:
    """The colour at battlefield point (x, y) (y up) of a frame."""
    return tuple(int(v) for v in frame[int((field_height - y) * scale), int(x * scale)])


def on_hull(x: float, y: float, heading_deg: float) -> tuple[float, float]:
    """A point on a tank's hull clear of its gun, turret and radar: 9 px left of and behind its centre."""
    h = math.radians(heading_deg)
    u, v = -9.0, -9.0
    return x + u * math.cos(h) + v * math.sin(h), y - u * math.sin(h) + v * math.cos(h)


def test_frame_has_the_battlefield_size_and_each_tank_at_its_position() -> None:
    snapshot = start_of([Painted, Plain], [(150, 120, 0), (600, 420, 90)])
    frame = Renderer(800, 600).draw(snapshot)
    assert frame.shape == (600, 800, 3) and frame.dtype == np.uint8
    assert pixel(frame, *on_hull(150, 120, 0), 600) == BODY
    assert pixel(frame, *on_hull(600, 420, 90), 600) == DEFAULT_BODY_COLOR
    assert pixel(frame, 400, 250, 600) == BACKGROUND  # nothing between them
    assert pixel(frame, 600, 120, 600) == BACKGROUND


def test_scaled_frame_has_the_scaled_size_and_the_tanks_where_scaled() -> None:
    snapshot = start_of([Painted, Plain], [(300, 200, 45), (500, 400, 0)])
    frame = Renderer(800, 600, scale=0.5).draw(snapshot)
    assert frame.shape == (300, 400, 3)
    assert pixel(frame, *on_hull(300, 200, 45), 600, scale=0.5) == BODY
    assert pixel(frame, *on_hull(500, 400, 0), 600, scale=0.5) == DEFAULT_BODY_COLOR


def test_dead_robot_is_not_drawn_but_explodes() -> None:
    snapshot = start_of([Painted, Plain], [(150, 120, 0), (600, 420, 90)])
    dead = dataclasses.replace(snapshot.robots[0], alive=False)
    after = TurnSnapshot(0, 10, (dead, snapshot.robots[1]), ())
    renderer = Renderer(800, 600)
    without = renderer.draw(after).copy()
    assert pixel(without, *on_hull(150, 120, 0), 600) == BACKGROUND
    exploding = renderer.draw(after, deaths={0: 5})
    assert pixel(exploding, 150, 120, 600) != BACKGROUND
    assert pixel(renderer.draw(after, deaths={0: 10 - 80}), 150, 120, 600) == BACKGROUND  # long over


def test_bullets_are_drawn_and_bigger_with_power() -> None:
    snapshot = start_of([Painted, Plain], [(100, 100, 0), (700, 500, 0)])

    def lit(power: float) -> int:
        bullet = BulletSnapshot(0, 400, 300, 0.0, power, "moving", 3)
        frame = Renderer(800, 600).draw(TurnSnapshot(0, 5, snapshot.robots, (bullet,)))
        return int(np.count_nonzero((frame[290:311, 390:411] != BACKGROUND).any(axis=2)))

    assert 0 < lit(0.1) < lit(3.0)


def test_drawing_every_turn_does_not_change_the_battle() -> None:
    _, plain = play(make_battle([Spinner, Spinner], seed=11, max_turns=150))
    battle = make_battle([Spinner, Spinner], seed=11, max_turns=150)
    renderer = Renderer(800, 600, scale=0.25)
    battle.add_observer(lambda snapshot: renderer.draw(snapshot))
    _, drawn = play(battle)
    assert drawn.to_dict() == plain.to_dict()


def test_importing_arena_and_recording_does_not_load_pygame() -> None:
    code = ("import sys, arena, arena.recording; from arena.recording import Recorder; "
            "assert 'pygame' not in sys.modules, 'pygame loaded'")
    subprocess.run([sys.executable, "-c", code], check=True)


def _lit_rows(frame: np.ndarray, color: tuple[int, ...], x: float) -> list[int]:
    """The image rows (y down) where ``color`` shows within 20 px of column ``x``."""
    band = frame[:, int(x) - 20:int(x) + 20]
    return sorted(set(np.nonzero((band == color).all(axis=2))[0].tolist()))


@pytest.mark.parametrize("y", [582, 18])  # a tank touching the top wall, then the bottom wall
def test_a_tank_at_a_wall_has_its_energy_bar_value_and_name_inside_the_image(y: float) -> None:
    from arena.render import _BARS, TEXT_COLOR

    snapshot = start_of([Painted, Plain], [(400, y, 0), (100, 300, 0)])
    frame = Renderer(800, 600).draw(snapshot)
    bar = _lit_rows(frame, _BARS[0], 400)  # the full-energy bar, green
    assert len(bar) >= 4  # all of the 4-px bar is in the picture
    text = _lit_rows(frame, TEXT_COLOR, 400)
    clear_of_tank = [row for row in text if abs((600 - row) - y) > 20]
    runs = 1 + sum(1 for a, b in zip(clear_of_tank, clear_of_tank[1:], strict=False) if b - a > 2)
    assert runs == 2  # the energy value and the name: two lines of text, both drawn


def test_a_hit_explosion_follows_its_victim() -> None:
    from tests.render.helpers import Turret

    snapshots, _ = play(make_battle([Turret, Spinner], seed=3, positions=[(400, 300, 0), (250, 300, 0)],
                                    max_turns=400))
    hits = [(s, b) for s in snapshots for b in s.bullets if b.state == "hit_victim"]
    spots: dict[tuple[float, float], set] = {}  # per bullet (power, heading): where on its victim it is drawn
    places: dict[tuple[float, float], list] = {}  # and where the victim was
    for snapshot, bullet in hits:
        victim = snapshot.robots[bullet.victim]
        spots.setdefault((bullet.power, bullet.heading), set()).add(
            (round(bullet.x - victim.x, 6), round(bullet.y - victim.y, 6)))
        places.setdefault((bullet.power, bullet.heading), []).append((victim.x, victim.y))
    assert spots and all(len(spot) == 1 for spot in spots.values())  # each explosion stays on one spot of it
    assert max(math.dist(p[0], p[-1]) for p in places.values()) > 5  # while the victim drives on
    snapshot, bullet = next((s, b) for s, b in hits if b.frame == 8)
    empty = Renderer(800, 600).draw(TurnSnapshot(snapshot.round, snapshot.time, snapshot.robots, ()))
    frame = Renderer(800, 600).draw(TurnSnapshot(snapshot.round, snapshot.time, snapshot.robots, (bullet,)))
    assert pixel(frame, bullet.x, bullet.y, 600) != pixel(empty, bullet.x, bullet.y, 600)  # drawn there
