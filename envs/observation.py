"""What a learner's tank knows, as a vector: its own state and what its radar last saw of each opponent.

Everything comes from the robot's own status and events (what a Robocode bot could know), never from pixels or
the engine's hidden state. The layout, the ranges and the meaning of every entry are :data:`OWN_FEATURES` and
:data:`OPPONENT_FEATURES`; the environments' docstrings carry the same table.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from math import atan2, cos, hypot, sin

import numpy as np

from arena import rules
from arena.events import Event, RobotDeathEvent, RobotStatus, ScannedRobotEvent
from envs.macro import EnemyTrack, track_enemy

_MAX_VELOCITY = rules.MAX_VELOCITY
_INITIAL_GUN_HEAT = rules.INITIAL_GUN_HEAT
_FLOAT32 = np.dtype(np.float32)
ENERGY_SCALE = 100.0
"""Energy is divided by this (the start energy) and capped at 2."""
STALE_TURNS = 100
"""Turns since a scan are divided by this and capped at 1 (1 also means never seen)."""


@dataclass(frozen=True, slots=True)
class Feature:
    """One entry of the observation vector."""

    name: str
    low: float
    high: float
    meaning: str


OWN_FEATURES = (
    Feature("x", 0.0, 1.0, "x / battlefield width"),
    Feature("y", 0.0, 1.0, "y / battlefield height"),
    Feature("sin_heading", -1.0, 1.0, "sin of the body heading (0 = north, clockwise)"),
    Feature("cos_heading", -1.0, 1.0, "cos of the body heading"),
    Feature("sin_gun_heading", -1.0, 1.0, "sin of the gun heading"),
    Feature("cos_gun_heading", -1.0, 1.0, "cos of the gun heading"),
    Feature("sin_radar_heading", -1.0, 1.0, "sin of the radar heading"),
    Feature("cos_radar_heading", -1.0, 1.0, "cos of the radar heading"),
    Feature("velocity", -1.0, 1.0, "velocity / 8"),
    Feature("energy", 0.0, 2.0, "energy / 100, capped at 2"),
    Feature("gun_heat", 0.0, 1.0, "gun heat / 3"),
)
"""The tank's own state, first in the vector."""

OPPONENT_FEATURES = (
    Feature("alive", 0.0, 1.0, "1 until the opponent's death is announced"),
    Feature("sin_bearing", -1.0, 1.0, "sin of the bearing to where it was last seen, relative to the body"),
    Feature("cos_bearing", -1.0, 1.0, "cos of that bearing"),
    Feature("distance", 0.0, 1.0, "distance to where it was last seen / battlefield diagonal"),
    Feature("sin_heading", -1.0, 1.0, "sin of its heading when last seen"),
    Feature("cos_heading", -1.0, 1.0, "cos of its heading when last seen"),
    Feature("velocity", -1.0, 1.0, "its velocity when last seen / 8"),
    Feature("energy", 0.0, 2.0, "its energy when last seen / 100, capped at 2"),
    Feature("age", 0.0, 1.0, "turns since it was last seen / 100, capped at 1 (1 = never seen)"),
)
"""Repeated for every other tank in battle order; all but ``alive`` and ``age`` are 0 before it is seen."""


def observation_bounds(opponents: int) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of the observation vector for ``opponents`` other tanks (float32)."""
    features = OWN_FEATURES + OPPONENT_FEATURES * opponents
    return (np.array([f.low for f in features], dtype=np.float32),
            np.array([f.high for f in features], dtype=np.float32))


class RadarMemory:
    """One tank's tracks of the other tanks, updated from its events every turn."""

    __slots__ = ("slots", "tracks", "alive")

    def __init__(self, opponent_names: Sequence[str], opponent_indices: Sequence[int]) -> None:
        self.slots: dict[str, int] = {}
        for slot, (name, index) in enumerate(zip(opponent_names, opponent_indices, strict=True)):
            self.slots[name] = slot
            self.slots[f"#{index + 1}"] = slot  # the name seen when the battle hides enemy names
        self.tracks: list[EnemyTrack | None] = [None] * len(opponent_names)
        self.alive = [True] * len(opponent_names)

    def update(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Record this turn's scans and deaths."""
        for event in events:
            if isinstance(event, ScannedRobotEvent):
                slot = self.slots[event.name]
                self.tracks[slot] = track_enemy(self.tracks[slot], status.x, status.y, status.heading_radians,
                                                event.bearing_radians, event.distance, event.heading_radians,
                                                event.velocity, event.energy, event.time)
            elif isinstance(event, RobotDeathEvent):
                self.alive[self.slots[event.name]] = False

    def last_energy(self, name: str) -> float | None:
        """The energy of the named tank at its last scan, or None if it was never seen."""
        track = self.tracks[self.slots[name]]
        return None if track is None else track.energy

    def nearest(self, x: float, y: float) -> EnemyTrack | None:
        """The track of the nearest opponent still alive, or None before any scan."""
        best: EnemyTrack | None = None
        best_distance = math.inf
        for track, alive in zip(self.tracks, self.alive, strict=True):
            if track is not None and alive:
                distance = (track.x - x) ** 2 + (track.y - y) ** 2
                if distance < best_distance:
                    best, best_distance = track, distance
        return best


def observation_vector(status: RobotStatus, memory: RadarMemory, width: float, height: float,
                       alive: bool) -> np.ndarray:
    """The observation of one tank (see :data:`OWN_FEATURES`, :data:`OPPONENT_FEATURES`)."""
    x, y, heading, time = status.x, status.y, status.heading_radians, status.time
    gun, radar = status.gun_heading_radians, status.radar_heading_radians
    values = [x / width, y / height, sin(heading), cos(heading), sin(gun), cos(gun), sin(radar), cos(radar),
              status.velocity / _MAX_VELOCITY, min(status.energy / ENERGY_SCALE, 2.0) if alive else 0.0,
              min(status.gun_heat / _INITIAL_GUN_HEAT, 1.0)]
    diagonal = hypot(width, height)
    tracks, tracks_alive = memory.tracks, memory.alive
    for k in range(len(tracks)):
        track, opponent_alive = tracks[k], tracks_alive[k]
        if track is None:
            values += (1.0 if opponent_alive else 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
            continue
        dx, dy = track.x - x, track.y - y
        bearing = atan2(dx, dy) - heading
        values += (1.0 if opponent_alive else 0.0, sin(bearing), cos(bearing),
                   min(hypot(dx, dy) / diagonal, 1.0), sin(track.heading), cos(track.heading),
                   track.velocity / _MAX_VELOCITY, min(track.energy / ENERGY_SCALE, 2.0),
                   min((time - track.time) / STALE_TURNS, 1.0))
    # element by element into a float32 array: a C loop in the compiled build (observation.pxd), twice as fast
    # as np.array(values, np.float32) there
    out = np.empty(len(values), _FLOAT32)
    view = out
    for i in range(len(values)):
        view[i] = values[i]
    return out
