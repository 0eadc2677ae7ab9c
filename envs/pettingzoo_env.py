"""The PettingZoo environments: learner tanks in a Robocode battle, as a parallel env and as an AEC env."""

from __future__ import annotations

import warnings
from typing import Any

import gymnasium
import numpy as np
from pettingzoo import AECEnv, ParallelEnv
from pettingzoo.utils import wrappers

from envs import macro
from envs.core import CONTINUOUS_ACTIONS, ArenaConfig, ArenaCore
from envs.observation import observation_bounds

RENDER_FPS = 30
"""Frames per second of the ``"human"`` render mode."""


def observation_space(config: ArenaConfig) -> gymnasium.spaces.Space:
    """The observation space of one agent."""
    if config.observation == "study":
        return gymnasium.spaces.Discrete(macro.NUM_STATES)
    low, high = observation_bounds(config.robot_count - 1)
    return gymnasium.spaces.Box(low, high, dtype=np.float32)


def action_space(config: ArenaConfig) -> gymnasium.spaces.Space:
    """The action space of one agent."""
    if config.action_mode == "discrete":
        return gymnasium.spaces.Discrete(macro.NUM_ACTIONS)
    return gymnasium.spaces.Box(-1.0, 1.0, (len(CONTINUOUS_ACTIONS),), dtype=np.float32)


class ArenaRendering:
    """Drawing for the environments through ``arena.render`` (pygame), imported at the first frame."""

    render_mode: str | None
    core: ArenaCore
    _drawing: Any = None

    def render(self) -> np.ndarray | None:
        """The battle now: an RGB array (``"rgb_array"``), or a frame in a window (``"human"``)."""
        if self.render_mode is None:
            warnings.warn("render() was called without a render_mode; pass render_mode='rgb_array' or "
                          "'human' to the constructor", stacklevel=2)
            return None
        battle = self.core.battle
        if battle is None:
            raise RuntimeError("call reset() before render()")
        settings = self.core.config.settings
        if self._drawing is None:
            from arena import render

            if self.render_mode == "human":
                self._drawing = render.Viewer(settings.width, settings.height, settings.num_rounds,
                                              tps=RENDER_FPS)
            else:
                self._drawing = (render.Renderer(settings.width, settings.height,
                                                 num_rounds=settings.num_rounds), render.DeathClock())
        snapshot = battle.snapshot()
        if self.render_mode == "human":
            self._drawing.show(snapshot)
            return None
        renderer, deaths = self._drawing
        return renderer.draw(snapshot, deaths.update(snapshot))

    def close(self) -> None:
        """End the battle's bots and close the window of the ``"human"`` render mode."""
        self.core.close()
        if self.render_mode == "human" and self._drawing is not None:
            self._drawing.close()
        self._drawing = None


