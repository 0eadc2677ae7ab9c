"""Obstacle maps: a small JSON format, its validation, and the built-in maps of the robot-learning tasks.

A map file is one JSON object (coordinates in battlefield pixels, y up, headings in degrees, 0 = north,
clockwise, as everywhere in tankarena)::

    {
      "format": "tankarena-map-1",
      "name": "room",                         # a short name
      "description": "...",                   # one or two sentences
      "width": 600, "height": 400,            # the battlefield (400 to 5000 each); its edges are walls
      "obstacles": [[[x, y], [x, y], ...]],   # convex polygons (3+ vertices, any order) or segments (2)
      "starts": [[left, bottom, right, top]], # start areas: axis-aligned rectangles for the tank's centre
      "start_headings": [0, 360],             # the range of start headings (optional; default any)
      "goals": {"A": [x, y], "B": [x, y]},    # named points (optional): goal seeking's return trips
      "goal_radius": 30,                      # how close the centre must come to reach a goal (optional)
      "door": [[x0, y0], [x1, y1]],           # the doorway (optional): door traversal passes through it
      "parking": [x, y]                       # where a task parks its idle second tank (optional)
    }

A concave shape is written as several convex pieces. ``parking`` exists because a Robocode round ends once a
single tank is left: a one-tank task adds a motionless tank there, closed in by obstacles so that nothing sees
or reaches it. :func:`load_map` reads a file, :func:`builtin_map` a built-in map by name
(:data:`BUILTIN_MAPS`); both validate and raise :class:`MapError` with what is wrong.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from arena import rules

FORMAT = "tankarena-map-1"
"""The format tag of map files."""

Point = tuple[float, float]
Polygon = tuple[Point, ...]


class MapError(ValueError):
    """A map file or map description that cannot be used, with the reason."""


@dataclass(frozen=True, slots=True)
class StartArea:
    """A rectangle the tank's centre may start in."""

    left: float
    bottom: float
    right: float
    top: float

    def contains(self, x: float, y: float) -> bool:
        """Whether (x, y) lies in the rectangle."""
        return self.left <= x <= self.right and self.bottom <= y <= self.top


