"""Drawing battles with pygame: frames as RGB arrays or PNGs (headless), and a window to watch them in.

The only module of the project that imports pygame, and only inside functions: running battles never loads it.
Drawing reads snapshots and changes nothing. All drawing goes through a small :class:`DrawBackend` in
battlefield coordinates (pixels, y up): new things (obstacles, laser beams) are a few calls on that backend.
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from arena.events import (
    Event,
    KeyPressedEvent,
    KeyReleasedEvent,
    KeyTypedEvent,
    MouseClickedEvent,
    MouseDraggedEvent,
    MouseEnteredEvent,
    MouseExitedEvent,
    MouseMovedEvent,
    MousePressedEvent,
    MouseReleasedEvent,
    MouseWheelMovedEvent,
)
from arena.paint import PaintOp, ellipse_points
from arena.snapshot import BulletSnapshot, RobotSnapshot, TurnSnapshot

if TYPE_CHECKING:
    import pygame

RGB = tuple[int, int, int]
Point = tuple[float, float]

DEFAULT_BODY_COLOR: RGB = (41, 41, 140)
"""Robocode's colour for a body, gun or radar that a bot leaves uncoloured (0x29298C)."""
DEFAULT_SCAN_COLOR: RGB = (0, 0, 255)
DEFAULT_BULLET_COLOR: RGB = (255, 255, 255)
BACKGROUND: RGB = (24, 24, 24)
TEXT_COLOR: RGB = (230, 230, 230)
SCAN_ALPHA = 51
"""Opacity of the radar sweep (Robocode fills it at 20 %)."""
SCAN_RADIUS = 1200.0
HIT_EXPLOSION_TURNS = 17
"""Turns a bullet's hit explosion lasts (Robocode's 17 frames)."""
DEATH_EXPLOSION_TURNS = 71
"""Turns a robot's death explosion lasts (Robocode's 71 frames)."""
OBSTACLE_COLOR: RGB = (96, 96, 110)
BEAM_COLOR: RGB = (230, 60, 60)


class DrawBackend(Protocol):
    """What battle drawing needs from a canvas; coordinates are battlefield pixels with y up."""

    def fill(self, color: RGB) -> None:
        """Paint the whole canvas."""

    def polygon(self, points: Sequence[Point], color: RGB, alpha: int = 255) -> None:
        """A filled polygon, opaque or see-through."""

    def outline(self, points: Sequence[Point], color: RGB) -> None:
        """A closed one-pixel outline."""

    def circle(self, center: Point, radius: float, color: RGB) -> None:
        """A filled circle; at least one screen pixel across."""

    def line(self, start: Point, end: Point, color: RGB, width: float = 1.0) -> None:
        """A straight line, ``width`` in battlefield pixels."""

    def text(self, position: Point, text: str, color: RGB, size: float, anchor: str = "center",
             alpha: int = 255) -> None:
        """Text of ``size`` battlefield pixels; ``anchor`` is 'center', 'topleft' or 'bottomleft'; kept inside the
        canvas; see-through when ``alpha`` < 255."""

    def lines(self, points: Sequence[Point], color: RGB, width: float = 1.0, closed: bool = False,
              alpha: int = 255) -> None:
        """A polyline ``width`` battlefield pixels wide, opaque or see-through."""


