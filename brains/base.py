"""What every learner offers: the :class:`Brain` protocol, its transitions, and the state layout.

A brain sees a state as a small float vector of raw features (the study's: x and y as fractions of the
field, distance to the enemy in pixels, absolute bearing to it in radians) and picks one of ``n_actions``
actions. Each brain encodes the raw features its own way (the table quantises them with a
:class:`StateLayout`, the network scales them), so tables and networks fly the same pilot and fire rule.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol, runtime_checkable

import numpy as np

_NOTHING = object()


class LastTwo:
    """The last two keys a memo was given and their values, for what one decision asks for more than once. Keys
    are compared by value, so an argument changed in place is never served a stale answer."""

    __slots__ = ("_entry",)

    def __init__(self) -> None:
        self._entry: tuple = (_NOTHING, None, _NOTHING, None)

    def get(self, key: object) -> object:
        """The value kept for ``key``, or None."""
        entry = self._entry  # one read here, one write in keep: threads sharing a memo see whole entries
        if key == entry[0]:
            return entry[1]
        if key == entry[2]:
            return entry[3]
        return None

    def keep(self, key: object, value: object) -> None:
        """Remember ``value`` for ``key``, forgetting the older of the two kept."""
        entry = self._entry
        self._entry = (key, value, entry[0], entry[1])


class BrainFileError(ValueError):
    """A saved table or model that cannot be loaded: missing, of the wrong kind, or of the wrong layout."""


@dataclass(frozen=True, slots=True)
class Feature:
    """One state feature and how it is quantised: ``levels`` equal bins over ``[low, high)``."""

    name: str
    """What the feature is, e.g. ``"distance"``."""
    low: float
    """The low end of the range; lower values fall into the first bin."""
    high: float
    """The high end of the range; higher values fall into the last bin."""
    levels: int
    """Number of equal-width bins."""

    def __post_init__(self) -> None:
        if self.levels < 1 or not self.high > self.low:
            raise ValueError(f"feature {self.name!r} needs levels >= 1 and high > low, "
                             f"not levels={self.levels}, [{self.low}, {self.high})")

    @property
    def width(self) -> float:
        """Width of one bin in the feature's units."""
        return (self.high - self.low) / self.levels


@dataclass(frozen=True, slots=True)
class StateLayout:
    """How raw state vectors map to the table's cells (and to the network's scaled inputs)."""

    features: tuple[Feature, ...]
    """The features in the order of the raw state vector."""
    _bins: tuple[tuple[float, int, float], ...] = field(init=False, repr=False, compare=False)
    """(low, levels, high - low) per feature, for :meth:`index` (several times per decision)."""
    _rows: LastTwo = field(init=False, repr=False, compare=False)
    """The rows of the last two states :meth:`index` placed: a decision asks for the row of the same state up to
    four times (act, learn twice, the pilot's visit count)."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "_bins", tuple((f.low, f.levels, f.high - f.low) for f in self.features))
        object.__setattr__(self, "_rows", LastTwo())

    @property
    def shape(self) -> tuple[int, ...]:
        """Bins per feature."""
        return tuple(f.levels for f in self.features)

    @property
    def n_states(self) -> int:
        """Number of quantised states (table rows)."""
        return math.prod(self.shape)

    def bins(self, state: np.ndarray) -> tuple[int, ...]:
        """The bin of each feature of one raw state."""
        return tuple(min(max(int((value - f.low) * f.levels / (f.high - f.low)), 0), f.levels - 1)
                     for f, value in zip(self.features, state, strict=True))

    def index(self, state: np.ndarray) -> int:
        """The flat table row of one raw state (C order over :attr:`shape`)."""
        return _row(self._bins, self._rows, state)

    def scaled(self, states: np.ndarray) -> np.ndarray:
        """Raw states scaled to ``[0, levels]`` per feature, as the study's network inputs (x in 0..8 ...)."""
        low = np.array([f.low for f in self.features])
        width = np.array([f.width for f in self.features])
        return (np.asarray(states, dtype=np.float64) - low) / width

    def centres(self) -> np.ndarray:
        """The raw state at the centre of every table row, shape ``(n_states, n_features)``."""
        grids = np.meshgrid(*[f.low + (np.arange(f.levels) + 0.5) * f.width for f in self.features],
                            indexing="ij")
        return np.stack([g.reshape(-1) for g in grids], axis=1)

    def to_dict(self) -> dict:
        """A JSON-able description, saved with every table and model."""
        return {"features": [{"name": f.name, "low": f.low, "high": f.high, "levels": f.levels}
                             for f in self.features]}

    @classmethod
    def from_dict(cls, data: dict) -> StateLayout:
        """The layout :meth:`to_dict` described."""
        return cls(tuple(Feature(str(f["name"]), float(f["low"]), float(f["high"]), int(f["levels"]))
                         for f in data["features"]))

    def describe(self) -> str:
        """One line for error messages: ``x:8 y:6 distance:4 bearing:4``."""
        return " ".join(f"{f.name}:{f.levels}[{f.low:g},{f.high:g})" for f in self.features)


