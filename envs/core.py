"""The simulation side of the environments: learner tanks as controllers, one battle stepped per cycle.

:class:`ArenaCore` knows nothing of PettingZoo or Gymnasium. Every learner tank is a
:class:`LearnerController` (the engine's ``Controller`` protocol, no greenlet): it keeps what its robot knows
(status, radar tracks, score) and writes its held action into the shared ``Commands`` before every turn. A
cycle: every live agent's action is set, then the battle advances ``turns_per_action`` turns (fewer if an
agent's episode ends), one turn for all tanks at a time.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from arena import rules
from arena.battle import Battle, BattleSettings, InitialPosition
from arena.controller import Commands, RobotKind, RobotStatics
from arena.events import DeathEvent, Event, RobotStatus, RoundEndedEvent, WinEvent
from envs import macro
from envs.observation import RadarMemory, observation_vector
from envs.rewards import RewardWeights, event_reward, reward_weights

if TYPE_CHECKING:
    from bots.battle import BotSpec

ActionMode = Literal["continuous", "discrete"]
ObservationMode = Literal["vector", "study"]

CONTINUOUS_ACTIONS = ("velocity", "body_turn", "gun_turn", "radar_turn", "fire")
"""The entries of a continuous action, each in [-1, 1]."""
_STILL = (0.0, 0.0, 0.0, 0.0, None)
# what set_action scales by, as module globals (read on every step)
_MAX_VELOCITY, _MAX_TURN_RATE = rules.MAX_VELOCITY, rules.MAX_TURN_RATE
_GUN_TURN_RATE, _RADAR_TURN_RATE = rules.GUN_TURN_RATE, rules.RADAR_TURN_RATE
_MIN_POWER, _POWER_RANGE = rules.MIN_BULLET_POWER, rules.MAX_BULLET_POWER - rules.MIN_BULLET_POWER
_ACTION_SIZE = len(CONTINUOUS_ACTIONS)


@dataclass(frozen=True)
class ArenaConfig:
    """Everything that defines an arena environment (the keyword arguments of the env constructors)."""

    n_agents: int = 1
    """Learner tanks, named ``agent_0``, ``agent_1``, ..."""
    opponents: Sequence[BotSpec] | None = None
    """Bots besides the learners: names (``"SpinBot"``, ``"path/bot.py:Class"``), classes or controllers.
    ``None`` (the default): SpinBot for a single agent, none when agents fight each other."""
    action_mode: ActionMode = "continuous"
    """``"continuous"``: a Box of rates and fire power; ``"discrete"``: the seed study's 4 macro actions."""
    observation: ObservationMode = "vector"
    """``"vector"``: the scaled feature vector; ``"study"``: the study's quantised state, Discrete(768)."""
    turns_per_action: int = 1
    """Turns each action is held for (one environment step)."""
    max_cycles: int | None = 3000
    """Steps after which the episode is truncated (PettingZoo); None: only the round's end stops it."""
    reward: str | RewardWeights = "score"
    """``"score"`` (change in Robocode score), ``"events"`` (the seed study's event rewards) or weights."""
    settings: BattleSettings = field(default_factory=lambda: BattleSettings(turn_time_limit=None))
    """Battlefield, rounds and rules. The default has no turn time limit, so runs do not depend on the CPU."""
    positions: Sequence[InitialPosition | None] | None = None
    """Fixed starts (x, y, heading in degrees; None = random), learners first, then opponents."""
    fire_rule: macro.FireRule = macro.FireRule()
    """The gun rule of the discrete mode."""
    obstacles: Sequence[Sequence[tuple[float, float]]] = ()
    """Static obstacles, each a polygon's vertices in battlefield pixels (as ``arena.Battle`` takes them)."""

    def __post_init__(self) -> None:
        if self.n_agents < 1:
            raise ValueError(f"n_agents must be at least 1, not {self.n_agents}")
        if self.opponents is None:  # env() with no arguments plays: one agent against SpinBot
            object.__setattr__(self, "opponents", ("SpinBot",) if self.n_agents == 1 else ())
        if self.n_agents + len(self.opponents) < 2:
            raise ValueError("a battle needs at least two tanks: add opponents or agents")
        if self.action_mode not in ("continuous", "discrete"):
            raise ValueError(f"action_mode must be 'continuous' or 'discrete', not {self.action_mode!r}")
        if self.observation not in ("vector", "study"):
            raise ValueError(f"observation must be 'vector' or 'study', not {self.observation!r}")
        if self.turns_per_action < 1:
            raise ValueError(f"turns_per_action must be at least 1, not {self.turns_per_action}")
        if self.max_cycles is not None and self.max_cycles < 1:
            raise ValueError(f"max_cycles must be at least 1 or None, not {self.max_cycles}")
        reward_weights(self.reward)

    @property
    def weights(self) -> RewardWeights:
        """The reward weights ``reward`` names."""
        return reward_weights(self.reward)

    @property
    def agent_names(self) -> list[str]:
        """The learners' names, which are also their tanks' names in the battle."""
        return [f"agent_{i}" for i in range(self.n_agents)]

    @property
    def robot_count(self) -> int:
        """Tanks in the battle."""
        return self.n_agents + len(self.opponents)