def _pygame() -> Any:
    """pygame, imported on first use (with its greeting off)."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    try:
        import pygame
    except ImportError:
        raise ImportError("drawing needs pygame: pip install 'tankarena[render]'") from None
    return pygame


class PygameBackend:
    """A :class:`DrawBackend` on a pygame surface showing a ``height``-high battlefield at ``scale``."""

    def __init__(self, surface: pygame.Surface, height: float, scale: float) -> None:
        self.pg = _pygame()
        self.pg.font.init()
        self.surface = surface
        self.height = height
        self.scale = scale
        self._overlay = self.pg.Surface(surface.get_size(), self.pg.SRCALPHA)
        self._fonts: dict[int, pygame.font.Font] = {}
        self._texts: dict[tuple[str, RGB, int], pygame.Surface] = {}

    def to_screen(self, point: Point) -> tuple[float, float]:
        """Battlefield (y up) to surface coordinates (y down)."""
        return point[0] * self.scale, (self.height - point[1]) * self.scale

    def fill(self, color: RGB) -> None:
        self.surface.fill(color)

    def polygon(self, points: Sequence[Point], color: RGB, alpha: int = 255) -> None:
        screen = [self.to_screen(p) for p in points]
        if alpha >= 255:
            self.pg.draw.polygon(self.surface, color, screen)
            return
        area = self.pg.draw.polygon(self._overlay, (*color, alpha), screen).clip(self.surface.get_rect())
        self.surface.blit(self._overlay, area, area)
        self._overlay.fill((0, 0, 0, 0), area)

    def outline(self, points: Sequence[Point], color: RGB) -> None:
        self.pg.draw.lines(self.surface, color, True, [self.to_screen(p) for p in points])

    def circle(self, center: Point, radius: float, color: RGB) -> None:
        self.pg.draw.circle(self.surface, color, self.to_screen(center), max(radius * self.scale, 1.0))

    def line(self, start: Point, end: Point, color: RGB, width: float = 1.0) -> None:
        self.pg.draw.line(self.surface, color, self.to_screen(start), self.to_screen(end),
                          max(1, round(width * self.scale)))

    def text(self, position: Point, text: str, color: RGB, size: float, anchor: str = "center",
             alpha: int = 255) -> None:
        pixels = max(11, round(size * self.scale))
        key = (text, color, pixels)
        image = self._texts.get(key)
        if image is None:
            font = self._fonts.get(pixels)
            if font is None:
                font = self._fonts[pixels] = self.pg.font.Font(None, pixels)
            if len(self._texts) > 1000:
                self._texts.clear()
            image = self._texts[key] = font.render(text, True, color)
        if alpha < 255:
            image = image.copy()
            image.set_alpha(alpha)
        x, y = self.to_screen(position)
        at = (round(x), round(y))
        rect = image.get_rect(center=at) if anchor == "center" else image.get_rect(bottomleft=at) \
            if anchor == "bottomleft" else image.get_rect(topleft=at)
        self.surface.blit(image, rect.clamp(self.surface.get_rect()))  # a name at a wall stays in the image

    def lines(self, points: Sequence[Point], color: RGB, width: float = 1.0, closed: bool = False,
              alpha: int = 255) -> None:
        if len(points) < 2:
            return
        screen = [self.to_screen(p) for p in points]
        pixels = max(1, round(width * self.scale))
        if alpha >= 255:
            self.pg.draw.lines(self.surface, color, closed, screen, pixels)
            return
        area = self.pg.draw.lines(self._overlay, (*color, alpha), closed, screen, pixels).clip(
            self.surface.get_rect())
        self.surface.blit(self._overlay, area, area)
        self._overlay.fill((0, 0, 0, 0), area)


# --- what a battle looks like -------------------------------------------------------------------------------
def _local(x: float, y: float, heading: float, points: Sequence[Point]) -> list[Point]:
    """Points given as (right, forward) offsets from (x, y) facing ``heading`` (0 = north, clockwise)."""
    sin, cos = math.sin(heading), math.cos(heading)
    return [(x + u * cos + v * sin, y - u * sin + v * cos) for u, v in points]


def _box(left: float, right: float, back: float, front: float) -> list[Point]:
    return [(left, back), (left, front), (right, front), (right, back)]


def _shade(color: RGB, factor: float) -> RGB:
    """Darker (factor < 1) or lighter (factor > 1, towards white) version of a colour."""
    if factor <= 1:
        return (round(color[0] * factor), round(color[1] * factor), round(color[2] * factor))
    t = min(factor - 1, 1.0)
    return (round(color[0] + (255 - color[0]) * t), round(color[1] + (255 - color[1]) * t),
            round(color[2] + (255 - color[2]) * t))


def _edge(color: RGB) -> RGB:
    """An outline colour that stands out from ``color``."""
    return _shade(color, 1.6) if sum(color) < 384 else _shade(color, 0.45)


def _mix(a: RGB, b: RGB, t: float) -> RGB:
    """``a`` blended towards ``b`` by ``t`` in [0, 1]."""
    return (round(a[0] + (b[0] - a[0]) * t), round(a[1] + (b[1] - a[1]) * t), round(a[2] + (b[2] - a[2]) * t))


_HULL = _box(-13, 13, -15, 15)
_TREADS = (_box(-18, -12, -18, 18), _box(12, 18, -18, 18))
_NOSE = _box(-9, 9, 11, 15)
_GUN = _box(-2.5, 2.5, 0, 24)
_RADAR = [(-7, 0), (-5, 3), (5, 3), (7, 0), (4, 1.5), (-4, 1.5)]
_TURRET_RADIUS = 7.0


def tank_colors(robot: RobotSnapshot) -> dict[str, RGB]:
    """The colours a robot is drawn in: its own, or Robocode's defaults, with the shades made from them."""
    body = robot.body_color or DEFAULT_BODY_COLOR
    gun = robot.gun_color or DEFAULT_BODY_COLOR
    radar = robot.radar_color or DEFAULT_BODY_COLOR
    scan = robot.scan_color or DEFAULT_SCAN_COLOR
    return {"body": body, "tread": _shade(body, 0.55), "nose": _shade(body, 1.35), "body_edge": _edge(body),
            "gun": gun, "gun_edge": _edge(gun), "radar": radar, "radar_edge": _edge(radar),
            "bullet": robot.bullet_color or DEFAULT_BULLET_COLOR, "scan": scan,
            "scan_on_ground": _mix(BACKGROUND, scan, SCAN_ALPHA / 255)}