def _row(bins: tuple, rows: LastTwo, state: np.ndarray) -> int:
    """:meth:`StateLayout.index` by its ``_bins`` and ``_rows`` (a C function when compiled: brains/base.pxd)."""
    values = state.tolist() if isinstance(state, np.ndarray) else list(state)  # Python floats: faster arithmetic
    row = rows.get(values)
    if row is not None:
        return row
    row = 0
    for (low, levels, span), value in zip(bins, values, strict=True):
        # read as a float (a C double when compiled), so that both builds do the same arithmetic on any number
        level = int((float(value) - low) * levels / span)
        row = row * levels + (0 if level < 0 else levels - 1 if level >= levels else level)
    rows.keep(values, row)
    return row


@dataclass(frozen=True, slots=True)
class Transition:
    """One step of experience: ``action`` taken in ``state`` earned ``reward`` and led to ``next_state``."""

    state: np.ndarray
    """The raw state the action was chosen in."""
    action: int
    """The action taken."""
    reward: float
    """The reward collected while the action was held."""
    next_state: np.ndarray
    """The raw state after the action (the last seen one when ``done``)."""
    done: bool
    """The round ended: no value is bootstrapped from ``next_state``."""
    next_action: int | None = None
    """The action chosen in ``next_state`` (SARSA bootstraps from it); ``None`` when ``done``."""


@runtime_checkable
class Brain(Protocol):
    """A learner the study's pilot can fly: it picks actions and learns from transitions."""

    kind: str
    """The spec prefix of its files: ``"lut"`` or ``"nn"``."""
    layout: StateLayout
    """The state layout it was built for."""
    n_actions: int
    """Number of discrete actions."""
    epsilon: float
    """Exploration rate used by ``act(..., explore=True)``; training loops set it from their schedule."""
    rng: np.random.Generator
    """The brain's own random generator (exploration, replay sampling); training loops reseed it."""
    rounds_trained: int
    """Rounds of online training behind the brain (kept in its file, for resuming)."""
    training: dict
    """How it was trained (opponent, seed, ``PilotSettings.to_dict()``), kept in its file."""

    def act(self, state: np.ndarray, explore: bool = False) -> int:
        """The action for a raw state: greedy, or epsilon-greedy when ``explore``."""
        ...

    def learn(self, transition: Transition) -> float:
        """Update from one transition; return the TD error (target minus the old estimate)."""
        ...

    def q_values(self, state: np.ndarray) -> np.ndarray:
        """The estimated action values of a raw state."""
        ...

    def save(self, path: Path) -> None:
        """Write the brain to ``path`` (no pickle)."""
        ...


def saved_kind(path: Path) -> str | None:
    """``"lut"`` for a tankarena table file, ``"nn"`` for a torch file, None for anything else (by its contents,
    not its name), so that a file given to the wrong loader gets a message naming the right one."""
    import zipfile

    try:
        with zipfile.ZipFile(path) as archive:
            names = archive.namelist()
    except (OSError, zipfile.BadZipFile):
        return None
    if {"q.npy", "visits.npy", "meta.npy"} <= set(names):
        return "lut"
    if any(name.endswith("/data.pkl") or name == "data.pkl" for name in names):
        return "nn"
    return None


def wrong_kind(path: Path, wanted: str) -> BrainFileError | None:
    """The error for a table given where a model is wanted, or the other way round (None if it is neither)."""
    found = saved_kind(path)
    if found is None or found == wanted:
        return None
    what = {"lut": "a look-up table (.npz)", "nn": "a network model (.pt, a torch file)"}[found]
    return BrainFileError(f"{path} is {what}, not {'a look-up table' if wanted == 'lut' else 'a network model'}: "
                          f"name it as {found}:{path}")


def check_layout(expected: StateLayout, found: StateLayout, path: Path) -> None:
    """Raise a :class:`BrainFileError` if a file's layout is not the one the caller needs."""
    if expected != found:
        raise BrainFileError(f"{path} was saved for the state layout {found.describe()}, but this run needs "
                             f"{expected.describe()}; train a new one or use the matching settings")
