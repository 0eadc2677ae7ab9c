"""Read-only pictures of a battle at one turn, for drawing, recording and observations."""

from __future__ import annotations

from dataclasses import dataclass

from arena.paint import PaintOp

Color = tuple[int, int, int] | None


@dataclass(frozen=True, slots=True)
class RobotSnapshot:
    """One robot at the end of a turn; angles in radians, Robocode headings."""

    name: str
    x: float
    y: float
    heading: float
    gun_heading: float
    radar_heading: float
    velocity: float
    energy: float
    gun_heat: float
    alive: bool
    scan_start: float
    """Radar heading at the start of the last sweep."""
    scan_sweep: float
    """Signed angle the radar swept in the last turn."""
    body_color: Color = None
    gun_color: Color = None
    radar_color: Color = None
    bullet_color: Color = None
    scan_color: Color = None


@dataclass(frozen=True, slots=True)
class BulletSnapshot:
    """One bullet at the end of a turn."""

    owner: int
    """Index of the robot that fired it."""
    x: float
    y: float
    heading: float
    power: float
    state: str
    """'fired', 'moving', 'hit_victim', 'hit_bullet' or 'hit_wall'."""
    frame: int
    """Turns since it was fired, or since it hit something."""
    victim: int | None = None


@dataclass(frozen=True, slots=True)
class TurnSnapshot:
    """The whole battle at the end of a turn (turn 0 is the start of a round)."""

    round: int
    time: int
    robots: tuple[RobotSnapshot, ...]
    bullets: tuple[BulletSnapshot, ...]
    obstacles: tuple[tuple[tuple[float, float], ...], ...] = ()
    """The battle's static obstacles, each a tuple of (x, y) vertices (the same object every turn)."""
    paint: tuple[tuple[PaintOp, ...], ...] = ()
    """What each robot painted this turn (``arena.paint``), in robot order; empty while painting is off."""
