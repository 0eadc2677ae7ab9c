"""Rewards: the change in a tank's Robocode score, event rewards such as the seed study's, or a mix.

The score part is read from the engine (``Battle.round_score``), so it is Robocode's own score exactly.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from arena.events import (
    BulletHitEvent,
    DeathEvent,
    Event,
    HitByBulletEvent,
    HitRobotEvent,
    HitWallEvent,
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
