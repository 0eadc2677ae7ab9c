"""The baselines every comparison of learners is measured against: policies that learned nothing.

A learner is worth something only where it beats what needs no learning at all. Each baseline flies the same
pilot (held turns, radar lock, the gun) as the learners, so only the choice of movement differs:

- ``zero``: the all-zero table, as a learner starts out. Greedy on ties, it always circles clockwise.
- ``random``: a uniformly random macro action at every decision, from the brain's own generator.
- ``clockwise``, ``anticlockwise``, ``towards``, ``away``: one fixed macro action always.

:func:`baseline_brain` makes one by name; :data:`BASELINES` lists the names in report order.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from brains.base import Transition
from brains.lut import LookupTableBrain
from brains.pilot import STUDY_LAYOUT
from envs.macro import Action

FIXED = tuple(action.name.lower() for action in Action)
"""The four fixed-action baselines, in action order."""
BASELINES = ("zero", "random", *FIXED)
"""Every baseline, in the order reports list them."""


class RandomBrain:
    """Uniformly random actions from its own generator; it learns nothing."""

    kind = "random"

    def __init__(self, n_actions: int = len(Action), rng: np.random.Generator | None = None) -> None:
        self.layout = STUDY_LAYOUT
        self.n_actions = n_actions
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.epsilon = 1.0
        self.rounds_trained = 0
        self.training: dict = {}

    def act(self, state: np.ndarray, explore: bool = False) -> int:
        """A random action, greedy or not."""
        return int(self.rng.integers(self.n_actions))

    def learn(self, transition: Transition) -> float:
        """Nothing to learn; the TD error is reported as 0."""
        return 0.0

    def q_values(self, state: np.ndarray) -> np.ndarray:
        """Every action is worth the same."""
        return np.zeros(self.n_actions)

    def save(self, path: Path) -> None:
        """A random policy has nothing to save."""
        raise NotImplementedError("a random baseline has no file")


def baseline_brain(name: str, seed: int = 0) -> LookupTableBrain | RandomBrain:
    """The baseline called ``name`` (:data:`BASELINES`); ``seed`` seeds the random one's choices."""
    if name == "random":
        return RandomBrain(rng=np.random.default_rng(seed))
    table = LookupTableBrain(STUDY_LAYOUT, len(Action))
    if name in FIXED:
        table.q[:, FIXED.index(name)] = 1.0
    elif name != "zero":
        raise ValueError(f"the baselines are {', '.join(BASELINES)}, not {name!r}")
    return table