@dataclass(frozen=True)
class Map:
    """A battlefield with obstacles, start areas and the task's landmarks (see the module docstring)."""

    name: str
    width: int
    height: int
    obstacles: tuple[Polygon, ...] = ()
    starts: tuple[StartArea, ...] = ()
    description: str = ""
    start_headings: tuple[float, float] = (0.0, 360.0)
    goals: Mapping[str, Point] = field(default_factory=dict)
    goal_radius: float = 30.0
    door: tuple[Point, Point] | None = None
    parking: Point | None = None

    def __post_init__(self) -> None:
        _validate(self)

    # --- geometry -------------------------------------------------------------------------------------------
    @property
    def edges(self) -> np.ndarray:
        """Every obstacle edge and the four walls as rows (x0, y0, x1, y1)."""
        w, h = float(self.width), float(self.height)
        rows = [(0.0, 0.0, w, 0.0), (w, 0.0, w, h), (w, h, 0.0, h), (0.0, h, 0.0, 0.0)]
        for poly in self.obstacles:
            if len(poly) == 2:
                rows.append((*poly[0], *poly[1]))
            else:
                rows.extend((*poly[i], *poly[(i + 1) % len(poly)]) for i in range(len(poly)))
        return np.array(rows, dtype=np.float64)

    def clearance(self, x: float, y: float) -> float:
        """Distance from (x, y) to the nearest wall or obstacle edge; negative inside an obstacle."""
        edges = self.edges
        a, b = edges[:, :2], edges[:, 2:]
        ab = b - a
        p = np.array([x, y])
        t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0, 1)
        nearest = a + t[:, None] * ab
        distance = float(np.min(np.hypot(*(p - nearest).T)))
        inside = any(len(poly) > 2 and _inside_convex(poly, x, y) for poly in self.obstacles)
        outside_field = not (0 <= x <= self.width and 0 <= y <= self.height)
        return -distance if inside or outside_field else distance

    def box_is_free(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether a tank box centred on (x, y), grown by ``margin``, touches no wall or obstacle."""
        half = rules.ROBOT_HALF_SIZE + margin
        if not (half <= x <= self.width - half and half <= y <= self.height - half):
            return False
        box = ((x - half, y - half), (x + half, y - half), (x + half, y + half), (x - half, y + half))
        return not any(_convex_overlap(box, poly) for poly in self.obstacles)

    def sample_start(self, rng: np.random.Generator, margin: float = 4.0,
                     tries: int = 1000) -> tuple[float, float, float]:
        """A random start (x, y, heading in degrees) in a start area, the tank's box clear of obstacles."""
        if not self.starts:
            raise MapError(f"map {self.name!r} has no start areas")
        lo, hi = self.start_headings
        for _ in range(tries):
            area = self.starts[int(rng.integers(len(self.starts)))]
            x = float(rng.uniform(area.left, area.right))
            y = float(rng.uniform(area.bottom, area.top))
            if self.box_is_free(x, y, margin):
                return x, y, float(rng.uniform(lo, hi)) % 360.0
        raise MapError(f"map {self.name!r}: no free start spot found in {tries} tries; widen its start areas")

    # --- the file format ------------------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The map as the JSON object of the file format."""
        data: dict[str, Any] = {
            "format": FORMAT, "name": self.name, "description": self.description, "width": self.width,
            "height": self.height, "obstacles": [[list(p) for p in poly] for poly in self.obstacles],
            "starts": [[s.left, s.bottom, s.right, s.top] for s in self.starts],
            "start_headings": list(self.start_headings),
        }
        if self.goals:
            data["goals"] = {k: list(v) for k, v in self.goals.items()}
            data["goal_radius"] = self.goal_radius
        if self.door is not None:
            data["door"] = [list(self.door[0]), list(self.door[1])]
        if self.parking is not None:
            data["parking"] = list(self.parking)
        return data

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], source: str = "map") -> Map:
        """A map from the JSON object of the file format."""
        if not isinstance(data, Mapping):
            raise MapError(f"{source}: a map is a JSON object, not {type(data).__name__}")
        if data.get("format", FORMAT) != FORMAT:
            raise MapError(f"{source}: format {data.get('format')!r} is not {FORMAT!r}")
        unknown = set(data) - _KEYS
        if unknown:
            raise MapError(f"{source}: unknown keys {sorted(unknown)}; a map has {sorted(_KEYS)}")
        try:
            return cls(
                name=str(data.get("name", source)), width=int(data["width"]), height=int(data["height"]),
                obstacles=tuple(tuple(_point(p) for p in poly) for poly in data.get("obstacles", [])),
                starts=tuple(StartArea(*(float(v) for v in s)) for s in data.get("starts", [])),
                description=str(data.get("description", "")),
                start_headings=_pair(data.get("start_headings", (0.0, 360.0))),
                goals={str(k): _point(v) for k, v in data.get("goals", {}).items()},
                goal_radius=float(data.get("goal_radius", 30.0)),
                door=None if data.get("door") is None else (_point(data["door"][0]), _point(data["door"][1])),
                parking=None if data.get("parking") is None else _point(data["parking"]))
        except MapError as exc:
            raise MapError(f"{source}: {exc}") from None
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise MapError(f"{source}: not a valid map ({type(exc).__name__}: {exc}); see arena.maps for "
                           "the format") from None

    def save(self, path: str | Path) -> None:
        """Write the map as a JSON file."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1) + "\n")


_KEYS = {"format", "name", "description", "width", "height", "obstacles", "starts", "start_headings", "goals",
         "goal_radius", "door", "parking"}


def _point(value: Any) -> Point:
    if len(value) != 2:
        raise MapError(f"a point is [x, y], not {value!r}")
    return float(value[0]), float(value[1])


def _pair(value: Any) -> tuple[float, float]:
    lo, hi = (float(v) for v in value)
    return lo, hi


def _cross(o: Point, a: Point, b: Point) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _inside_convex(poly: Polygon, x: float, y: float) -> bool:
    signs = [_cross(poly[i], poly[(i + 1) % len(poly)], (x, y)) for i in range(len(poly))]
    return all(s > 0 for s in signs) or all(s < 0 for s in signs)


def _convex_overlap(a: Polygon, b: Polygon) -> bool:
    """Separating-axis test of two convex polygons (or a polygon and a segment); touching is no overlap."""
    for poly in (a, b):
        n = len(poly)
        for i in range(n if n > 2 else 1):
            (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % n]
            axis = (y0 - y1, x1 - x0)
            pa = [axis[0] * p[0] + axis[1] * p[1] for p in a]
            pb = [axis[0] * p[0] + axis[1] * p[1] for p in b]
            if max(pa) <= min(pb) or max(pb) <= min(pa):
                return False
    if len(b) == 2:  # a segment also needs the axis along it
        (x0, y0), (x1, y1) = b
        axis = (x1 - x0, y1 - y0)
        pa = [axis[0] * p[0] + axis[1] * p[1] for p in a]
        pb = [axis[0] * p[0] + axis[1] * p[1] for p in b]
        if max(pa) <= min(pb) or max(pb) <= min(pa):
            return False
    return True


def _validate(m: Map) -> None:
    if not rules.MIN_BATTLEFIELD_SIZE <= m.width <= rules.MAX_BATTLEFIELD_SIZE or not (
            rules.MIN_BATTLEFIELD_SIZE <= m.height <= rules.MAX_BATTLEFIELD_SIZE):
        raise MapError(f"map {m.name!r}: the battlefield must be {rules.MIN_BATTLEFIELD_SIZE} to "
                       f"{rules.MAX_BATTLEFIELD_SIZE} pixels each way, not {m.width} x {m.height}")
    for number, poly in enumerate(m.obstacles):
        where = f"map {m.name!r}, obstacle {number}"
        if len(poly) < 2:
            raise MapError(f"{where}: needs 2 vertices (a segment) or 3 or more (a convex polygon)")
        if any(not (0 <= x <= m.width and 0 <= y <= m.height) for x, y in poly):
            raise MapError(f"{where}: a vertex lies outside the {m.width} x {m.height} battlefield")
        if len(poly) > 2:
            turns = [_cross(poly[i], poly[(i + 1) % len(poly)], poly[(i + 2) % len(poly)])
                     for i in range(len(poly))]
            if not (all(t > 0 for t in turns) or all(t < 0 for t in turns)):
                raise MapError(f"{where}: the polygon is not convex (or has repeated or collinear vertices); "
                               "split it into convex pieces")
    for area in m.starts:
        if not (0 <= area.left <= area.right <= m.width and 0 <= area.bottom <= area.top <= m.height):
            raise MapError(f"map {m.name!r}: start area {area} is empty or leaves the battlefield")
    for name, (x, y) in {**m.goals, **({"parking": m.parking} if m.parking else {})}.items():
        if not (0 <= x <= m.width and 0 <= y <= m.height):
            raise MapError(f"map {m.name!r}: {name} ({x}, {y}) lies outside the battlefield")
    if not m.goal_radius > 0:
        raise MapError(f"map {m.name!r}: goal_radius must be positive, not {m.goal_radius}")


def load_map(path: str | Path) -> Map:
    """Read and validate a map file."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise MapError(f"no map file {path}; built-in maps: {', '.join(BUILTIN_MAPS)}") from None
    except json.JSONDecodeError as exc:
        raise MapError(f"{path} is not JSON: {exc}") from None
    return Map.from_dict(data, source=str(path))


