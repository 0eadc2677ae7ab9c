"""The study's robot: a pilot that flies any :class:`~brains.base.Brain`, and adapters to enter it in battles.

Each decision the pilot observes the raw state, asks the brain for one of the four macro actions and holds it
for ``turns_per_action`` turns; meanwhile the radar lock and the gun rule of ``envs.macro`` (the same
functions the discrete environments use) keep the radar on the enemy and aim and fire. The rewards collected
while an action is held (the study's event rewards, plus a terminal reward) make one
:class:`~brains.base.Transition`, which a learning pilot hands to ``brain.learn``.

Two adapters, one pilot:

- :class:`BrainController` implements ``arena.Controller`` directly (no greenlet): the fast path for training,
  evaluation and environments.
- :func:`brain_bot_class` wraps a brain as an ``AdvancedRobot`` subclass, so bot specs (``lut:table.npz``,
  ``nn:model.pt``) load like any other bot, in ``tankarena battle``, tournaments and environments.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, replace
from typing import ClassVar

import numpy as np

from arena.controller import Colors, Commands, RobotKind, RobotStatics
from arena.events import DeathEvent, Event, RobotStatus, ScannedRobotEvent, WinEvent
from bots.robot import AdvancedRobot
from brains.base import Brain, Feature, StateLayout, Transition
from brains.lut import LookupTableBrain
from envs import macro
from envs.rewards import STUDY_REWARD, RewardWeights, event_reward

STUDY_LAYOUT = StateLayout(tuple(
    Feature(name, low, high, levels)
    for name, (low, high), levels in zip(("x", "y", "distance", "bearing"), macro.STUDY_RANGES,
                                         macro.STUDY_LEVELS, strict=True)))
"""The study's state layout (``envs.macro``): x 8, y 6, distance 4, absolute bearing 4 = 768 states."""

PILOT_REWARD = replace(STUDY_REWARD, win=10.0, death=-10.0)
"""The study's event rewards (+3 bullet hits the enemy, -3 hit by a bullet, -2 hit by a robot, -2 hits a wall)
plus terminal rewards this project adds: +10 for winning the round, -10 for dying."""
WINNING_REWARD = RewardWeights(score=0.0, win=10.0, death=-10.0)
"""The terminal rewards alone; with :attr:`PilotSettings.energy_reward` the ``winning`` preset."""
REWARD_PRESETS = {"seed": (PILOT_REWARD, 0.0), "winning": (WINNING_REWARD, 0.1)}
"""Reward options by name: (event weights, energy-gap weight). ``seed``: the study's four event rewards and
+-10 at the end. ``winning``: 0.1 per point of energy gained on the enemy (damage dealt, minus damage taken and
energy spent, whatever caused it) and +-10 at the end, so that the reward-optimal policy is the one that wins."""

_SPIN = macro.Orders(0.0, 0.0, 0.0, 2 * math.pi, None)


@dataclass(frozen=True, slots=True)
class PilotSettings:
    """How the study's robot plays, the same for every brain."""

    turns_per_action: int = 10
    """Turns each chosen macro action is held before the next decision (one transition per decision)."""
    rewards: RewardWeights = PILOT_REWARD
    """The reward of each event (``score`` must be 0: the pilot pays event rewards only)."""
    fire: macro.FireRule = field(default_factory=macro.FireRule)
    """The shared gun rule (aim and power)."""
    energy_reward: float = 0.0
    """Reward per point the energy gap (own energy minus the enemy's last scanned energy) grows, paid at every
    decision and at the end of the round."""

    def __post_init__(self) -> None:
        if self.turns_per_action < 1:
            raise ValueError(f"an action is held for at least one turn, not {self.turns_per_action}")
        if self.rewards.score != 0:
            raise ValueError("the pilot pays event rewards only; set RewardWeights(score=0.0, ...)")
        if not math.isfinite(self.energy_reward):
            raise ValueError(f"the energy reward must be a finite number, not {self.energy_reward}")

    @classmethod
    def preset(cls, rewards: str, **settings: object) -> PilotSettings:
        """Settings with the reward option ``rewards`` (:data:`REWARD_PRESETS`) and any other fields."""
        if rewards not in REWARD_PRESETS:
            raise ValueError(f"the reward options are {', '.join(REWARD_PRESETS)}, not {rewards!r}")
        weights, energy = REWARD_PRESETS[rewards]
        return cls(rewards=weights, energy_reward=energy, **settings)  # type: ignore[arg-type]

    def to_dict(self) -> dict:
        """A JSON-able form, saved with every trained brain so that it plays as it was trained."""
        return {"turns_per_action": self.turns_per_action, "rewards": asdict(self.rewards),
                "fire": asdict(self.fire), "energy_reward": self.energy_reward}

    @classmethod
    def from_dict(cls, data: dict) -> PilotSettings:
        """The settings :meth:`to_dict` described."""
        fire = dict(data["fire"])
        fire.setdefault("aim", "circular")  # saved before the gun was a setting: it was circular then
        return cls(int(data["turns_per_action"]), RewardWeights(**data["rewards"]), macro.FireRule(**fire),
                   float(data.get("energy_reward", 0.0)))


