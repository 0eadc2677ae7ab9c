"""``tankarena replay``: a recording as an animation, PNG frames or in a window; and ``battle --watch``."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from tankarena.common import fail

if TYPE_CHECKING:
    from PIL import Image

    from arena import Battle, BattleResults, RobotSnapshot
    from arena.events import Event
    from arena.recording import Recording

GIF_MAX_FPS = 50
"""GIF delays are counted in hundredths of a second, and browsers slow down anything under 20 ms."""


def replay(
    file: Annotated[Path, typer.Argument(
        help="A recording from 'tankarena battle --record', or a Robocode -recordXML file.",
        show_default=False)],
    gif: Annotated[Path | None, typer.Option(
        help="Write an animation here: a GIF, or an animated PNG if the name ends in .png.",
        show_default=False)] = None,
    png_every: Annotated[tuple[int, Path] | None, typer.Option(
        metavar="N DIR", help="Write every Nth turn as a PNG file into DIR.", show_default=False)] = None,
    round_num: Annotated[int | None, typer.Option(
        "--round", help="Only this round (1 is the first) \\[default: all]", show_default=False)] = None,
    step: Annotated[int, typer.Option(help="Put every Nth turn into the animation.")] = 1,
    fps: Annotated[float, typer.Option(
        help="Frames per second of the animation, turns per second in the window.")] = 30.0,
    scale: Annotated[float | None, typer.Option(
        help="Picture size relative to the battlefield \\[default: 1; the window: fit the screen]",
        show_default=False)] = None,
    window: Annotated[bool, typer.Option(
        "--window", help="Watch it in a window: space pauses, right arrow steps, + / - change the speed, "
                         "n skips to the next round, q quits.")] = False,
    paint: Annotated[bool, typer.Option(
        "--paint", help="Draw what the robots painted (recorded with 'tankarena battle --record --paint').")] = False,
) -> None:
    """Replay a recorded battle: as an animation, as PNG frames or in a window (without any: describe it)."""
    if step < 1:
        fail(f"--step must be at least 1, not {step}")
    if not fps > 0:
        fail(f"--fps must be positive, not {fps}")
    if gif is not None and gif.suffix.lower() != ".png" and fps > GIF_MAX_FPS:
        fail(f"a GIF plays at most {GIF_MAX_FPS} frames per second, not {fps:g}: use --step to go faster")
    if scale is not None and not 0 < scale <= 4:
        fail(f"--scale must be between 0 and 4, not {scale}")
    if png_every is not None and png_every[0] < 1:
        fail(f"--png-every needs N of at least 1, not {png_every[0]}")
    if round_num is not None and round_num < 1:
        fail(f"--round counts from 1, not {round_num}")
    recording = _open(file, round_num)
    rounds = recording.round_numbers
    if round_num is not None:
        if round_num - 1 not in rounds:
            fail(f"{file} has no round {round_num}; it has rounds {_round_list(rounds)}")
        rounds = [round_num - 1]
    if gif is None and png_every is None and not window:
        typer.echo(describe(recording, file))
        return
    if paint and not recording.paint:
        typer.echo(f"warning: {file} holds no painting (record with 'tankarena battle --record FILE --paint')",
                   err=True)
    if not paint:
        recording = dataclasses.replace(recording, paint={})
    if png_every is not None:
        every, folder = png_every
        count = _write_pngs(recording, rounds, every, folder, scale or 1.0)
        typer.echo(f"wrote {count} PNG frames to {folder}")
    if gif is not None:
        count = _write_animation(recording, rounds, step, fps, scale or 1.0, gif)
        typer.echo(f"wrote {gif}: {count} frames, {gif.stat().st_size / 1e6:.2f} MB")
    if window:
        _watch_recording(recording, rounds, fps, scale)


def describe(recording: Recording, file: Path) -> str:
    """A few lines about a recording: where it comes from, its robots, rounds and results."""
    settings = recording.settings
    kind = "Robocode -recordXML trace" if recording.source == "robocode-xml" else "tankarena recording"
    seed = f", seed {recording.seed}" if recording.seed is not None else ""
    lines = [f"{file}: {kind}, {settings.width}x{settings.height}{seed}",
             f"robots: {', '.join(recording.names)}",
             f"rounds: {_round_list(recording.round_numbers)} of {settings.num_rounds}, "
             f"{recording.num_frames} recorded turns"
             + (f", {len(recording.paint)} of them with the robots' painting (show it with --paint)"
                if recording.paint else "")]
    for row in (recording.results or {}).get("robots", []):
        won = row.get("firsts", 0)
        lines.append(f"  {row.get('rank', '?')}. {row.get('name')}: {row.get('total_score', 0):.0f} points, "
                     f"won {won} round{'' if won == 1 else 's'}")
    return "\n".join(lines)


def live_outputs(battle: Battle, record: Path | None, watch: bool, tps: float, paint: bool = False
                 ) -> Callable[[BattleResults], None]:
    """Attach ``battle``'s recorder and window (with the robots' painting on if ``paint``); returns what to call
    with the results when it is over. The window passes keyboard and mouse to the robots."""
    if watch and not tps > 0:
        fail(f"--tps must be positive, not {tps}")
    if paint and record is None and not watch:
        fail("--paint shows what the robots paint in the window or the recording: add --watch or --record FILE")
    if paint:
        battle.set_painting(True)
    if record is not None and not record.parent.is_dir():
        fail(f"cannot write the recording {record}: no directory {record.parent}")
    recorder = viewer = None
    if record is not None:
        from arena.recording import Recorder

        recorder = Recorder(battle)
        battle.add_observer(recorder)
    if watch:
        viewer = _open_viewer(battle.settings.width, battle.settings.height, battle.settings.num_rounds, tps,
                              None, battle.send_interactive_event)
        battle.add_observer(viewer)

    def finish(results: BattleResults) -> None:
        if viewer is not None:
            viewer.close()
        if recorder is not None:
            try:
                recorder.save(record, results)  # type: ignore[arg-type]
            except OSError as exc:
                fail(f"cannot write the recording {record}: {exc.strerror or exc}")

    return finish


def _open(file: Path, round_num: int | None) -> Recording:
    from arena.recording import RecordingError, open_recording
    try:
        return open_recording(file, rounds=None if round_num is None else [round_num - 1])
    except RecordingError as exc:
        fail(str(exc))


def _round_list(rounds: list[int]) -> str:
    """0-based rounds as the 1-based text people read ('1-10', or '2, 5')."""
    shown = [r + 1 for r in rounds]
    if shown and shown == list(range(shown[0], shown[-1] + 1)) and len(shown) > 2:
        return f"{shown[0]}-{shown[-1]}"
    return ", ".join(map(str, shown)) or "none"


def _renderer(recording: Recording, scale: float):  # noqa: ANN202 - arena.render is imported lazily
    from arena.render import Renderer
    try:
        settings = recording.settings
        return Renderer(settings.width, settings.height, scale, settings.num_rounds)
    except ImportError as exc:
        fail(str(exc))


def _write_pngs(recording: Recording, rounds: list[int], every: int, folder: Path, scale: float) -> int:
    renderer = _renderer(recording, scale)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        count = 0
        for round_num in rounds:
            deaths = recording.deaths(round_num)
            for frame in recording.frames(round_num)[::every]:
                snapshot = recording.snapshot(frame)
                renderer.save_png(snapshot, folder / f"round{round_num + 1:03d}_turn{snapshot.time:05d}.png",
                                  deaths)
                count += 1
    except OSError as exc:
        fail(f"cannot write PNG frames into {folder}: {exc.strerror or exc}")
    return count


def _write_animation(recording: Recording, rounds: list[int], step: int, fps: float, scale: float,
                     out: Path) -> int:
    """Write a GIF (or an animated PNG for a .png name) with one palette for all frames; returns the count."""
    try:
        from PIL import Image
    except ImportError:
        fail("writing animations needs Pillow: pip install 'tankarena[render]'")
    renderer = _renderer(recording, scale)
    frames = [frame for r in rounds for frame in _with_last(recording.frames(r), step)]
    if not frames:
        fail("there are no turns to animate")

    def picture(frame: int) -> Image.Image:
        snapshot = recording.snapshot(frame)
        return Image.fromarray(renderer.draw(snapshot, recording.deaths(snapshot.round)))

    samples = sorted({frames[round(k * (len(frames) - 1) / 7)] for k in range(8)})
    robots = [robot for r in rounds for robot in recording.snapshot(recording.frames(r)[0]).robots]
    palette = _palette([picture(frame) for frame in samples], robots)
    images = [picture(frame).quantize(palette=palette, dither=Image.Dither.NONE) for frame in frames]
    try:
        images[0].save(out, save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0,
                       **({"format": "PNG"} if out.suffix.lower() == ".png" else {"format": "GIF"}))
    except OSError as exc:
        fail(f"cannot write {out}: {exc.strerror or exc}")
    return len(images)


def _palette(samples: list[Image.Image], robots: list[RobotSnapshot]) -> Image.Image:
    """One palette for a whole animation: the colours the robots are drawn in, the rest from sample frames."""
    from PIL import Image

    from arena.render import palette_colors

    fixed = palette_colors(robots)[:192]
    sheet = Image.new("RGB", (samples[0].width, samples[0].height * len(samples)))
    for i, sample in enumerate(samples):
        sheet.paste(sample, (0, i * sample.height))
    common = sheet.quantize(256 - len(fixed), method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    palette = Image.new("P", (1, 1))
    rest = common.getpalette()[:3 * (256 - len(fixed))]
    palette.putpalette([value for color in fixed for value in color] + rest)
    return palette


def _with_last(frames: range, step: int) -> list[int]:
    """Every ``step``-th frame, and the last one."""
    chosen = list(frames[::step])
    if frames and chosen[-1] != frames[-1]:
        chosen.append(frames[-1])
    return chosen


def _open_viewer(width: int, height: int, num_rounds: int, tps: float, scale: float | None,  # noqa: ANN202
                 on_input: Callable[[Event], None] | None = None):
    try:
        from arena.render import Viewer

        return Viewer(width, height, num_rounds, scale=scale, tps=tps, on_input=on_input)
    except ImportError as exc:
        fail(str(exc))
    except Exception as exc:  # noqa: BLE001 - pygame.error without a display; pygame is imported lazily
        fail(f"cannot open a window ({exc}); set DISPLAY, or use 'tankarena replay --gif' instead")


def _watch_recording(recording: Recording, rounds: list[int], tps: float, scale: float | None) -> None:
    viewer = _open_viewer(recording.settings.width, recording.settings.height, recording.settings.num_rounds,
                          tps, scale)
    for round_num in rounds:
        deaths = recording.deaths(round_num)
        for frame in recording.frames(round_num):
            if not viewer.show(recording.snapshot(frame), deaths):
                return
    viewer.hold()
