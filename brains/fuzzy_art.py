"""Fuzzy ART (Carpenter, Grossberg and Rosen 1991) as a state builder that starts empty and grows.

An input ``a`` in ``[0, 1]^M`` is coded as ``I`` (complement coding: ``(a, 1 - a)``, so ``|I| = M``;
``"normalised"``: ``a / |a|``; ``"raw"``: ``a``). Category ``j`` with weights ``w_j`` has the choice value
``T_j = |I ^ w_j| / (alpha + |w_j|)`` (``^`` the element-wise minimum, ``|.|`` the L1 norm). Categories are
tried in order of decreasing choice; the first whose match ``|I ^ w_j| / |I|`` reaches the vigilance ``rho``
resonates and learns ``w_j <- beta (I ^ w_j) + (1 - beta) w_j``. If none does, a new category is committed
with ``w = I`` (fast commit, so that a small ``beta`` recodes slowly without making new categories that match
everything). Category numbers are the states of a tabular learner.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

Coding = Literal["complement", "normalised", "raw"]


@dataclass(frozen=True, slots=True)
class FuzzyArtSettings:
    """Parameters of a :class:`FuzzyART` network (defaults: the ``000`` paper's)."""

    vigilance: float = 0.9125
    """rho in [0, 1]: how closely an input must match a category; higher makes more, finer categories."""
    choice: float = 1e-5
    """alpha > 0: the choice parameter (small values prefer the categories that fit the input best)."""
    learning_rate: float = 0.0025
    """beta in (0, 1]: how fast a resonating category moves towards its inputs."""
    coding: Coding = "complement"
    """``"complement"`` (CC), ``"normalised"`` (``a / |a|``, the papers' "no CC") or ``"raw"``."""
    max_categories: int | None = None
    """A cap on the categories; when reached, an input that matches none goes to the best-choice category."""

    def __post_init__(self) -> None:
        if not 0 <= self.vigilance <= 1:
            raise ValueError(f"the vigilance must be in [0, 1], not {self.vigilance}")
        if not self.choice > 0:
            raise ValueError(f"the choice parameter alpha must be positive, not {self.choice}")
        if not 0 < self.learning_rate <= 1:
            raise ValueError(f"the learning rate beta must be in (0, 1], not {self.learning_rate}")
        if self.coding not in ("complement", "normalised", "raw"):
            raise ValueError(f"coding is 'complement', 'normalised' or 'raw', not {self.coding!r}")
        if self.max_categories is not None and self.max_categories < 1:
            raise ValueError(f"max_categories must be at least 1 or None, not {self.max_categories}")


class FuzzyART:
    """A Fuzzy ART network over ``n_inputs``-dimensional inputs in [0, 1], with no categories at first.

    >>> art = FuzzyART(2, FuzzyArtSettings(vigilance=0.8))
    >>> art.learn(np.array([0.1, 0.1])), art.learn(np.array([0.9, 0.9])), art.learn(np.array([0.12, 0.1]))
    (0, 1, 0)
    """

    def __init__(self, n_inputs: int, settings: FuzzyArtSettings | None = None) -> None:
        if n_inputs < 1:
            raise ValueError(f"Fuzzy ART needs at least one input, not {n_inputs}")
        self.n_inputs = n_inputs
        self.settings = settings or FuzzyArtSettings()
        width = 2 * n_inputs if self.settings.coding == "complement" else n_inputs
        self._weights = np.empty((16, width))
        self._norms = np.empty(16)
        self.n_categories = 0
        self.created_at: list[int] = []
        """The presentation count at which each category was committed (for growth curves)."""
        self.presentations = 0

    @property
    def weights(self) -> np.ndarray:
        """The categories' weight vectors, one row each."""
        return self._weights[: self.n_categories]

    def code(self, values: np.ndarray) -> np.ndarray:
        """The coded input ``I`` for raw values in [0, 1] (clipped)."""
        a = np.clip(np.asarray(values, dtype=np.float64), 0.0, 1.0)
        if a.shape != (self.n_inputs,):
            raise ValueError(f"this network takes {self.n_inputs} inputs, not an array of shape {a.shape}")
        coding = self.settings.coding
        if coding == "complement":
            return np.concatenate([a, 1.0 - a])
        if coding == "normalised":
            total = a.sum()
            return a / total if total > 0 else np.full_like(a, 1.0 / len(a))
        return a

    def _search(self, coded: np.ndarray) -> tuple[int | None, int | None]:
        """(the resonating category or None, the best-choice category or None)."""
        n = self.n_categories
        if n == 0:
            return None, None
        overlap = np.minimum(self._weights[:n], coded).sum(axis=1)
        choice = overlap / (self.settings.choice + self._norms[:n])
        size = coded.sum()
        match = overlap / size if size > 0 else np.ones(n)
        passing = match >= self.settings.vigilance
        best = int(np.argmax(choice))
        if not passing.any():
            return None, best
        return int(np.argmax(np.where(passing, choice, -np.inf))), best

    def classify(self, values: np.ndarray) -> int | None:
        """The category an input resonates with, without learning or creating one (None if none)."""
        return self._search(self.code(values))[0]

    def nearest(self, values: np.ndarray) -> int | None:
        """The resonating category, else the one of highest choice (None before the first category)."""
        winner, best = self._search(self.code(values))
        return best if winner is None else winner

    def learn(self, values: np.ndarray) -> int:
        """Present an input: the resonating category learns it, or a new category is committed."""
        coded = self.code(values)
        self.presentations += 1
        winner, best = self._search(coded)
        cap = self.settings.max_categories
        if winner is None and cap is not None and self.n_categories >= cap:
            winner = best
        if winner is None:
            return self._commit(coded)
        beta = self.settings.learning_rate
        w = self._weights[winner]
        w[:] = beta * np.minimum(coded, w) + (1.0 - beta) * w
        self._norms[winner] = w.sum()
        return winner

    def _commit(self, coded: np.ndarray) -> int:
        n = self.n_categories
        if n == len(self._weights):
            self._weights = np.vstack([self._weights, np.empty_like(self._weights)])
            self._norms = np.concatenate([self._norms, np.empty_like(self._norms)])
        self._weights[n] = coded
        self._norms[n] = coded.sum()
        self.n_categories = n + 1
        self.created_at.append(self.presentations)
        return n
