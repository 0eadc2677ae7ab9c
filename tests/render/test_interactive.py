"""Robocode's interactive events: keyboard and mouse in the watch window reach the robots, in battle coordinates."""

from __future__ import annotations

import pytest

from bots import AdvancedRobot
from tests.render.helpers import Plain, make_battle, play

pygame = pytest.importorskip("pygame")
from arena.render import Viewer  # noqa: E402

pytestmark = pytest.mark.timeout(30)


class Listener(AdvancedRobot):
    """Keeps every interactive event it gets, with the turn it got it."""

    seen: list = []

    def run(self) -> None:
        while True:
            self.execute()

    def _keep(self, event: object) -> None:
        type(self).seen.append((self.get_time(), event))

    on_key_pressed = on_key_released = on_key_typed = _keep
    on_mouse_moved = on_mouse_pressed = on_mouse_released = on_mouse_clicked = on_mouse_dragged = _keep
    on_mouse_wheel_moved = _keep


def post(kind: int, **attributes: object) -> None:
    pygame.event.post(pygame.event.Event(kind, **attributes))


def test_keys_and_mouse_in_the_window_reach_the_robots_in_battlefield_coordinates() -> None:
    battle = make_battle([Listener, Plain], max_turns=6)
    viewer = Viewer(800, 600, scale=0.5, tps=5000, on_input=battle.send_interactive_event)
    battle.add_observer(viewer)
    post(pygame.KEYDOWN, key=pygame.K_a, unicode="a", mod=pygame.KMOD_SHIFT)
    post(pygame.KEYUP, key=pygame.K_a, unicode="a", mod=0)
    post(pygame.KEYDOWN, key=pygame.K_RIGHT, unicode="", mod=0)  # an arrow: the robots', not the window's step
    post(pygame.MOUSEBUTTONDOWN, pos=(100, 50), button=1)
    post(pygame.MOUSEBUTTONUP, pos=(100, 50), button=1)
    post(pygame.MOUSEMOTION, pos=(120, 60), rel=(20, 10), buttons=(0, 0, 0))
    post(pygame.MOUSEWHEEL, x=0, y=1, flipped=False)
    play(battle)
    viewer.close()
    events = [event for _, event in battle.robots[0].controller._round_class.seen]
    names = [type(e).__name__ for e in events]
    assert names == ["KeyPressedEvent", "KeyTypedEvent", "KeyReleasedEvent", "KeyPressedEvent",
                     "MousePressedEvent", "MouseReleasedEvent", "MouseClickedEvent", "MouseMovedEvent",
                     "MouseWheelMovedEvent"]
    pressed = events[0]
    assert pressed.key == "a" and pressed.modifiers == ("shift",)
    assert events[3].key == "right"
    click = events[6]
    assert (click.x, click.y, click.button) == (200.0, 500.0, 1)  # window pixels / scale, y flipped: y up
    assert (events[7].x, events[7].y) == (240.0, 480.0)
    assert events[8].wheel_rotation == -1  # away from the user, negative as in Java
    assert not viewer.paused  # the arrow went to the robots, not to the window's stepping
    turn, first = battle.robots[0].controller._round_class.seen[0]
    assert first.time == turn - 1  # stamped with the turn shown, delivered with the next one


def test_without_robots_listening_the_window_keeps_its_plain_keys() -> None:
    viewer = Viewer(800, 600, scale=0.25, tps=100)
    post(pygame.KEYDOWN, key=pygame.K_SPACE, unicode=" ", mod=0)
    viewer._handle_events()
    assert viewer.paused
    viewer.close()


def test_with_robots_listening_the_window_takes_ctrl_keys() -> None:
    got: list = []
    viewer = Viewer(800, 600, scale=0.25, tps=100, on_input=got.append)
    post(pygame.KEYDOWN, key=pygame.K_SPACE, unicode=" ", mod=0)
    viewer._handle_events()
    assert not viewer.paused and [type(e).__name__ for e in got] == ["KeyPressedEvent", "KeyTypedEvent"]
    post(pygame.KEYDOWN, key=pygame.K_SPACE, unicode=" ", mod=pygame.KMOD_CTRL)
    viewer._handle_events()
    assert viewer.paused and len(got) == 2
    viewer.close()
