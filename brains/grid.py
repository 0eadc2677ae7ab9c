"""A fixed grid: the static state representation the robot-learning papers compare Fuzzy ART against.

Each input gets its own bin edges; a state is the tuple of bins, numbered in C order. The ``002`` paper's hand
made wall-following states (320 and 4096 of them) are grids over sector minima: see
:mod:`envs.tasks` for the sectors and :data:`STUDY_320` / :data:`STUDY_4096` for the bins.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class GridStates:
    """States from bin edges per input: input ``i`` falls in bin ``searchsorted(edges[i], value, 'right')``."""

    edges: tuple[tuple[float, ...], ...]
    """Increasing inner bin edges per input (``k`` edges make ``k + 1`` bins)."""

    def __post_init__(self) -> None:
        for i, edges in enumerate(self.edges):
            if list(edges) != sorted(edges):
                raise ValueError(f"the bin edges of input {i} must increase, not {edges}")

    @classmethod
    def uniform(cls, n_inputs: int, levels: int, low: float = 0.0, high: float = 1.0) -> GridStates:
        """``levels`` equal bins over ``[low, high]`` for every input."""
        if levels < 1:
            raise ValueError(f"a grid needs at least one level per input, not {levels}")
        inner = tuple(float(v) for v in np.linspace(low, high, levels + 1)[1:-1])
        return cls(tuple(inner for _ in range(n_inputs)))

    @property
    def shape(self) -> tuple[int, ...]:
        """Bins per input."""
        return tuple(len(e) + 1 for e in self.edges)

    @property
    def n_states(self) -> int:
        """Number of cells."""
        return math.prod(self.shape)

    def bins(self, values: Sequence[float] | np.ndarray) -> tuple[int, ...]:
        """The bin of each input."""
        if len(values) != len(self.edges):
            raise ValueError(f"this grid takes {len(self.edges)} inputs, not {len(values)}")
        return tuple(int(np.searchsorted(e, v, side="right")) for e, v in zip(self.edges, values, strict=True))

    def index(self, values: Sequence[float] | np.ndarray) -> int:
        """The cell number of an input vector (C order over :attr:`shape`)."""
        row = 0
        for size, b in zip(self.shape, self.bins(values), strict=True):
            row = row * size + b
        return row


STUDY_320 = GridStates((
    (0.8, 1.6, 3.0),        # front: too close, close, medium, far
    (1.6,),                 # right: close, far
    (0.6, 1.0, 1.6, 2.6),   # left: too close, close, medium, far, too far
    (1.4,),                 # left-front: close, far
    (-12.0, 12.0, 90.0),    # wall angle: approaching, parallel, moving away, none (>= 90: none)
))
"""The ``002`` paper's 320 wall-following states (4 x 2 x 5 x 2 x 4), on distances in tank lengths.

Inputs: front, right, left and left-front sector minima (36 px tank lengths) and the angle of the left wall
(degrees, negative when the tank turns towards it; 90 or more when there is none to fit)."""

STUDY_4096 = GridStates(tuple((0.6, 1.2, 2.4) for _ in range(6)))
"""The ``002`` paper's 4096 states: six 30-degree sectors, each too close, good, far, too far (tank lengths)."""