def builtin_map(name: str) -> Map:
    """A built-in map by name (see :data:`BUILTIN_MAPS`)."""
    try:
        return Map.from_dict(BUILTIN_MAPS[name], source=f"built-in map {name!r}")
    except KeyError:
        raise MapError(f"no built-in map {name!r}; the built-in maps are {', '.join(BUILTIN_MAPS)}") from None


def resolve_map(spec: str | Map) -> Map:
    """A :class:`Map` as given, a built-in map's name, or a path to a map file."""
    if isinstance(spec, Map):
        return spec
    if spec in BUILTIN_MAPS:
        return builtin_map(spec)
    if spec.endswith(".json") or Path(spec).exists():
        return load_map(spec)
    raise MapError(f"no built-in map or map file {spec!r}; the built-in maps are {', '.join(BUILTIN_MAPS)}")


def _rect(left: float, bottom: float, right: float, top: float) -> list[list[float]]:
    return [[left, bottom], [right, bottom], [right, top], [left, top]]


def _closet(width: float, height: float) -> tuple[list[list[list[float]]], list[float]]:
    """Two segments closing off the top-right corner, and the parking spot inside."""
    side = rules.ROBOT_SIZE + 8
    return ([[[width - side, height], [width - side, height - side]],
             [[width - side, height - side], [width, height - side]]],
            [width - side / 2, height - side / 2])


