"""The window starts, answers its keys and quits, under SDL's dummy video driver."""

from __future__ import annotations

import pytest

from arena.snapshot import TurnSnapshot
from tests.render.helpers import Duel, Turret, make_battle, play

pygame = pytest.importorskip("pygame")
from arena.render import Viewer  # noqa: E402

pytestmark = pytest.mark.timeout(30)


def press(*keys: int) -> None:
    for key in keys:
        pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=key))


def turns(duel: Duel, round_num: int) -> list[TurnSnapshot]:
    return [s for s in duel.snapshots if s.round == round_num]


def test_window_opens_shows_turns_and_quits_with_q(duel: Duel) -> None:
    viewer = Viewer(800, 600, num_rounds=2, scale=0.5, tps=2000)
    assert pygame.display.get_surface().get_size() == (400, 300)
    first = turns(duel, 0)
    assert all(viewer.show(s) for s in first[:20])
    press(pygame.K_q)
    assert viewer.show(first[20]) is False
    assert viewer.closed and not pygame.display.get_init()
    assert viewer.show(first[21]) is False  # stays closed


def test_space_pauses_right_arrow_steps_and_plus_minus_change_speed(duel: Duel) -> None:
    viewer = Viewer(800, 600, scale=0.25, tps=100)
    first = turns(duel, 0)
    press(pygame.K_SPACE, pygame.K_RIGHT)  # pause, then step: show returns after one turn
    assert viewer.show(first[0]) and viewer.paused
    press(pygame.K_PLUS, pygame.K_PLUS, pygame.K_MINUS, pygame.K_SPACE)  # faster twice, slower once, play
    assert viewer.show(first[1]) and not viewer.paused
    assert viewer.tps == 200
    viewer.close()


def test_n_skips_the_rest_of_the_round(duel: Duel, monkeypatch: pytest.MonkeyPatch) -> None:
    viewer = Viewer(800, 600, scale=0.25, tps=2000)
    drawn: list[tuple[int, int]] = []
    draw = viewer.renderer.draw_surface
    monkeypatch.setattr(viewer.renderer, "draw_surface",
                        lambda snap, deaths=None: drawn.append((snap.round, snap.time)) or draw(snap, deaths))
    first, second = turns(duel, 0), turns(duel, 1)
    viewer.show(first[0])
    press(pygame.K_n)
    for snapshot in first[1:] + second[:3]:
        viewer.show(snapshot)
    assert drawn == [(0, 0), (0, 1), (1, 0), (1, 1), (1, 2)]
    viewer.close()


def test_watching_a_live_battle_leaves_its_result_alone() -> None:
    _, unwatched = play(make_battle([Turret, Turret], seed=5, max_turns=100))
    battle = make_battle([Turret, Turret], seed=5, max_turns=100)
    viewer = Viewer(800, 600, num_rounds=1, scale=0.25, tps=10000)
    battle.add_observer(viewer)
    _, watched = play(battle)
    viewer.close()
    assert watched.to_dict() == unwatched.to_dict()