class ArenaParallelEnv(ArenaRendering, ParallelEnv):
    """Learner tanks in a classic Robocode battle, with bots as opponents; every live agent acts every step.

    ## Description
    Each agent is a tank, an ``AdvancedRobot`` (it takes wall damage; gun and radar turn independently of the
    body), in a battle of Robocode 1.9.3.9 rules (``arena.Battle``). One step (a cycle) takes an action from
    every live agent, then the battle advances ``turns_per_action`` turns, all tanks together. Opponents are
    bots (``opponents=["SpinBot", MyBot]``); agents also fight each other.

    ## Action space
    ``action_mode="continuous"``: ``Box(-1, 1, (5,), float32)``, per-turn rates held for the whole step:

    | index | action     | meaning                                                                      |
    |-------|------------|------------------------------------------------------------------------------|
    | 0     | velocity   | target velocity x 8 px/turn (negative: backwards; accelerate 1, brake 2)     |
    | 1     | body_turn  | body turn x 10 deg/turn, right positive (Robocode: at most 10 - 0.75 abs(v)) |
    | 2     | gun_turn   | gun turn x 20 deg/turn                                                       |
    | 3     | radar_turn | radar turn x 45 deg/turn                                                     |
    | 4     | fire       | <= 0: hold fire; > 0: fire power 0.1 + 2.9 x fire as soon as the gun is cool |

    ``action_mode="discrete"``: ``Discrete(4)``, the seed study's macro actions (``envs.macro``): 0
    circle the nearest known opponent clockwise, 1 anticlockwise, 2 drive towards it, 3 away, at full speed.
    Radar and gun are automatic: the radar locks on the opponent (and spins while none is in sight), the gun
    aims head-on (``FireRule(aim="linear")`` or ``"circular"`` to lead) and fires power 3 within 300 px, else 2,
    when the gun is cool, the scan fresh,
    the gun on target and 0.5 energy would remain (``macro.FireRule``, option ``fire_rule``). The policy is
    recomputed every turn of the step.

    ## Observation space
    ``observation="vector"``: ``Box(float32)`` of 11 + 9 x (tanks - 1) entries, from the tank's own status and
    what its radar last saw (never the hidden state of others):

    | index       | observation      | range   | meaning                                                 |
    |-------------|------------------|---------|---------------------------------------------------------|
    | 0           | x                | [0, 1]  | x / battlefield width                                   |
    | 1           | y                | [0, 1]  | y / battlefield height                                  |
    | 2, 3        | sin, cos heading | [-1, 1] | body heading (0 = north, clockwise)                     |
    | 4, 5        | sin, cos gun     | [-1, 1] | gun heading                                             |
    | 6, 7        | sin, cos radar   | [-1, 1] | radar heading                                           |
    | 8           | velocity         | [-1, 1] | velocity / 8                                            |
    | 9           | energy           | [0, 2]  | energy / 100, capped at 2 (0 once dead)                 |
    | 10          | gun_heat         | [0, 1]  | gun heat / 3                                            |
    | 11 + 9k     | alive            | [0, 1]  | opponent k is alive (until its death is announced)      |
    | 12, 13 + 9k | sin, cos bearing | [-1, 1] | bearing to where k was last seen, relative to the body  |
    | 14 + 9k     | distance         | [0, 1]  | distance to where k was last seen / field diagonal      |
    | 15, 16 + 9k | sin, cos heading | [-1, 1] | k's heading when last seen                              |
    | 17 + 9k     | velocity         | [-1, 1] | k's velocity when last seen / 8                         |
    | 18 + 9k     | energy           | [0, 2]  | k's energy when last seen / 100, capped at 2            |
    | 19 + 9k     | age              | [0, 1]  | turns since k was last seen / 100, capped (1 = never)   |

    The opponents k are the other tanks in battle order (agents first, then bots); before k is first seen its
    entries are 0 but ``alive`` and ``age``. ``observation="study"``: ``Discrete(768)``, the seed study's
    quantised state (x 8 levels, y 6, distance to the nearest known opponent 4, absolute bearing to it 4;
    ``macro.state_index``).

    ## Rewards
    ``reward="score"`` (default): the change in the tank's Robocode round score (bullet damage, 50 per
    opponent death survived, the last survivor's bonus, kill and ram bonuses). ``reward="events"``: the seed
    study's event rewards, bullet hits an enemy +3, hit by a bullet -3, collision with a robot -2, hitting a
    wall -2. Or any ``envs.RewardWeights`` (score and events weighted, win and death too).

    ## Starting state
    Robocode's: random positions and headings (or ``positions``), energy 100, gun heat 3.

    ## Episode end
    An episode is one round. An agent's episode terminates when it dies or when the round's end condition is
    met (one tank left); it is truncated after ``max_cycles`` steps. Resets without a seed play the battle's
    successive rounds (``settings.num_rounds``; the rest of an unfinished round is played out with the agents
    standing still), then a new battle; ``reset(seed=...)`` always starts a new battle.

    ## Arguments
    ``parallel_env(n_agents=1, opponents=None, action_mode="continuous", observation="vector",
    turns_per_action=1, max_cycles=3000, reward="score", settings=BattleSettings(turn_time_limit=None),
    positions=None, fire_rule=FireRule(), obstacles=(), render_mode=None)``: see
    :class:`envs.ArenaConfig`. With no arguments, one agent plays SpinBot (``opponents=None``: SpinBot for
    one agent, no bots when agents fight each other).
    ``render_mode``: None, ``"rgb_array"`` (``render()`` returns the battle as an RGB array) or ``"human"`` (a
    window, drawn after every step).

    ## Version history
    - v0: first version.
    """

    metadata = {"name": "tankarena_v0", "render_modes": ["human", "rgb_array"], "render_fps": RENDER_FPS,
                "is_parallelizable": True}

    def __init__(self, render_mode: str | None = None, **kwargs: Any) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        self.render_mode = render_mode
        self.config = ArenaConfig(**kwargs)
        self.core = ArenaCore(self.config)
        self.possible_agents = list(self.core.agent_names)
        self.agents: list[str] = []
        self._observation_spaces = {a: observation_space(self.config) for a in self.possible_agents}
        self._action_spaces = {a: action_space(self.config) for a in self.possible_agents}
        self._rng: np.random.Generator | None = None

    def observation_space(self, agent: str) -> gymnasium.spaces.Space:
        """The observation space of ``agent`` (the same object every time)."""
        return self._observation_spaces[agent]

    def action_space(self, agent: str) -> gymnasium.spaces.Space:
        """The action space of ``agent`` (the same object every time)."""
        return self._action_spaces[agent]

    def reset(self, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[dict[str, Any], dict[str, dict[str, Any]]]:
        """Start the next round (a new battle when ``seed`` is given); return observations and infos."""
        if seed is not None or self._rng is None:
            self._rng = np.random.default_rng(seed)
        self.core.reset(self._rng, new_battle=seed is not None)
        self.agents = list(self.possible_agents)
        core = self.core
        if self.render_mode == "human":
            self.render()
        return {a: core.observe(a) for a in self.agents}, {a: core.info(a) for a in self.agents}

    def step(self, actions: dict[str, Any]) -> tuple[dict[str, Any], dict[str, float], dict[str, bool],
                                                       dict[str, bool], dict[str, dict[str, Any]]]:
        """Act for every live agent, play the cycle, and return what each of them got."""
        core = self.core
        live = core.step(actions)
        observations: dict[str, Any] = {}
        rewards: dict[str, float] = {}
        terminations: dict[str, bool] = {}
        truncations: dict[str, bool] = {}
        infos: dict[str, dict[str, Any]] = {}
        agents = []
        for a in live:
            observations[a], rewards[a], terminations[a], truncations[a], infos[a] = core.transition(a)
            if not (terminations[a] or truncations[a]):
                agents.append(a)
        self.agents = agents
        if self.render_mode == "human":
            self.render()
        return observations, rewards, terminations, truncations, infos


class ArenaAECEnv(ArenaRendering, AECEnv):
    """The AEC view of :class:`ArenaParallelEnv` (whose docstring documents spaces, rewards and options).

    Agents act one after another; their actions wait until the cycle's last live agent has acted, and only
    then does the battle advance, once for everybody. Rewards, terminations and truncations arrive at the end
    of each cycle.
    """

    metadata = ArenaParallelEnv.metadata

    def __init__(self, render_mode: str | None = None, **kwargs: Any) -> None:
        super().__init__()
        self._parallel = ArenaParallelEnv(render_mode=None, **kwargs)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        self.render_mode = render_mode
        self.config = self._parallel.config
        self.core = self._parallel.core
        self.possible_agents = list(self._parallel.possible_agents)
        self.agents: list[str] = []
        self._order: list[str] = []
        self._actions: dict[str, Any] = {}
        self._observations: dict[str, Any] = {}

    def observation_space(self, agent: str) -> gymnasium.spaces.Space:
        """The observation space of ``agent`` (the same object every time)."""
        return self._parallel.observation_space(agent)

    def action_space(self, agent: str) -> gymnasium.spaces.Space:
        """The action space of ``agent`` (the same object every time)."""
        return self._parallel.action_space(agent)

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None) -> None:
        """Start the next round (a new battle when ``seed`` is given)."""
        self._observations, infos = self._parallel.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        self.rewards = dict.fromkeys(self.agents, 0.0)
        self._cumulative_rewards = dict.fromkeys(self.agents, 0.0)
        self.terminations = dict.fromkeys(self.agents, False)
        self.truncations = dict.fromkeys(self.agents, False)
        self.infos = infos
        self._order = list(self.agents)
        self._actions = {}
        self._skip_agent_selection = None
        self.agent_selection = self._order[0]
        if self.render_mode == "human":
            self.render()

    def observe(self, agent: str) -> Any:
        """What ``agent`` knew at the end of the last cycle."""
        return self._observations[agent]

    def step(self, action: Any) -> None:
        """Record the selected agent's action; after the cycle's last live agent, play the cycle."""
        agent = self.agent_selection
        if self.terminations[agent] or self.truncations[agent]:
            self._was_dead_step(action)
            return
        self._cumulative_rewards[agent] = 0.0
        self._actions[agent] = action
        position = self._order.index(agent) + 1
        if position < len(self._order):
            self._clear_rewards()
            self.agent_selection = self._order[position]
            return
        observations, rewards, terminations, truncations, infos = self._parallel.step(self._actions)
        self._actions = {}
        self._observations.update(observations)
        for a in rewards:
            self.rewards[a] = rewards[a]
            self.terminations[a] = terminations[a]
            self.truncations[a] = truncations[a]
            self.infos[a] = infos[a]
        self._accumulate_rewards()
        self._order = list(self._parallel.agents)
        self.agent_selection = self._order[0] if self._order else agent
        self._deads_step_first()
        if self.render_mode == "human":
            self.render()


def raw_env(render_mode: str | None = None, **kwargs: Any) -> ArenaAECEnv:
    """The AEC environment without wrappers (keyword arguments: :class:`envs.ArenaConfig`)."""
    return ArenaAECEnv(render_mode=render_mode, **kwargs)


def env(render_mode: str | None = None, **kwargs: Any) -> AECEnv:
    """The AEC environment in PettingZoo's order-enforcing wrapper (keyword arguments: ``ArenaConfig``)."""
    return wrappers.OrderEnforcingWrapper(raw_env(render_mode=render_mode, **kwargs))


def parallel_env(render_mode: str | None = None, **kwargs: Any) -> ArenaParallelEnv:
    """The parallel environment (keyword arguments: :class:`envs.ArenaConfig`)."""
    return ArenaParallelEnv(render_mode=render_mode, **kwargs)
