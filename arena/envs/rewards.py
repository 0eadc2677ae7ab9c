"""Rewards: the change in a tank's Robocode score, event rewards such as the seed study's, or a mix.

The engine does not publish a robot's score during a round, so :class:`RoundScore` rebuilds it from the
robot's own events with Robocode's scoring rules (``arena/scoring.py``). It is exact but for a killing bullet:
the victim's energy before the hit (which caps the damage score) is taken from the robot's last scan of it.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from arena import rules
from arena.events import (
    BulletHitEvent,
    DeathEvent,
    Event,
    HitByBulletEvent,
    HitRobotEvent,
    HitWallEvent,
    RobotDeathEvent,
    WinEvent,
)


@dataclass(frozen=True, slots=True)
class RewardWeights:
    """How much each thing a tank earns or suffers is worth; the reward is their weighted sum."""

    score: float = 1.0
    """Per point of Robocode round score gained (bullet damage, survival, kill and ram bonuses)."""
    bullet_hit: float = 0.0
    """Per bullet of this tank that hits another tank."""
    hit_by_bullet: float = 0.0
    """Per bullet that hits this tank."""
    hit_robot: float = 0.0
    """Per collision with another tank (whoever rammed whom)."""
    hit_wall: float = 0.0
    """Per collision with a wall."""
    win: float = 0.0
    """Once, for being the last tank standing."""
    death: float = 0.0
    """Once, for dying."""


SCORE_REWARD = RewardWeights()
"""The default: the change in the tank's Robocode score."""
STUDY_REWARD = RewardWeights(score=0.0, bullet_hit=3.0, hit_by_bullet=-3.0, hit_robot=-2.0, hit_wall=-2.0)
"""The seed study's event rewards: bullet hits enemy +3, hit by bullet -3, hit by robot -2, hit a wall -2."""
REWARD_PRESETS = {"score": SCORE_REWARD, "events": STUDY_REWARD}
"""The names the environments accept for ``reward``."""


def reward_weights(reward: str | RewardWeights) -> RewardWeights:
    """The weights for a preset name or the weights themselves."""
    if isinstance(reward, RewardWeights):
        return reward
    try:
        return REWARD_PRESETS[reward]
    except KeyError:
        raise ValueError(f"reward must be one of {sorted(REWARD_PRESETS)} or a RewardWeights, "
                         f"not {reward!r}") from None


class RoundScore:
    """One robot's Robocode score in the current round, rebuilt from its events."""

    __slots__ = ("robot_count", "total", "_damage_dealt")

    def __init__(self, robot_count: int) -> None:
        self.robot_count = robot_count
        self.total = 0.0
        self._damage_dealt: defaultdict[str, float] = defaultdict(float)

    def update(self, events: Sequence[Event], last_energy: Callable[[str], float | None]) -> float:
        """Score a turn's events; ``last_energy(name)`` is an enemy's energy at its last scan."""
        gained = 0.0
        for event in events:
            if isinstance(event, BulletHitEvent):
                damage = rules.bullet_damage(event.bullet.power)
                if event.energy > 0:
                    score = damage
                else:
                    before = last_energy(event.name)
                    score = damage if before is None else min(damage, before)
                self._damage_dealt[event.name] += score
                gained += score
                if event.energy <= 0:
                    gained += rules.bullet_kill_bonus(self._damage_dealt[event.name])
            elif isinstance(event, HitRobotEvent) and event.is_my_fault:
                self._damage_dealt[event.name] += rules.ROBOT_HIT_DAMAGE
                gained += rules.ROBOT_HIT_BONUS
                if event.energy == 0:
                    gained += rules.ram_kill_bonus(self._damage_dealt[event.name])
            elif isinstance(event, RobotDeathEvent):
                gained += rules.SURVIVAL_SCORE
            elif isinstance(event, WinEvent):
                gained += rules.last_survivor_bonus(self.robot_count)
        self.total += gained
        return gained


def event_reward(weights: RewardWeights, events: Sequence[Event]) -> float:
    """The event part of the reward (everything but ``score``) for a batch of events."""
    reward = 0.0
    for event in events:
        if isinstance(event, BulletHitEvent):
            reward += weights.bullet_hit
        elif isinstance(event, HitByBulletEvent):
            reward += weights.hit_by_bullet
        elif isinstance(event, HitRobotEvent):
            reward += weights.hit_robot
        elif isinstance(event, HitWallEvent):
            reward += weights.hit_wall
        elif isinstance(event, WinEvent):
            reward += weights.win
        elif isinstance(event, DeathEvent):
            reward += weights.death
    return reward
