"""A laser range finder on a tank, and the ways the robot-learning papers reduce its readings.

:class:`Laser` casts a fan of beams from a tank's centre against the walls, obstacles and other tanks of a
battle's :class:`arena.geometry.ArenaSpace`. Two casters give the same distances: ``"pymunk"`` asks
:meth:`ArenaSpace.ray_cast` once per beam (pymunk segment queries), ``"numpy"`` (the default) intersects all
beams with all edges of the space's shapes at once, about 15 times faster for a 181-beam fan, which is what
makes the papers' learning runs affordable. Optional noise comes from a generator the caller passes.

Reductions: :func:`sector_minima` (the ``000`` paper: 8 sectors of 22.5 degrees, each reduced to its lowest
reading), :func:`angular_minima` (any sector of angles, e.g. the ``002`` paper's front, left, right and
left-front sectors), :func:`wall_angle` (the ``002`` paper's slope: a line fitted to the wall points on one
side), and :class:`SonarGroups` (the ``001`` paper: seven overlapping groups, the minimum of each and their
rates of change, scaled to [0, 1]). Angles are relative to the tank's heading, clockwise, in degrees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import pymunk

from arena import rules
from arena.geometry import OBSTACLE_CATEGORY, TANK_CATEGORY, WALL_CATEGORY, ArenaSpace

ALL_CATEGORIES = WALL_CATEGORY | OBSTACLE_CATEGORY | TANK_CATEGORY
"""What a laser sees by default: walls, obstacles and tanks."""


@dataclass(frozen=True, slots=True)
class LaserSettings:
    """A fan of laser beams: how many, over which angle, how far, how noisy."""

    beams: int = 181
    """Number of beams (181 over 180 degrees: one per degree, both ends included)."""
    fov: float = 180.0
    """Angle the fan covers, in degrees (360: all round, beams spaced 360/beams with none doubled)."""
    facing: float = 0.0
    """Direction of the fan's centre relative to the tank's heading, degrees clockwise."""
    max_range: float = 800.0
    """Longest reading, in pixels (a beam that hits nothing reads this)."""
    noise: float = 0.0
    """Standard deviation of Gaussian noise added to each reading, in pixels (needs a generator)."""
    mask: int = ALL_CATEGORIES
    """The ``arena.geometry`` categories the beams stop on."""
    method: Literal["numpy", "pymunk"] = "numpy"
    """The caster: all beams at once with numpy, or one ``ArenaSpace.ray_cast`` per beam."""

    def __post_init__(self) -> None:
        if self.beams < 1:
            raise ValueError(f"a laser needs at least one beam, not {self.beams}")
        if not 0 < self.fov <= 360:
            raise ValueError(f"the laser's field of view must be in (0, 360] degrees, not {self.fov}")
        if not self.max_range > 0:
            raise ValueError(f"the laser's range must be positive, not {self.max_range}")
        if self.noise < 0:
            raise ValueError(f"the laser's noise cannot be negative, not {self.noise}")
        if self.method not in ("numpy", "pymunk"):
            raise ValueError(f"the laser's method is 'numpy' or 'pymunk', not {self.method!r}")

    @property
    def angles(self) -> np.ndarray:
        """Each beam's direction relative to the heading, degrees clockwise, from left to right."""
        if self.fov >= 360:
            return self.facing - 180.0 + np.arange(self.beams) * (360.0 / self.beams)
        if self.beams == 1:
            return np.array([self.facing])
        return self.facing + np.linspace(-self.fov / 2, self.fov / 2, self.beams)


