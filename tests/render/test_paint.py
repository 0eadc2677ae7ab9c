"""Robots' painting (``on_paint``, ``get_graphics``): off by default, drawn, recorded, replayed, from the CLI."""

from __future__ import annotations

import dataclasses
import json
import textwrap
import zipfile
from pathlib import Path

import pytest
from typer.testing import CliRunner

from arena.paint import Graphics, PaintOp
from arena.recording import Recorder, Recording
from bots import AdvancedRobot
from tankarena.cli import app
from tests.render.helpers import Plain, make_battle, play

pytest.importorskip("pygame")
from arena.render import Renderer  # noqa: E402

runner = CliRunner()


class Painter(AdvancedRobot):
    """Paints a see-through disc on itself from on_paint, and a label from run() through get_graphics()."""

    calls = 0

    def run(self) -> None:
        while True:
            g = self.get_graphics()
            g.set_color((255, 255, 0))
            g.draw_string(f"turn {self.get_time()}", 20, 20)
            self.set_turn_right(5)
            self.execute()

    def on_paint(self, g: Graphics) -> None:
        type(self).calls += 1
        g.set_color((255, 0, 0, 128))
        g.fill_circle(self.get_x(), self.get_y(), 30)
        g.set_color((0, 255, 0))
        g.fill_rect(0, 0, 40, 40)


def test_painting_is_off_by_default_and_costs_no_on_paint_call() -> None:
    battle = make_battle([Painter, Plain], max_turns=30)
    snapshots, _ = play(battle)
    assert not battle.painting
    assert all(s.paint == () for s in snapshots)
    controller = battle.robots[0].controller
    assert controller.robot._events.paints is False
    assert controller._round_class.calls == 0  # on_paint never ran (Robocode: painting off by default)


def test_on_paint_runs_once_a_turn_and_what_is_painted_comes_with_the_turn() -> None:
    battle = make_battle([Painter, Plain], max_turns=30)
    battle.set_painting(True)
    snapshots, _ = play(battle)
    robot_class = battle.robots[0].controller._round_class
    assert robot_class.calls == 30  # once per turn: turn 0 and the 29 turns the robot thought after
    turn = snapshots[10]
    painter, plain = turn.paint
    assert plain == ()
    kinds = [op.kind for op in painter]
    assert kinds == ["fill_oval", "fill_rect", "string"]  # on_paint first (an event), then run()'s label
    disc = painter[0]
    assert disc.color == (255, 0, 0, 128)
    x, y = turn.robots[0].x, turn.robots[0].y
    assert disc.values == pytest.approx((x - 30, y - 30, 60, 60))
    assert painter[2].text == f"turn {turn.time}"


def test_get_graphics_drops_calls_while_painting_is_off() -> None:
    g = Graphics()
    g.draw_line(0, 0, 10, 10)
    assert g.take() == ()
    g.enabled = True
    g.set_color((1, 2, 3))
    g.set_stroke(2.5)
    g.draw_line(0, 0, 10, float("nan"))  # Java2D draws nothing for NaN
    g.draw_polygon([0, 10, 20], [0, 10, 0])
    assert g.take() == (PaintOp("draw_polygon", (1, 2, 3, 255), 2.5, (0, 0, 10, 10, 20, 0)),)
    with pytest.raises(ValueError, match="a colour is"):
        g.set_color((1, 2))


def test_the_renderer_draws_paint_in_battlefield_coordinates_y_up() -> None:
    battle = make_battle([Painter, Plain], max_turns=5, positions=[(400, 300, 0), (600, 500, 0)])
    battle.set_painting(True)
    snapshots, _ = play(battle)
    frame = Renderer(800, 600).draw(snapshots[-1])
    assert tuple(frame[600 - 10, 10]) == (0, 255, 0)  # the green square is at the bottom left (y up)
    r, g, b = (int(c) for c in frame[300, 400 + 25])  # the half see-through red disc over the ground
    assert r > 100 and g < 80 and b < 80
    unpainted = Renderer(800, 600).draw(dataclasses.replace(snapshots[-1], paint=()))
    assert tuple(unpainted[600 - 10, 10]) != (0, 255, 0)


def test_a_recording_keeps_the_paint_exactly_and_one_without_has_none(tmp_path: Path) -> None:
    battle = make_battle([Painter, Plain], max_turns=20)
    battle.set_painting(True)
    recorder = Recorder(battle)
    battle.add_observer(recorder)
    snapshots, results = play(battle)
    path = tmp_path / "painted.tkr"
    recorder.save(path, results)
    recording = Recording.load(path)
    assert [recording.snapshot(i).paint for i in range(recording.num_frames)] == [s.paint for s in snapshots]
    assert recording.snapshot(5, paint=False).paint == ()

    plain = make_battle([Plain, Plain], max_turns=5)
    recorder = Recorder(plain)
    plain.add_observer(recorder)
    _, results = play(plain)
    recorder.save(tmp_path / "plain.tkr", results)
    with zipfile.ZipFile(tmp_path / "plain.tkr") as archive:
        assert "paint.json" not in archive.namelist()
    with zipfile.ZipFile(path) as archive:
        rows = json.loads(archive.read("paint.json"))
    assert rows[0][:3] == [0, 0, 4]  # frame 0, robot 0, a fill_oval (arena.paint.KINDS)


BOT_FILE = """
from bots import AdvancedRobot

class Scribbler(AdvancedRobot):
    def run(self):
        while True:
            self.set_ahead(20)
            self.execute()

    def on_paint(self, g):
        g.set_color((0, 0, 255, 200))
        g.set_stroke(3)
        g.draw_oval(self.get_x() - 40, self.get_y() - 40, 80, 80)
        g.draw_string("sandboxed", 30, 30)
"""


def test_battle_record_paint_then_replay_paint_with_a_sandboxed_bot(tmp_path: Path) -> None:
    bot = tmp_path / "scribbler.py"
    bot.write_text(textwrap.dedent(BOT_FILE))
    record = tmp_path / "battle.tkr"
    result = runner.invoke(app, ["battle", f"{bot}:Scribbler", "SittingDuck", "--rounds", "1", "--seed", "2",
                                 "--record", str(record), "--paint"])
    assert result.exit_code == 0, result.output
    recording = Recording.load(record)
    ops = recording.snapshot(10).paint[0]
    assert [op.kind for op in ops] == ["draw_oval", "string"]  # through the sandbox's binary answer
    assert ops[0].color == (0, 0, 255, 200) and ops[0].stroke == 3.0 and ops[1].text == "sandboxed"
    described = runner.invoke(app, ["replay", str(record)])
    assert "with the robots' painting" in described.output
    pngs = tmp_path / "pngs"
    for switch, folder in (("--paint", pngs / "on"), ("--no-paint", pngs / "off")):
        args = ["replay", str(record), "--png-every", "1000", str(folder), "--scale", "1"]
        result = runner.invoke(app, args + ([switch] if switch == "--paint" else []))
        assert result.exit_code == 0, result.output
    from PIL import Image, ImageChops

    on, off = (Image.open(sorted((pngs / kind).iterdir())[1]).convert("RGB") for kind in ("on", "off"))
    assert ImageChops.difference(on, off).getbbox() is not None  # the painting shows only with --paint


def test_paint_needs_a_window_or_a_recording() -> None:
    result = runner.invoke(app, ["battle", "SpinBot", "Walls", "--rounds", "1", "--paint"])
    assert result.exit_code != 0
    assert "--paint shows what the robots paint" in result.output