@dataclass(slots=True)
class RoundStats:
    """What one round of a pilot's play amounted to (one row of a training metrics file)."""

    reward: float = 0.0
    """Sum of every reward of the round."""
    won: bool = False
    """The pilot's robot was the last one standing."""
    decisions: int = 0
    """Actions chosen."""
    td_errors: list[float] = field(default_factory=list)
    """TD error of every update this round."""
    pair_td_errors: list[float] = field(default_factory=list)
    """TD errors of the tracked state-action pair this round."""


class Pilot:
    """The study's robot for one brain: events to rewards, a decision every few turns, orders every turn."""

    def __init__(self, brain: Brain, settings: PilotSettings | None = None, learn: bool = False,
                 explore: bool = False, tracked_pair: tuple[int, int] | None = None) -> None:
        self.brain = brain
        self.settings = settings or PilotSettings()
        self.learn = learn
        """Hand every transition to ``brain.learn``."""
        self.explore = explore
        """Choose actions epsilon-greedily (``brain.epsilon``) instead of greedily."""
        self.tracked_pair = tracked_pair
        """(table row, action) whose TD errors are recorded separately, for the study's e(s) plot."""
        self.visited: set[int] = set()
        """Table rows of the states decided in, over every round this pilot flew."""
        self.stats = RoundStats()
        self._width = self._height = 1.0
        self._reset()

    @property
    def settings(self) -> PilotSettings:
        """How the pilot plays; setting it also reads its gun rule into :attr:`_gun`."""
        return self._settings

    @settings.setter
    def settings(self, settings: PilotSettings) -> None:
        self._settings = settings
        self._gun = macro.Gun(settings.fire)
        self._turns_per_action = settings.turns_per_action

    def _reset(self) -> None:
        self.enemy: macro.EnemyTrack | None = None
        self.action: int | None = None
        self.state: np.ndarray | None = None
        self.pending_reward = 0.0
        self.turns_held = 0
        self.finished = False
        self.last_status: RobotStatus | None = None
        self.energy_gap = 0.0
        """Own energy minus the enemy's when the energy reward was last paid (both start at 100)."""

    def start_round(self, width: float, height: float) -> None:
        """Forget the last round; the battlefield size scales the x and y features."""
        self._width, self._height = width, height
        self._reset()
        self.stats = RoundStats()

    # --- every turn ----------------------------------------------------------------------------------------
    def turn(self, status: RobotStatus, events: Sequence[Event]) -> macro.Orders | None:
        """Take in a turn's status and events; the next turn's orders (``None`` once the round is decided)."""
        if self.finished:
            return None
        self.last_status = status
        self._take_events(status, events)
        if self.finished:
            return None
        enemy = self.enemy
        if enemy is None:
            return _SPIN
        self.turns_held += 1
        if self.action is None or self.turns_held >= self._turns_per_action:
            self._decide(self._observe(status, enemy))
        assert self.action is not None
        return self._gun.orders(self.action, status.x, status.y, status.heading_radians,
                                status.gun_heading_radians, status.radar_heading_radians, status.gun_heat,
                                status.energy, enemy, status.time, self._width, self._height)

    def finish_round(self, events: Sequence[Event]) -> None:
        """The round is over for the pilot: count the last events and learn from the last transition."""
        if self.finished:
            return
        status = self.last_status
        if status is not None:
            self._take_events(status, events)
        if not self.finished and self.state is not None and self.enemy is not None and status is not None:
            # cut off (a turn cap) rather than decided: bootstrap from where the robot is now
            self._decide(self._observe(status, self.enemy))
        self.finished = True

    # --- the parts -----------------------------------------------------------------------------------------
    def _observe(self, status: RobotStatus, enemy: macro.EnemyTrack) -> np.ndarray:
        return np.array(macro.study_state(status.x, status.y, enemy.x, enemy.y, self._width, self._height))

    def _take_events(self, status: RobotStatus, events: Sequence[Event]) -> None:
        if not events:
            return
        decided = rewarded = False
        for event in events:
            kind = type(event)
            if kind is ScannedRobotEvent:
                self.enemy = macro.track_enemy(self.enemy, status.x, status.y, status.heading_radians,
                                               event.bearing_radians, event.distance, event.heading_radians,
                                               event.velocity, event.energy, event.time)
                continue
            rewarded = True  # a turn of nothing but scans (most turns) earns no event reward
            if kind is WinEvent:
                self.stats.won = decided = True
            elif kind is DeathEvent:
                decided = True
        if rewarded:
            reward = event_reward(self._settings.rewards, events)
            self.pending_reward += reward
            self.stats.reward += reward
        if decided:
            self._end()

    def _pay_energy(self, own: float, enemy: float) -> None:
        """The energy reward for the change of the gap since it was last paid."""
        weight = self._settings.energy_reward
        if weight:
            gap = own - enemy
            reward = weight * (gap - self.energy_gap)
            self.energy_gap = gap
            self.pending_reward += reward
            self.stats.reward += reward

    def _decide(self, state: np.ndarray) -> None:
        """Choose the next action; a learning pilot first learns from the transition that just ended."""
        if self.last_status is not None and self.enemy is not None:
            self._pay_energy(self.last_status.energy, self.enemy.energy)
        brain = self.brain
        if type(brain) is LookupTableBrain:
            # the table's act and learn on table rows (C calls when compiled): the same steps, without a
            # Transition or looking the state up three more times
            table = brain
            row = table.layout.index(state)
            next_action = table.act_row(row, self.explore)
            if self.state is not None and self.action is not None and self.learn:
                self._record(table.learn_rows(table.layout.index(self.state), self.action, self.pending_reward, row,
                                              next_action), self.action, self.state)
        else:
            next_action = brain.act(state, self.explore)
            if self.state is not None and self.action is not None and self.learn:
                self._learn(Transition(self.state, self.action, self.pending_reward, state, False, next_action))
            row = brain.layout.index(state)
        self.visited.add(row)
        self.state, self.action = state, next_action
        self.pending_reward = 0.0
        self.turns_held = 0
        self.stats.decisions += 1

    def _end(self) -> None:
        """The round is decided (win or death): the terminal transition, then no more orders."""
        if self.stats.won:
            self._pay_energy(self.last_status.energy if self.last_status is not None else 0.0, 0.0)
        else:
            self._pay_energy(0.0, self.enemy.energy if self.enemy is not None else 100.0)
        if self.state is not None and self.action is not None and self.learn:
            self._learn(Transition(self.state, self.action, self.pending_reward, self.state, True))
        self.pending_reward = 0.0
        self.finished = True

    def _learn(self, transition: Transition) -> None:
        self._record(self.brain.learn(transition), transition.action, transition.state)

    def _record(self, error: float, action: int, state: np.ndarray) -> None:
        """Keep the TD error of an update from ``action`` in ``state``, and apart if it is the tracked pair's."""
        self.stats.td_errors.append(error)
        pair = self.tracked_pair
        if pair is not None and action == pair[1] and self.brain.layout.index(state) == pair[0]:
            self.stats.pair_td_errors.append(error)