class Laser:
    """A laser range finder with fixed :class:`LaserSettings`.

    >>> laser = Laser(LaserSettings(beams=8, fov=180))        # doctest: +SKIP
    >>> laser.scan(battle.space, x, y, heading_radians, ignore_tank=0)   # doctest: +SKIP
    """

    def __init__(self, settings: LaserSettings | None = None) -> None:
        self.settings = settings or LaserSettings()
        self.angles = self.settings.angles
        self._offsets = np.radians(self.angles)
        self._static: tuple[int, int, np.ndarray] | None = None

    def scan(self, space: ArenaSpace, x: float, y: float, heading: float, ignore_tank: int | None = None,
             rng: np.random.Generator | None = None) -> np.ndarray:
        """Distances along every beam from (x, y) for a tank heading ``heading`` (radians, Robocode's)."""
        s = self.settings
        directions = heading + self._offsets
        if s.method == "pymunk":
            readings = np.array([space.ray_cast(x, y, float(d), s.max_range, s.mask, ignore_tank)
                                 for d in directions])
        else:
            readings = self._cast(space, x, y, directions, ignore_tank)
        if s.noise > 0:
            if rng is None:
                raise ValueError("a noisy laser needs a numpy Generator: "
                                 "scan(..., rng=np.random.default_rng(seed))")
            readings = np.clip(readings + rng.normal(0.0, s.noise, readings.shape), 0.0, s.max_range)
        return readings

    def _edges(self, space: ArenaSpace, ignore_tank: int | None) -> np.ndarray:
        """The edges the beams stop on, rows (x0, y0, x1, y1): walls and obstacles (cached), tank boxes."""
        mask = self.settings.mask
        key = (id(space), len(space.obstacles))
        if self._static is None or self._static[:2] != key:
            rows: list[tuple[float, float, float, float]] = []
            for shape in [*space.walls, *space.obstacles]:
                if not shape.filter.categories & mask:
                    continue
                if isinstance(shape, pymunk.Segment):
                    rows.append((shape.a.x, shape.a.y, shape.b.x, shape.b.y))
                else:
                    points = [shape.body.local_to_world(v)
                              for v in shape.get_vertices()]  # type: ignore[union-attr]
                    rows.extend((p.x, p.y, q.x, q.y)
                                for p, q in zip(points, points[1:] + points[:1], strict=True))
            self._static = (*key, np.array(rows, dtype=np.float64).reshape(-1, 4))
        edges = self._static[2]
        if not mask & TANK_CATEGORY:
            return edges
        half = rules.ROBOT_HALF_SIZE
        boxes = []
        space.sync()
        for index, body in enumerate(space.tank_bodies):
            if index == ignore_tank:
                continue
            cx, cy = body.position
            left, right, bottom, top = cx - half, cx + half, cy - half, cy + half
            boxes += [(left, bottom, right, bottom), (right, bottom, right, top), (right, top, left, top),
                      (left, top, left, bottom)]
        return np.vstack([edges, np.array(boxes, dtype=np.float64).reshape(-1, 4)]) if boxes else edges

    def _cast(self, space: ArenaSpace, x: float, y: float, directions: np.ndarray,
              ignore_tank: int | None) -> np.ndarray:
        edges = self._edges(space, ignore_tank)
        max_range = self.settings.max_range
        dx, dy = np.sin(directions)[:, None], np.cos(directions)[:, None]
        ax, ay = edges[:, 0] - x, edges[:, 1] - y
        ex, ey = edges[:, 2] - edges[:, 0], edges[:, 3] - edges[:, 1]
        denominator = dx * ey - dy * ex
        with np.errstate(divide="ignore", invalid="ignore"):
            distance = (ax * ey - ay * ex) / denominator
            along = (ax * dy - ay * dx) / denominator
        hit = (denominator != 0) & (distance >= 0) & (along >= 0) & (along <= 1)
        distance = np.where(hit, distance, max_range)
        return np.minimum(distance.min(axis=1), max_range) if len(edges) else np.full(len(directions),
                                                                                      max_range)


def angular_minima(angles: np.ndarray, readings: np.ndarray, sectors: list[tuple[float, float]],
                   default: float) -> np.ndarray:
    """The lowest reading of the beams in each ``(low, high)`` range of degrees (``default`` if no beam)."""
    out = np.empty(len(sectors))
    for i, (low, high) in enumerate(sectors):
        inside = readings[(angles >= low) & (angles <= high)]
        out[i] = inside.min() if len(inside) else default
    return out