def _cave() -> dict[str, Any]:
    """An irregular cave: jagged convex rocks along the walls and two outcrops, no right angles."""
    rocks = [
        [[0, 0], [140, 0], [90, 60], [0, 90]],
        [[140, 0], [330, 0], [250, 45]],
        [[330, 0], [520, 0], [470, 70], [380, 40]],
        [[520, 0], [800, 0], [800, 60], [690, 95], [590, 50]],
        [[800, 60], [800, 260], [735, 200], [720, 120]],
        [[800, 260], [800, 470], [700, 390]],
        [[0, 90], [70, 170], [45, 300], [0, 330]],
        [[0, 330], [85, 420], [30, 520], [0, 530]],
        [[140, 600], [100, 545], [210, 505], [320, 600]],
        [[320, 600], [400, 530], [470, 560], [520, 600]],
        [[520, 600], [600, 520], [700, 600]],
        [[250, 230], [340, 200], [390, 270], [300, 330], [230, 300]],
        [[520, 300], [600, 260], [640, 360], [560, 400]],
    ]
    obstacles, parking = _closet(800, 600)
    return {
        "name": "cave", "width": 800, "height": 600,
        "description": "An irregular cave-like map (the 002 paper's cave.png in spirit): jagged rock walls "
                       "and two outcrops, corners of many angles, both concave and convex.",
        "obstacles": rocks + obstacles, "starts": [[120, 120, 220, 220], [430, 130, 560, 220]],
        "parking": parking,
    }


BUILTIN_MAPS: dict[str, dict[str, Any]] = {}
"""The built-in maps as JSON objects of the file format, by name."""


def _builtins() -> None:
    closet, parking = _closet(600, 400)
    BUILTIN_MAPS["room"] = {
        "name": "room", "width": 600, "height": 400,
        "description": "A room for wall following: straight walls, concave corners and a block standing out "
                       "from the bottom wall (two convex corners); the closet at the top right is a third "
                       "block. The tank starts near a wall.",
        "obstacles": [_rect(250, 0, 390, 120), *closet],
        "starts": [[40, 60, 80, 340], [60, 320, 500, 360], [520, 60, 560, 300], [60, 40, 210, 80],
                   [430, 40, 540, 80], [250, 160, 390, 190]], "parking": parking,
    }
    closet, parking = _closet(600, 400)
    BUILTIN_MAPS["door"] = {
        "name": "door", "width": 600, "height": 400,
        "description": "Door traversal (the 000 paper's Fig. 3): a wall across the room with a 72 px door "
                       "(twice a tank); the tank starts in the shaded left part and must pass the door.",
        "obstacles": [_rect(295, 0, 305, 164), _rect(295, 236, 305, 400), *closet],
        "starts": [[50, 50, 240, 350]], "door": [[300, 164], [300, 236]], "parking": parking,
    }
    BUILTIN_MAPS["cave"] = _cave()
    closet, parking = _closet(800, 600)
    BUILTIN_MAPS["field"] = {
        "name": "field", "width": 800, "height": 600,
        "description": "A cluttered field for goal seeking (the 001 paper's Fig. 2): scattered convex "
                       "obstacles between the corner points A, B, C and D of the return trips.",
        "obstacles": [
            _rect(180, 120, 240, 260), [[300, 330], [380, 300], [360, 400]], _rect(420, 120, 470, 230),
            [[520, 330], [600, 310], [620, 380], [560, 430]], _rect(250, 440, 330, 480),
            [[640, 150], [700, 200], [630, 250]], [[120, 330], [170, 360], [140, 420], [90, 390]],
            _rect(430, 480, 470, 560), *closet],
        "starts": [[50, 50, 110, 110]], "goal_radius": 30,
        "goals": {"A": [80, 80], "B": [720, 500], "C": [80, 500], "D": [720, 80]},
        "parking": parking,
    }


_builtins()


def door_side(door: tuple[Point, Point], x: float, y: float) -> float:
    """Signed distance of (x, y) from the door's line, positive left of the door's first-to-second vertex."""
    (x0, y0), (x1, y1) = door
    return ((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) / math.hypot(x1 - x0, y1 - y0)
