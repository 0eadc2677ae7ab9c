"""The Gymnasium environment: one learner tank against bots, registered as ``tankarena/Duel-v0``."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import gymnasium

from envs.core import ArenaConfig, ArenaCore
from envs.pettingzoo_env import RENDER_FPS, ArenaRendering, action_space, observation_space

if TYPE_CHECKING:
    from bots.battle import BotSpec

ENV_ID = "tankarena/Duel-v0"
"""The id to pass to ``gymnasium.make``."""
MAX_EPISODE_STEPS = 3000
"""The time limit ``gymnasium.make`` wraps the environment in (``max_episode_steps``)."""


class DuelEnv(ArenaRendering, gymnasium.Env):
    """One learner tank against one bot (or several) in a classic Robocode battle.

    ``gymnasium.make("tankarena/Duel-v0", opponent="SpinBot")``, or ``DuelEnv(opponent=...)`` directly.

    ## Description
    The single-agent view of :class:`envs.ArenaParallelEnv`: the learner is ``agent_0``, the opponents
    are bots. One step holds the action for ``turns_per_action`` turns of Robocode 1.9.3.9 rules.

    ## Action space, observation space, rewards
    Those of :class:`envs.ArenaParallelEnv`, whose docstring has the tables:
    ``action_mode="continuous"`` is ``Box(-1, 1, (5,))`` (velocity, body turn, gun turn, radar turn, fire
    power); ``"discrete"`` is the seed study's ``Discrete(4)`` macro actions with radar lock and gun rule.
    ``observation="vector"`` is a ``Box(float32)`` of 11 + 9 x opponents scaled entries; ``"study"`` the
    ``Discrete(768)`` quantised state.
    ``reward="score"`` (the default) is the change in Robocode score, ``"events"`` the seed study's
    +3/-3/-2/-2 event rewards; or pass an ``envs.RewardWeights``.

    ## Starting state
    Robocode's: random positions and headings (or ``positions``, the learner first), energy 100, gun heat 3.

    ## Episode end
    One round. Terminated when the learner dies or is the last tank standing (then ``info["won"]``);
    truncated by the ``TimeLimit`` wrapper of ``gymnasium.make`` after 3000 steps (``max_episode_steps``).
    Resets without a seed play the battle's successive rounds; ``reset(seed=...)`` starts a new battle.

    ## Arguments
    ``opponent``: a bot name (``"SittingDuck"``, ``"path/to/bot.py:Class"``), class or controller, or a list
    of them; ``render_mode``: None, ``"rgb_array"`` or ``"human"``; the other keywords are those of
    :class:`envs.ArenaConfig` (``action_mode``, ``observation``, ``turns_per_action``, ``reward``,
    ``settings``, ``positions``, ``fire_rule``, ``obstacles``).

    ## Version history
    - v0: first version.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": RENDER_FPS}

    def __init__(self, opponent: BotSpec | Sequence[BotSpec] = "SittingDuck", render_mode: str | None = None,
                 **options: Any) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"not {render_mode!r}")
        for name in ("n_agents", "opponents", "max_cycles"):
            if name in options:
                raise TypeError(f"DuelEnv has one learner against `opponent`, and gymnasium.make's "
                                f"max_episode_steps limits its episodes: {name}= is not an option here")
        single = isinstance(opponent, str) or not isinstance(opponent, Sequence)
        opponents = (opponent,) if single else tuple(opponent)
        self.config = ArenaConfig(n_agents=1, opponents=opponents, max_cycles=None, **options)
        self.core = ArenaCore(self.config)
        self.render_mode = render_mode
        self.observation_space = observation_space(self.config)
        self.action_space = action_space(self.config)
        self._agent = self.core.agent_names[0]

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        """Start the next round (a new battle when ``seed`` is given)."""
        super().reset(seed=seed)
        self.core.reset(self.np_random, new_battle=seed is not None)
        if self.render_mode == "human":
            self.render()
        return self.core.observe(self._agent), self.core.info(self._agent)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Hold ``action`` for one step; return observation, reward, terminated, truncated, info."""
        self.core.step({self._agent: action})
        if self.render_mode == "human":
            self.render()
        return self.core.transition(self._agent)


def register() -> None:
    """Register ``tankarena/Duel-v0`` with Gymnasium (done when ``envs`` is imported)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(ENV_ID, entry_point="envs.gym_env:DuelEnv",
                           max_episode_steps=MAX_EPISODE_STEPS)