def sector_minima(angles: np.ndarray, readings: np.ndarray, n_sectors: int) -> np.ndarray:
    """The fan split into ``n_sectors`` equal angular sectors, left to right, each reduced to its minimum."""
    low, high = float(angles[0]), float(angles[-1])
    width = (high - low) / n_sectors if high > low else 1.0
    index = np.minimum(((angles - low) / width).astype(int), n_sectors - 1)
    out = np.full(n_sectors, np.inf)
    np.minimum.at(out, index, readings)
    return np.where(np.isinf(out), readings.max(), out)


def wall_angle(angles: np.ndarray, readings: np.ndarray, low: float, high: float,
               max_distance: float) -> float | None:
    """The angle between the heading and a wall seen by the beams in ``[low, high]`` degrees, or None.

    Fits a line (total least squares) to the points those beams hit closer than ``max_distance``; the result
    is in degrees in (-90, 90]: 0 parallel, positive when the wall's line turns clockwise of the heading.
    """
    chosen = (angles >= low) & (angles <= high) & (readings < max_distance)
    if chosen.sum() < 3:
        return None
    theta = np.radians(angles[chosen])
    px, py = readings[chosen] * np.sin(theta), readings[chosen] * np.cos(theta)
    points = np.stack([px - px.mean(), py - py.mean()])
    _, _, vt = np.linalg.svd(points.T, full_matrices=False)
    direction_x, direction_y = vt[0]
    angle = math.degrees(math.atan2(direction_x, direction_y))
    if angle > 90:
        angle -= 180
    elif angle <= -90:
        angle += 180
    return angle


SONAR_GROUPS: dict[str, tuple[float, float]] = {
    "front": (-45.0, 45.0), "front_right": (0.0, 90.0), "right": (45.0, 135.0), "rear_right": (90.0, 180.0),
    "rear_left": (-180.0, -90.0), "left": (-135.0, -45.0), "front_left": (-90.0, 0.0),
}
"""The ``001`` paper's seven overlapping groups round the vehicle: three sides and four corners (degrees)."""


class SonarGroups:
    """The ``001`` preprocessor: group minima and their rates of change, 14 signals in [0, 1].

    A group's proximity is ``1 - min/max_range``; its rate is the change of the group minimum per decision,
    ``0.5 + change / (2 max_change)`` clipped to [0, 1] (0.5: nothing moves; above: it comes closer).
    """

    def __init__(self, angles: np.ndarray, max_range: float, max_change: float = 16.0) -> None:
        self.angles = np.asarray(angles, dtype=np.float64)
        wrapped = (self.angles + 180.0) % 360.0 - 180.0
        self._members = [(wrapped >= lo) & (wrapped <= hi) for lo, hi in SONAR_GROUPS.values()]
        if not all(m.any() for m in self._members):
            raise ValueError("every sonar group needs a beam: use a laser all round (fov=360)")
        self.max_range = max_range
        self.max_change = max_change
        self._last: np.ndarray | None = None

    def reset(self) -> None:
        """Forget the previous reading (a new episode: the first rates are 0.5)."""
        self._last = None

    def minima(self, readings: np.ndarray) -> np.ndarray:
        """Each group's lowest reading, in pixels."""
        return np.array([readings[m].min() for m in self._members])

    def update(self, readings: np.ndarray) -> np.ndarray:
        """The 14 signals for a new reading: 7 proximities, then 7 rates of change."""
        minima = self.minima(readings)
        change = np.zeros_like(minima) if self._last is None else self._last - minima
        self._last = minima
        proximity = 1.0 - np.clip(minima / self.max_range, 0.0, 1.0)
        rate = np.clip(0.5 + change / (2 * self.max_change), 0.0, 1.0)
        return np.concatenate([proximity, rate])