def draw_scan(backend: DrawBackend, robot: RobotSnapshot) -> None:
    """The radar's sweep of the last turn: a see-through sector in the scan colour."""
    sweep = robot.scan_sweep
    if not robot.alive or sweep == 0:
        return
    steps = max(2, math.ceil(abs(sweep) / 0.05))
    arc = [(robot.x + SCAN_RADIUS * math.sin(robot.scan_start + sweep * i / steps),
            robot.y + SCAN_RADIUS * math.cos(robot.scan_start + sweep * i / steps)) for i in range(steps + 1)]
    backend.polygon([(robot.x, robot.y), *arc], robot.scan_color or DEFAULT_SCAN_COLOR, SCAN_ALPHA)


def draw_tank(backend: DrawBackend, robot: RobotSnapshot) -> None:
    """Body (treads, hull and a lighter nose at the front), gun and radar, each at its own heading."""
    x, y = robot.x, robot.y
    colors = tank_colors(robot)
    for tread in _TREADS:
        track = _local(x, y, robot.heading, tread)
        backend.polygon(track, colors["tread"])
        backend.outline(track, colors["body_edge"])
    hull = _local(x, y, robot.heading, _HULL)
    backend.polygon(hull, colors["body"])
    backend.outline(hull, colors["body_edge"])
    backend.polygon(_local(x, y, robot.heading, _NOSE), colors["nose"])
    barrel = _local(x, y, robot.gun_heading, _GUN)
    backend.polygon(barrel, colors["gun"])
    backend.outline(barrel, colors["gun_edge"])
    backend.circle((x, y), _TURRET_RADIUS + 1, colors["gun_edge"])
    backend.circle((x, y), _TURRET_RADIUS, colors["gun"])
    dish = _local(x, y, robot.radar_heading, _RADAR)
    backend.polygon(dish, colors["radar"])
    backend.outline(dish, colors["radar_edge"])


LABEL_ROOM = 42.0
"""Battlefield pixels a label stack (energy bar and value, or name) needs beside a tank to fit in the image."""


