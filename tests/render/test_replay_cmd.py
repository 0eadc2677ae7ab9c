"""``tankarena replay`` and ``tankarena battle --record`` as people use them."""

from __future__ import annotations

import json
import math
import threading
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from arena.recording import Recording
from tankarena.cli import app
from tests.render.helpers import Duel, robocode_xml

Image = pytest.importorskip("PIL.Image")
runner = CliRunner()


def run(*args: object) -> tuple[int, str]:
    result = runner.invoke(app, [str(a) for a in args])
    return result.exit_code, result.output


def test_gif_has_one_frame_per_step_and_the_last_turn(duel: Duel, tmp_path: Path) -> None:
    gif = tmp_path / "round.gif"
    code, output = run("replay", duel.path, "--gif", gif, "--round", 2, "--step", 4, "--scale", 0.25,
                       "--fps", 25)
    assert code == 0, output
    turns = sum(1 for s in duel.snapshots if s.round == 1)
    expected = math.ceil(turns / 4) + (1 if (turns - 1) % 4 else 0)
    with Image.open(gif) as image:
        assert image.n_frames == expected
        assert image.size == (200, 150)
        assert image.info["duration"] == 40
    assert f"{expected} frames" in output


def test_animated_png_for_a_png_name(duel: Duel, tmp_path: Path) -> None:
    out = tmp_path / "round.png"
    code, output = run("replay", duel.path, "--gif", out, "--round", 1, "--step", 50, "--scale", 0.25)
    assert code == 0, output
    with Image.open(out) as image:
        assert image.format == "PNG" and image.n_frames > 1


def test_png_every_n_turns(duel: Duel, tmp_path: Path) -> None:
    folder = tmp_path / "frames"
    code, output = run("replay", duel.path, "--png-every", 100, folder, "--round", 1, "--scale", 0.5)
    assert code == 0, output
    turns = sum(1 for s in duel.snapshots if s.round == 0)
    files = sorted(folder.glob("*.png"))
    assert len(files) == math.ceil(turns / 100)
    assert files[0].name == "round001_turn00000.png"
    with Image.open(files[1]) as image:
        assert image.size == (400, 300)


def test_without_outputs_it_describes_the_recording(duel: Duel) -> None:
    code, output = run("replay", duel.path)
    assert code == 0
    assert "Turret, Plain" in output and "rounds: 1, 2 of 2" in output and "seed 3" in output


def test_a_robocode_trace_replays_too(tmp_path: Path) -> None:
    trace = tmp_path / "trace.xml"
    trace.write_text(robocode_xml())
    gif = tmp_path / "trace.gif"
    code, output = run("replay", trace, "--gif", gif, "--scale", 0.25)
    assert code == 0, output
    with Image.open(gif) as image:
        assert image.n_frames == 3


@pytest.mark.parametrize(("damage", "args", "message"), [
    ("truncated", [], "truncated or corrupt"),
    ("text", [], "neither a tankarena recording nor"),
    ("none", ["--round", 3], "has no round 3"),
    ("none", ["--round", 0], "--round counts from 1"),
    ("none", ["--gif", "x.gif", "--fps", 100], "at most 50 frames per second"),
    ("none", ["--step", 0], "--step must be at least 1"),
])
def test_mistakes_get_one_line_and_a_non_zero_exit(duel: Duel, tmp_path: Path, damage: str, args: list,
                                                   message: str) -> None:
    path = duel.path
    if damage != "none":
        path = tmp_path / "bad.tankrec"
        data = duel.path.read_bytes()
        path.write_bytes(data[: len(data) // 3] if damage == "truncated" else b"hello, world\n")
    code, output = run("replay", path, *args)
    assert code == 2
    assert message in output
    assert output.strip().startswith("error:") and len(output.strip().splitlines()) == 1


def test_battle_record_writes_what_replay_reads(tmp_path: Path) -> None:
    pytest.importorskip("bots.loader")
    out = tmp_path / "battle.tankrec"
    code, output = run("battle", "tests.render.helpers:Turret", "tests.render.helpers:Plain", "--rounds", 2,
                       "--seed", 4, "--record", out, "--json")
    assert code == 0, output
    results = json.loads(output)
    recording = Recording.load(out)
    assert recording.results == results
    assert recording.num_frames == results["total_turns"] + 2  # each round's turn 0 too
    assert run("battle", "tests.render.helpers:Turret", "--record", tmp_path / "no" / "x.tankrec")[0] == 2


def test_battle_watch_runs_the_battle_in_a_window(tmp_path: Path) -> None:
    pytest.importorskip("bots.loader")
    pytest.importorskip("pygame")
    code, output = run("battle", "tests.render.helpers:Turret", "tests.render.helpers:Plain", "--rounds", 1,
                       "--seed", 4, "--watch", "--tps", 100000)
    assert code == 0, output
    assert "Turret" in output


@pytest.mark.timeout(30)
def test_replay_window_plays_and_quits_when_closed(duel: Duel) -> None:
    pygame = pytest.importorskip("pygame")
    stop = threading.Event()

    def close_soon() -> None:  # the user closes the window once it is up
        while not stop.is_set():
            if pygame.display.get_init() and pygame.display.get_surface() is not None:
                pygame.event.post(pygame.event.Event(pygame.QUIT))
            time.sleep(0.05)

    closer = threading.Thread(target=close_soon, daemon=True)
    closer.start()
    try:
        code, output = run("replay", duel.path, "--window", "--fps", 200, "--scale", 0.25)
    finally:
        stop.set()
        closer.join()
    assert code == 0, output
    assert not pygame.display.get_init()
