"""A Kohonen self-organising map: the ``000`` paper's fixed state grid (220 neurons trained near a wall).

Neurons sit on a ``rows x cols`` grid, each with a weight vector. Training presents inputs one at a time in a
random order; the best-matching unit (the neuron nearest in Euclidean distance) and its grid neighbours move
towards the input, ``w += eta(t) h(t) (x - w)`` with a Gaussian neighbourhood ``h = exp(-d^2 / (2 sigma(t)^2))``
(``d`` the distance on the grid); ``eta`` and ``sigma`` fall linearly from their start to their end values.
After training the map is fixed: a state is the index of the best-matching unit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class SomSettings:
    """Shape and training schedule of a :class:`SelfOrganisingMap` (defaults: 20 x 11 = 220 neurons)."""

    rows: int = 20
    cols: int = 11
    iterations: int = 20_000
    """Inputs presented (drawn from the training set in random order, with repeats)."""
    learning_rate: tuple[float, float] = (0.5, 0.01)
    """eta at the start and at the end."""
    sigma: tuple[float, float] = (5.0, 0.5)
    """Neighbourhood radius (grid units) at the start and at the end."""

    def __post_init__(self) -> None:
        if self.rows < 1 or self.cols < 1:
            raise ValueError(f"a map needs at least one row and column, not {self.rows} x {self.cols}")
        if self.iterations < 1:
            raise ValueError(f"training needs at least one iteration, not {self.iterations}")
        if not all(v > 0 for v in (*self.learning_rate, *self.sigma)):
            raise ValueError("learning rates and radii must be positive")

    @property
    def n_neurons(self) -> int:
        """rows x cols."""
        return self.rows * self.cols


class SelfOrganisingMap:
    """A rectangular SOM over ``n_inputs``-dimensional inputs.

    >>> som = SelfOrganisingMap(2, SomSettings(rows=1, cols=2, iterations=200), np.random.default_rng(0))
    >>> som.train(np.array([[0.0, 0.0], [1.0, 1.0]] * 10))
    >>> sorted([som.winner(np.array([0.0, 0.0])), som.winner(np.array([1.0, 1.0]))])
    [0, 1]
    """

    def __init__(self, n_inputs: int, settings: SomSettings | None = None,
                 rng: np.random.Generator | None = None) -> None:
        if n_inputs < 1:
            raise ValueError(f"a SOM needs at least one input, not {n_inputs}")
        self.settings = settings or SomSettings()
        self.rng = rng if rng is not None else np.random.default_rng()
        s = self.settings
        self.weights = self.rng.random((s.n_neurons, n_inputs))
        rows, cols = np.divmod(np.arange(s.n_neurons), s.cols)
        self._grid = np.stack([rows, cols], axis=1).astype(np.float64)

    @property
    def n_states(self) -> int:
        """Neurons (the states)."""
        return self.settings.n_neurons

    def winner(self, x: np.ndarray) -> int:
        """The best-matching unit: the neuron whose weights are nearest ``x`` (the lowest index among ties)."""
        return int(np.argmin(((self.weights - np.asarray(x, dtype=np.float64)) ** 2).sum(axis=1)))

    def train(self, data: np.ndarray) -> None:
        """Fit the map to ``data`` (one input per row); the weights start at random training inputs."""
        data = np.asarray(data, dtype=np.float64)
        if data.ndim != 2 or data.shape[1] != self.weights.shape[1] or len(data) == 0:
            raise ValueError(f"training data is an (n, {self.weights.shape[1]}) array, not shape {data.shape}")
        s = self.settings
        self.weights = data[self.rng.integers(0, len(data), s.n_neurons)].copy()
        order = self.rng.integers(0, len(data), s.iterations)
        fraction = np.arange(s.iterations) / max(s.iterations - 1, 1)
        etas = s.learning_rate[0] + (s.learning_rate[1] - s.learning_rate[0]) * fraction
        sigmas = s.sigma[0] + (s.sigma[1] - s.sigma[0]) * fraction
        for x, eta, sigma in zip(data[order], etas, sigmas, strict=True):
            best = self.winner(x)
            distance2 = ((self._grid - self._grid[best]) ** 2).sum(axis=1)
            pull = eta * np.exp(-distance2 / (2 * sigma * sigma))
            self.weights += pull[:, None] * (x - self.weights)

    def quantisation_error(self, data: np.ndarray) -> float:
        """Mean distance from each input to its best-matching unit's weights."""
        data = np.asarray(data, dtype=np.float64)
        d2 = ((data[:, None, :] - self.weights[None, :, :]) ** 2).sum(axis=2)
        return float(np.sqrt(d2.min(axis=1)).mean())