def draw_labels(backend: DrawBackend, robot: RobotSnapshot, height: float = math.inf) -> None:
    """Energy bar and value above the tank, its name below; near the top or bottom wall of a ``height``-high
    field, all of them on the side that has room, so that none is drawn outside the image."""
    x, y = robot.x, robot.y
    side = -1.0 if y + LABEL_ROOM > height else 1.0  # the energy stack above the tank (1) or below it (-1)
    name_side = 1.0 if y - LABEL_ROOM + 6 < 0 else -1.0
    fraction = max(0.0, min(robot.energy / 100.0, 1.0))
    bar = _BARS[0] if fraction > 0.5 else _BARS[1] if fraction > 0.25 else _BARS[2]
    near, far = y + side * 23, y + side * 27
    backend.polygon([(x - 18, near), (x - 18, far), (x + 18, far), (x + 18, near)], _BARS[3])
    if fraction > 0:
        right = x - 18 + 36 * fraction
        backend.polygon([(x - 18, near), (x - 18, far), (right, far), (right, near)], bar)
    backend.text((x, y + side * 35), f"{robot.energy:.1f}", TEXT_COLOR, 13)
    backend.text((x, y + name_side * (29 if name_side != side else 47)), robot.name, TEXT_COLOR, 13)


def draw_bullet(backend: DrawBackend, bullet: BulletSnapshot, color: RGB) -> None:
    """A flying bullet (Robocode's size: radius sqrt(2.5 power)), or its explosion once it hit something."""
    if bullet.state in ("fired", "moving"):
        backend.circle((bullet.x, bullet.y), math.sqrt(2.5 * bullet.power), color)
    elif bullet.state == "hit_wall":
        if bullet.frame < 2:
            backend.circle((bullet.x, bullet.y), 3 - bullet.frame, _SPARK)
    elif bullet.frame < HIT_EXPLOSION_TURNS:
        size = 6 + 8 * math.sqrt(bullet.power)
        draw_explosion(backend, (bullet.x, bullet.y), size, bullet.frame / HIT_EXPLOSION_TURNS)


_FIRE = ((230, 70, 10), (255, 160, 30), (255, 245, 170))
_SPARK = (255, 200, 80)
_BARS = ((0, 200, 0), (230, 200, 0), (220, 30, 30), (70, 70, 70))
_FADE_STEPS = 24


def draw_explosion(backend: DrawBackend, center: Point, size: float, progress: float) -> None:
    """A fireball of radius up to ``size`` that flares up and fades out as ``progress`` goes from 0 to 1."""
    radius = size * min(1.0, 0.35 + 2.5 * progress) * (1.0 - 0.5 * max(0.0, progress - 0.6))
    fade = round(_FADE_STEPS * max(0.0, (progress - 0.3) / 0.7)) / _FADE_STEPS
    for color, part in zip(_FIRE, (1.0, 0.65, 0.35), strict=True):
        backend.circle(center, radius * part, _mix(color, BACKGROUND, fade))


def palette_colors(robots: Sequence[RobotSnapshot]) -> list[RGB]:
    """The colours frames of these robots show, but for anti-aliased text and overlaps: for a GIF palette."""
    fire = [_mix(color, BACKGROUND, step / _FADE_STEPS) for color in _FIRE for step in range(_FADE_STEPS)]
    colors = [BACKGROUND, TEXT_COLOR, _SPARK, *_BARS, *fire]
    for robot in robots:
        colors.extend(tank_colors(robot).values())
    return list(dict.fromkeys(colors))


@dataclass(frozen=True, slots=True)
class Beams:
    """A laser fan to draw: from (x, y), tank heading in radians, beam angles in degrees from it, lengths."""

    x: float
    y: float
    heading: float
    angles: Sequence[float]
    lengths: Sequence[float]