_COLORS = {"lut": Colors(body=(40, 120, 200), gun=(230, 230, 230), radar=(40, 120, 200)),
           "nn": Colors(body=(200, 90, 40), gun=(230, 230, 230), radar=(200, 90, 40))}


class BrainController:
    """A brain as an ``arena.Controller``: the pilot writes its orders straight into the engine's commands."""

    kind = RobotKind.ADVANCED

    def __init__(self, brain: Brain, settings: PilotSettings | None = None, name: str | None = None,
                 learn: bool = False, explore: bool = False,
                 tracked_pair: tuple[int, int] | None = None) -> None:
        self.pilot = Pilot(brain, settings, learn=learn, explore=explore, tracked_pair=tracked_pair)
        self.name = name or f"{brain.kind.upper()}Bot"
        self.failure: str | None = None
        self._commands = Commands()

    @property
    def brain(self) -> Brain:
        """The brain being flown."""
        return self.pilot.brain

    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """Set the independent gun and radar, and give the first turn's orders."""
        self._commands = commands
        commands.adjust_gun_for_body_turn = True
        commands.adjust_radar_for_gun_turn = True
        commands.adjust_radar_for_body_turn = True
        commands.adjust_radar_for_body_turn_set = True
        colors = _COLORS.get(self.pilot.brain.kind)
        if colors is not None:
            commands.colors = Colors(colors.body, colors.gun, colors.radar, colors.bullet, colors.scan)
        self.pilot.start_round(statics.battle_field_width, statics.battle_field_height)
        self._write(self.pilot.turn(status, ()))

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """One turn of the pilot."""
        orders = self.pilot.turn(status, events)
        if orders is not None:
            self._write(orders)

    def round_over(self, events: Sequence[Event]) -> None:
        """The last events of the round, and the last transition."""
        self.pilot.finish_round(events)

    def _write(self, orders: macro.Orders | None) -> None:
        if orders is None:
            return
        c = self._commands
        # unpacked, not read by name: from C a tuple subclass iterates cheaper than its fields' descriptors
        c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining, c.fire_power = orders