class LearnerController:
    """A tank driven by a learner: the engine's controller, holding one action at a time."""

    kind = RobotKind.ADVANCED

    def __init__(self, name: str, config: ArenaConfig) -> None:
        self.name = name
        self.failure: str | None = None
        self.config = config
        self.discrete = config.action_mode == "discrete"
        self.commands = Commands()
        self.status: RobotStatus | None = None
        self.opponent_names: list[str] = []
        """The other tanks' names in battle order (set by the core when it builds a battle)."""
        self.opponent_indices: list[int] = []
        """Their battle indices."""
        self.memory = RadarMemory([], [])
        self.read_score: Callable[[], float] = lambda: 0.0
        """This tank's Robocode score so far in the round, read from the engine (set by the core)."""
        self.score = 0.0
        self.alive = True
        self.won = False
        self.round_ended = False
        self.finished = False
        self.gained = 0.0
        self.events: list[Event] = []
        self._width = float(config.settings.width)
        self._height = float(config.settings.height)
        self._macro = 0
        """The held macro action (discrete mode)."""
        self._rates: tuple[float, float, float, float, float | None] = _STILL
        """The held velocity, turn rates and fire power (continuous mode)."""

    # --- the engine's side ----------------------------------------------------------------------------------
    def start_round(self, statics: RobotStatics, commands: Commands, status: RobotStatus) -> None:
        """A new round: forget the last one; turn gun and radar independently of the body."""
        self.commands = commands
        commands.adjust_gun_for_body_turn = True
        commands.adjust_radar_for_gun_turn = True
        commands.adjust_radar_for_body_turn = True
        commands.adjust_radar_for_body_turn_set = True
        self.status = status
        self.memory = RadarMemory(self.opponent_names, self.opponent_indices)
        self.score = 0.0
        self.alive = True
        self.won = self.round_ended = self.finished = False
        self.gained = 0.0
        self.events = []
        self._macro, self._rates = 0, _STILL

    def think(self, status: RobotStatus, events: Sequence[Event]) -> None:
        """Take in the turn's status and events; the environment decides the next commands."""
        self.status = status
        if events:
            self._absorb(events)

    def round_over(self, events: Sequence[Event]) -> None:
        """The round is over for this tank (it died, or the round ended)."""
        self.finished = True
        if events:
            self._absorb(events)

    def _absorb(self, events: Sequence[Event]) -> None:
        score = self.read_score()
        self.gained += score - self.score
        self.score = score
        assert self.status is not None
        self.memory.update(self.status, events)
        self.events.extend(events)
        for event in events:
            if isinstance(event, DeathEvent):
                self.alive = False
            elif isinstance(event, WinEvent):
                self.won = True
            elif isinstance(event, RoundEndedEvent):
                self.round_ended = True

    # --- the environment's side -----------------------------------------------------------------------------
    @property
    def episode_over(self) -> bool:
        """Dead, or the round's end condition was met."""
        return not self.alive or self.round_ended

    def set_action(self, action: Any) -> None:
        """Hold ``action`` from now on (a macro action index, or a continuous vector in [-1, 1])."""
        if self.discrete:
            index = int(action)
            if not 0 <= index < macro.NUM_ACTIONS:
                raise ValueError(f"a discrete action is 0..{macro.NUM_ACTIONS - 1}, not {action!r}")
            self._macro = index
            return
        values = action.tolist() if isinstance(action, np.ndarray) else [float(v) for v in action]
        if len(values) != _ACTION_SIZE:
            raise ValueError(f"a continuous action has {_ACTION_SIZE} entries {CONTINUOUS_ACTIONS}, not {len(values)}")
        velocity, body, gun, radar, fire = [(-1.0 if v < -1.0 else 1.0 if v > 1.0 else v) if v == v else 0.0
                                            for v in values]
        self._rates = (velocity * _MAX_VELOCITY, body * _MAX_TURN_RATE, gun * _GUN_TURN_RATE,
                       radar * _RADAR_TURN_RATE, _MIN_POWER + fire * _POWER_RANGE if fire > 0 else None)

    def write_commands(self) -> None:
        """Write one turn of the held action into the commands the engine reads next turn."""
        c = self.commands
        if self.discrete:
            status = self.status
            assert status is not None
            orders = macro.orders(self._macro, status.x, status.y, status.heading_radians,
                                  status.gun_heading_radians, status.radar_heading_radians, status.gun_heat,
                                  status.energy, self.memory.nearest(status.x, status.y), status.time,
                                  self._width, self._height, self.config.fire_rule)
            c.distance_remaining = orders.distance
            c.max_velocity = rules.MAX_VELOCITY
            c.body_turn_remaining = orders.body_turn
            c.gun_turn_remaining = orders.gun_turn
            c.radar_turn_remaining = orders.radar_turn
            c.fire_power = orders.fire_power
            return
        velocity, body, gun, radar, power = self._rates
        c.max_velocity = abs(velocity)
        c.distance_remaining = math.copysign(math.inf, velocity) if velocity else 0.0
        c.body_turn_remaining = body
        c.gun_turn_remaining = gun
        c.radar_turn_remaining = radar
        c.fire_power = power

    def stand_still(self) -> None:
        """Stop moving, turning and firing (used when the round is played out without the learner)."""
        c = self.commands
        c.distance_remaining = c.body_turn_remaining = c.gun_turn_remaining = c.radar_turn_remaining = 0.0
        c.fire_power = None

    def observation(self) -> np.ndarray | int:
        """What this tank knows now, in the configured observation mode."""
        status = self.status
        assert status is not None
        if self.config.observation == "study":
            enemy = self.memory.nearest(status.x, status.y)
            target = (self._width / 2, self._height / 2) if enemy is None else (enemy.x, enemy.y)
            state = macro.study_state(status.x, status.y, *target, self._width, self._height)
            return macro.state_index(state)
        return observation_vector(status, self.memory, self._width, self._height, self.alive)

    def take_reward(self, weights: RewardWeights, event_weights: bool) -> float:
        """The reward earned since the last call, then start collecting afresh."""
        reward = weights.score * self.gained
        if event_weights:
            reward += event_reward(weights, self.events)
        self.gained = 0.0
        self.events = []
        return reward