def draw_obstacles(backend: DrawBackend, obstacles: Sequence[Sequence[Point]]) -> None:
    """Obstacles: filled polygons, segments as thick lines."""
    for vertices in obstacles:
        if len(vertices) == 2:
            backend.line(vertices[0], vertices[1], OBSTACLE_COLOR, 3.0)
        else:
            backend.polygon(vertices, OBSTACLE_COLOR)


def draw_beams(backend: DrawBackend, beams: Beams) -> None:
    """Laser beams from the tank's centre to where each one stopped."""
    for angle, length in zip(beams.angles, beams.lengths, strict=True):
        direction = beams.heading + math.radians(angle)
        end = (beams.x + length * math.sin(direction), beams.y + length * math.cos(direction))
        backend.line((beams.x, beams.y), end, BEAM_COLOR)


def draw_paint(backend: DrawBackend, ops: Sequence[PaintOp]) -> None:
    """What a robot painted (``arena.paint``): shapes in their colours and alpha, outlines at their stroke width."""
    for op in ops:
        kind, (r, g, b, alpha), stroke, v = op.kind, op.color, op.stroke, op.values
        if alpha == 0:
            continue
        color = (r, g, b)
        if kind == "line":
            backend.lines([(v[0], v[1]), (v[2], v[3])], color, stroke, False, alpha)
        elif kind in ("draw_rect", "fill_rect"):
            x, y, w, h = v
            corners = [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
            if kind == "fill_rect":
                backend.polygon(corners, color, alpha)
            else:
                backend.lines(corners, color, stroke, True, alpha)
        elif kind in ("draw_oval", "fill_oval"):
            points = ellipse_points(*v)
            if kind == "fill_oval":
                backend.polygon(points, color, alpha)
            else:
                backend.lines(points, color, stroke, True, alpha)
        elif kind in ("draw_arc", "fill_arc"):
            points = ellipse_points(*v)
            if kind == "fill_arc":
                backend.polygon([(v[0] + v[2] / 2, v[1] + v[3] / 2), *points], color, alpha)
            else:
                backend.lines(points, color, stroke, False, alpha)
        elif kind in ("draw_polygon", "fill_polygon"):
            points = list(zip(v[0::2], v[1::2], strict=True))
            if kind == "fill_polygon" and len(points) >= 3:
                backend.polygon(points, color, alpha)
            else:
                backend.lines(points, color, stroke, True, alpha)
        elif kind == "string" and op.text:
            backend.text((v[0], v[1]), op.text, color, v[2], "bottomleft", alpha)


def draw_battle(backend: DrawBackend, snapshot: TurnSnapshot, deaths: Mapping[int, int],
                beams: Sequence[Beams] = (), height: float = math.inf) -> None:
    """A whole turn: ground, obstacles, radar sweeps, laser beams, tanks, bullets, explosions, bars and names
    (kept inside a ``height``-high field), then what the robots painted, if the snapshot has it."""
    backend.fill(BACKGROUND)
    draw_obstacles(backend, snapshot.obstacles)
    robots = snapshot.robots
    for robot in robots:
        draw_scan(backend, robot)
    for fan in beams:
        draw_beams(backend, fan)
    for robot in robots:
        if robot.alive:
            draw_tank(backend, robot)
    for bullet in snapshot.bullets:
        owner = robots[bullet.owner] if 0 <= bullet.owner < len(robots) else None
        draw_bullet(backend, bullet, (owner.bullet_color if owner else None) or DEFAULT_BULLET_COLOR)
    for index, died in deaths.items():
        age = snapshot.time - died
        if 0 <= age < DEATH_EXPLOSION_TURNS and index < len(robots):
            draw_explosion(backend, (robots[index].x, robots[index].y), 40, age / DEATH_EXPLOSION_TURNS)
    for robot in robots:
        if robot.alive:
            draw_labels(backend, robot, height)
    for ops in snapshot.paint:
        draw_paint(backend, ops)


class DeathClock:
    """The turn each robot died in the current round, followed from a stream of snapshots."""

    def __init__(self) -> None:
        self.round = -1
        self.deaths: dict[int, int] = {}
        self._alive: tuple[bool, ...] = ()

    def update(self, snapshot: TurnSnapshot) -> dict[int, int]:
        """Take in the next snapshot; returns this round's deaths so far (robot index -> turn)."""
        if snapshot.round != self.round:
            self.round, self.deaths, self._alive = snapshot.round, {}, ()
        alive = tuple(r.alive for r in snapshot.robots)
        for index, now in enumerate(alive):
            was = self._alive[index] if index < len(self._alive) else True
            if was and not now and index not in self.deaths:
                self.deaths[index] = snapshot.time
        self._alive = alive
        return self.deaths


class Renderer:
    """Draws snapshots of a ``width`` x ``height`` battlefield into an off-screen surface (no display needed).

    >>> frame = Renderer(800, 600, scale=0.5).draw(battle.snapshot())   # doctest: +SKIP
    >>> frame.shape, frame.dtype                                         # doctest: +SKIP
    ((300, 400, 3), dtype('uint8'))
    """

    def __init__(self, width: int, height: int, scale: float = 1.0, num_rounds: int | None = None) -> None:
        if not scale > 0:
            raise ValueError(f"the scale must be positive, not {scale}")
        pg = _pygame()
        self.width, self.height, self.scale, self.num_rounds = width, height, scale, num_rounds
        self.size = (max(1, round(width * scale)), max(1, round(height * scale)))
        self.surface = pg.Surface(self.size)
        self.backend = PygameBackend(self.surface, height, scale)

    def heading(self, snapshot: TurnSnapshot) -> str:
        """The round and turn line at the top of a frame."""
        rounds = f"/{self.num_rounds}" if self.num_rounds else ""
        return f"Round {snapshot.round + 1}{rounds}   Turn {snapshot.time}"

    def draw_surface(self, snapshot: TurnSnapshot, deaths: Mapping[int, int] | None = None,
                     beams: Sequence[Beams] = ()) -> pygame.Surface:
        """Draw a turn onto :attr:`surface` (``deaths``: robot index -> turn it died; ``beams``: laser fans)."""
        draw_battle(self.backend, snapshot, deaths or {}, beams, self.height)
        self.backend.text((6, self.height - 6), self.heading(snapshot), TEXT_COLOR, 18, anchor="topleft")
        return self.surface

    def draw(self, snapshot: TurnSnapshot, deaths: Mapping[int, int] | None = None,
             beams: Sequence[Beams] = ()) -> np.ndarray:
        """A turn as an RGB array of shape (height, width, 3), dtype uint8."""
        surface = self.draw_surface(snapshot, deaths, beams)
        pg = self.backend.pg
        return np.frombuffer(pg.image.tobytes(surface, "RGB"), dtype=np.uint8).reshape(self.size[1],
                                                                                      self.size[0], 3)

    def save_png(self, snapshot: TurnSnapshot, path: str | os.PathLike[str],
                 deaths: Mapping[int, int] | None = None) -> None:
        """Draw a turn and write it as a PNG file."""
        self.backend.pg.image.save(self.draw_surface(snapshot, deaths), os.fspath(path))


class Viewer:
    """A window that shows turns as they come, live from a battle (as its observer) or from a recording.

    Keys: space pauses, right arrow steps one turn, + and - double or halve the speed, n jumps to the next
    round, q or escape closes the window. ``tps`` is the speed in turns per second.

    With ``on_input`` (a live battle's ``send_interactive_event``), the keyboard and the mouse belong to the robots
    (Robocode's interactive events, in battlefield coordinates); the window's keys then need Ctrl held (Ctrl+space,
    Ctrl+right arrow, ...), but for escape.
    """

    def __init__(self, width: int, height: int, num_rounds: int | None = None, scale: float | None = None,
                 tps: float = 30.0, title: str = "tankarena",
                 on_input: Callable[[Event], None] | None = None) -> None:
        if not tps > 0:
            raise ValueError(f"the speed must be a positive number of turns per second, not {tps}")
        pg = self.pg = _pygame()
        pg.display.init()
        driver = pg.display.get_driver()
        if driver in ("offscreen", "dummy") and os.environ.get("SDL_VIDEODRIVER") != driver:
            pg.display.quit()
            raise RuntimeError("no display to open a window on")
        if scale is None:
            info = pg.display.Info()
            fits = [0.9 * info.current_w / width, 0.85 * info.current_h / height] if info.current_w > 0 \
                else []
            scale = min([1.0, *fits])
        self.renderer = Renderer(width, height, scale, num_rounds)
        self.screen = pg.display.set_mode(self.renderer.size)
        self.title = title
        self.tps = tps
        self.paused = False
        self.closed = False
        self._step = False
        self._skip_round: int | None = None
        self._skipped = 0
        self._clock = DeathClock()
        self._due = time.perf_counter()
        self.on_input = on_input
        self._pressed_at: dict[int, tuple[int, int]] = {}
        self._caption()

    def __call__(self, snapshot: TurnSnapshot) -> None:
        """Show a battle's turn (as a battle observer); does nothing once the window is closed."""
        self.show(snapshot)

    def show(self, snapshot: TurnSnapshot, deaths: Mapping[int, int] | None = None) -> bool:
        """Show one turn, waiting for its time (or while paused); False once the window has been closed."""
        tracked = self._clock.update(snapshot)
        if self.closed:
            return False
        if self._skip_round is not None:
            if snapshot.round == self._skip_round:
                self._skipped += 1
                if self._skipped % 200 == 0:
                    self._handle_events()
                return not self.closed
            self._skip_round = None
        self.renderer.draw_surface(snapshot, tracked if deaths is None else deaths)
        self._present()
        self._wait(snapshot.round)
        return not self.closed

    def hold(self) -> None:
        """Keep the window open (still handling keys) until the user closes it."""
        while not self.closed:
            self._handle_events()
            time.sleep(0.02)
        self.close()

    def close(self) -> None:
        """Close the window."""
        self.closed = True
        self.pg.display.quit()

    def _present(self) -> None:
        """Put the last drawn turn on the screen, with a note while paused."""
        if self.paused:
            self.renderer.backend.text((self.renderer.width / 2, self.renderer.height / 2),
                                       "paused: space plays, right arrow steps", TEXT_COLOR, 18)
        self.screen.blit(self.renderer.surface, (0, 0))
        self.pg.display.flip()

    def _wait(self, round_num: int) -> None:
        """Handle keys until this turn's time is up, or while paused until a step or unpause."""
        self._due += 1.0 / self.tps
        while not self.closed:
            self._handle_events(round_num)
            if self._skip_round is not None or self._step:
                self._step = False
                break
            now = time.perf_counter()
            if not self.paused and now >= self._due:
                break
            time.sleep(0.01 if self.paused else min(0.01, self._due - now))
        self._due = max(self._due, time.perf_counter() - 0.25)

    def _handle_events(self, round_num: int | None = None) -> None:
        pg = self.pg
        for event in pg.event.get():
            controls = self.on_input is None or bool(getattr(event, "mod", 0) & pg.KMOD_CTRL)
            if event.type == pg.QUIT or (event.type == pg.KEYDOWN and (
                    event.key == pg.K_ESCAPE or (controls and event.key == pg.K_q))):
                self.close()
                return
            if self.on_input is not None and not (controls and event.type == pg.KEYDOWN):
                for robot_event in self.robot_events(event):
                    self.on_input(robot_event)
            if event.type != pg.KEYDOWN or not controls:
                continue
            if event.key == pg.K_SPACE:
                self.paused = not self.paused
                self._due = time.perf_counter()
                if self.paused:
                    self._present()
            elif event.key == pg.K_RIGHT:
                self.paused = self._step = True
            elif event.key in (pg.K_PLUS, pg.K_EQUALS, pg.K_KP_PLUS):
                self.tps = min(self.tps * 2, 10000.0)
            elif event.key in (pg.K_MINUS, pg.K_KP_MINUS):
                self.tps = max(self.tps / 2, 0.25)
            elif event.key == pg.K_n and round_num is not None:
                self._skip_round = round_num
            else:
                continue
            self._caption()

    def robot_events(self, event: Any) -> list[Event]:
        """A pygame event as the robots' interactive events (Robocode's, in battlefield coordinates)."""
        pg = self.pg
        modifiers = _modifiers(pg, getattr(event, "mod", None))
        if event.type in (pg.KEYDOWN, pg.KEYUP):
            name = pg.key.name(event.key)
            typed = getattr(event, "unicode", "")
            key = typed if typed and typed.isprintable() else name
            if event.type == pg.KEYUP:
                return [KeyReleasedEvent(key=key if len(key) == 1 else name, key_code=event.key, modifiers=modifiers)]
            pressed = KeyPressedEvent(key=key, key_code=event.key, modifiers=modifiers)
            return [pressed, KeyTypedEvent(key=typed, key_code=event.key, modifiers=modifiers)] if typed else [pressed]
        if event.type == pg.MOUSEWHEEL:
            x, y = self._battlefield(pg.mouse.get_pos())
            return [MouseWheelMovedEvent(x=x, y=y, wheel_rotation=-int(event.y), modifiers=modifiers)]
        if event.type in (pg.MOUSEMOTION, pg.MOUSEBUTTONDOWN, pg.MOUSEBUTTONUP):
            x, y = self._battlefield(event.pos)
            if event.type == pg.MOUSEMOTION:
                self._pressed_at.clear()
                buttons = [i + 1 for i, down in enumerate(event.buttons) if down]
                if buttons:
                    return [MouseDraggedEvent(x=x, y=y, button=buttons[0], modifiers=modifiers)]
                return [MouseMovedEvent(x=x, y=y, modifiers=modifiers)]
            if event.button > 3:  # pygame's wheel as buttons 4 and 5: MOUSEWHEEL tells it
                return []
            if event.type == pg.MOUSEBUTTONDOWN:
                self._pressed_at[event.button] = event.pos
                return [MousePressedEvent(x=x, y=y, button=event.button, click_count=1, modifiers=modifiers)]
            released = MouseReleasedEvent(x=x, y=y, button=event.button, click_count=1, modifiers=modifiers)
            if self._pressed_at.pop(event.button, None) == event.pos:
                return [released, MouseClickedEvent(x=x, y=y, button=event.button, click_count=1,
                                                    modifiers=modifiers)]
            return [released]
        entered, left = getattr(pg, "WINDOWENTER", None), getattr(pg, "WINDOWLEAVE", None)
        if event.type in (entered, left) and event.type is not None:
            x, y = self._battlefield(pg.mouse.get_pos())
            return [(MouseEnteredEvent if event.type == entered else MouseExitedEvent)(x=x, y=y)]
        return []

    def _battlefield(self, position: tuple[int, int]) -> tuple[float, float]:
        """A window pixel as battlefield coordinates (y up)."""
        scale = self.renderer.scale
        return position[0] / scale, self.renderer.height - position[1] / scale

    def _caption(self) -> None:
        state = "paused" if self.paused else f"{self.tps:g} turns/s"
        keys = "Ctrl+ space, right arrow, + / -, n, q; the rest go to the robots" if self.on_input is not None \
            else "space, right arrow, + / -, n, q"
        self.pg.display.set_caption(f"{self.title}: {state}  ({keys})")


def _modifiers(pg: Any, mod: int | None) -> tuple[str, ...]:
    """The modifier keys held, by name, from a pygame modifier mask (the keyboard's state if None)."""
    if mod is None:
        mod = pg.key.get_mods()
    return tuple(name for name, mask in (("shift", pg.KMOD_SHIFT), ("ctrl", pg.KMOD_CTRL), ("alt", pg.KMOD_ALT),
                                         ("meta", pg.KMOD_META)) if mod & mask)