class BrainBot(AdvancedRobot):
    """A brain as a Robocode-style bot (greedy, not learning); make one with :func:`brain_bot_class`."""

    brain: ClassVar[Brain]
    pilot_settings: ClassVar[PilotSettings]

    def __init__(self) -> None:
        super().__init__()
        self._pending: list[Event] = []

    def run(self) -> None:
        self.set_adjust_gun_for_robot_turn(True)
        self.set_adjust_radar_for_gun_turn(True)
        self.set_adjust_radar_for_robot_turn(True)
        colors = _COLORS.get(self.brain.kind)
        if colors is not None:
            self.set_colors(colors.body, colors.gun, colors.radar)
        pilot = Pilot(self.brain, self.pilot_settings)
        pilot.start_round(self.get_battle_field_width(), self.get_battle_field_height())
        while True:
            events, self._pending = self._pending, []
            orders = pilot.turn(self._status_now(), events)
            if orders is not None:
                self.set_turn_right_radians(orders.body_turn)
                self.set_ahead(orders.distance)
                self.set_turn_gun_right_radians(orders.gun_turn)
                self.set_turn_radar_right_radians(orders.radar_turn)
                if orders.fire_power is not None:
                    self.set_fire(orders.fire_power)
            self.execute()

    def _status_now(self) -> RobotStatus:
        return RobotStatus(
            self.get_energy(), self.get_x(), self.get_y(), self.get_heading_radians(),
            self.get_gun_heading_radians(), self.get_radar_heading_radians(), self.get_velocity(),
            self.get_turn_remaining_radians(), self.get_gun_turn_remaining_radians(),
            self.get_radar_turn_remaining_radians(), self.get_distance_remaining(), self.get_gun_heat(),
            self.get_others(), self.get_num_sentries(), self.get_round_num(), self.get_num_rounds(),
            self.get_time())

    def _collect(self, event: Event) -> None:
        self._pending.append(event)

    on_scanned_robot = on_bullet_hit = on_hit_by_bullet = on_hit_robot = on_hit_wall = _collect


def brain_bot_class(brain: Brain, name: str, settings: PilotSettings | None = None) -> type[BrainBot]:
    """A bot class named ``name`` that plays ``brain`` greedily with the study's pilot."""
    return type(name, (BrainBot,), {"brain": brain, "pilot_settings": settings or PilotSettings(),
                                    "__module__": __name__})