class ArenaCore:
    """One battle with learner tanks and bots, stepped one cycle at a time."""

    def __init__(self, config: ArenaConfig) -> None:
        self.config = config
        self.agent_names = config.agent_names
        self.learners = {name: LearnerController(name, config) for name in self.agent_names}
        self.battle: Battle | None = None
        self.cycles = 0
        self._weights = config.weights
        w = self._weights
        self._event_weights = any((w.bullet_hit, w.hit_by_bullet, w.hit_robot, w.hit_wall, w.win, w.death))

    def reset(self, rng: np.random.Generator, new_battle: bool) -> None:
        """Start the next round, in a new battle (seeded from ``rng``) if asked or if no round is left."""
        battle = self.battle
        if new_battle or battle is None or battle.round_num + 1 >= battle.settings.num_rounds:
            self.close()
            battle = self._new_battle(int(rng.integers(2**63)))
        elif not battle.round_over:
            for learner in self.learners.values():
                learner.stand_still()
            while not battle.round_over:
                battle.step()
        battle.start_round()
        self.cycles = 0

    def close(self) -> None:
        """End the current battle's bots (a battle dropped mid-round would hold them until it is freed)."""
        if self.battle is not None:
            self.battle.close()
            self.battle = None

    def _new_battle(self, seed: int) -> Battle:
        from bots import make_controllers

        config = self.config
        opponents = make_controllers(list(config.opponents), seed=seed)
        battle = Battle(config.settings, [*self.learners.values(), *opponents], seed=seed,
                        positions=config.positions, obstacles=config.obstacles)
        names = battle.names
        for index, learner in enumerate(self.learners.values()):
            learner.read_score = partial(battle.round_score, index)
            learner.opponent_names = [n for i, n in enumerate(names) if i != index]
            learner.opponent_indices = [i for i in range(len(names)) if i != index]
        self.battle = battle
        return battle

    def step(self, actions: Mapping[str, Any]) -> list[str]:
        """Play one cycle: the live agents' ``actions`` held for up to ``turns_per_action`` turns.

        Returns the agents live at the start of the cycle. An agent without an action keeps its last one.
        """
        battle = self.battle
        if battle is None or battle.round_over:
            raise RuntimeError("the episode is over; call reset() first")
        live = [learner for learner in self.learners.values() if not learner.episode_over]
        for learner in live:
            if learner.name in actions:
                learner.set_action(actions[learner.name])
        for _ in range(self.config.turns_per_action):
            for learner in live:
                learner.write_commands()
            battle.step()
            if battle.round_over or any(learner.episode_over for learner in live):
                break
        self.cycles += 1
        return [learner.name for learner in live]

    def transition(self, name: str) -> tuple[np.ndarray | int, float, bool, bool, dict[str, Any]]:
        """Agent ``name``'s observation, reward, terminated, truncated and info after the last cycle.

        Terminated: it died or its round ended. Truncated: ``max_cycles`` reached, or the battle's turn cap.
        The reward is what it earned since the previous call.
        """
        learner = self.learners[name]
        terminated = learner.episode_over
        max_cycles = self.config.max_cycles
        truncated = not terminated and (self.battle.round_over  # type: ignore[union-attr]
                                        or (max_cycles is not None and self.cycles >= max_cycles))
        return (learner.observation(), learner.take_reward(self._weights, self._event_weights), terminated,
                truncated, self.info(name))

    def observe(self, name: str) -> np.ndarray | int:
        """Agent ``name``'s observation now."""
        return self.learners[name].observation()

    def info(self, name: str) -> dict[str, Any]:
        """Per-agent facts that are not observations: round, turn, Robocode round score, whether it won."""
        learner = self.learners[name]
        battle = self.battle
        assert battle is not None
        return {"round": battle.round_num, "turn": battle.time, "score": learner.score,
                "won": learner.won}
