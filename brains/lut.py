"""The look-up table learner: tabular Q-learning (or SARSA) over a quantised state layout.

A table is saved as an ``.npz`` of plain arrays (no pickle): the values, the visit counts, and JSON texts with
its layout and settings, so a table can never be loaded into a pilot with a different state layout.
"""

from __future__ import annotations

import json
import math
import zipfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Literal

import numpy as np

from brains.base import BrainFileError, StateLayout, Transition, check_layout, wrong_kind

FORMAT = "tankarena-lut-1"
"""The format tag written into every table file."""
MAX_ARRAY_BYTES = 256 * 2**20
"""The largest array a table file may hold (the study's table is 24 KB): a crafted file is refused before
anything is allocated for it."""


def _check_sizes(path: Path) -> None:
    """Refuse an archive whose arrays (as their headers declare them) would be too large to load."""
    try:
        with zipfile.ZipFile(path) as archive:
            for info in archive.infolist():
                with archive.open(info) as member:
                    major, _ = np.lib.format.read_magic(member)
                    read = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
                    shape, _, dtype = read(member)
                size = math.prod(shape) * dtype.itemsize
                if max(size, info.file_size) > MAX_ARRAY_BYTES:
                    raise BrainFileError(f"{path}: its array {info.filename} would take {max(size, info.file_size):,} "
                                         f"bytes, more than a table may ({MAX_ARRAY_BYTES:,})")
    except BrainFileError:
        raise
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
        raise BrainFileError(f"{path} is not a tankarena look-up table (.npz): {exc}") from None


@dataclass(frozen=True, slots=True)
class TabularSettings:
    """Hyper-parameters of the tabular learner."""

    algorithm: Literal["q-learning", "sarsa"] = "q-learning"
    """Off-policy Q-learning (bootstraps from the best next action) or on-policy SARSA (the chosen one)."""
    learning_rate: float = 1.0
    """alpha: the step size of a cell's first update (of every update when ``step_exponent`` is 0)."""
    discount: float = 0.9
    """Discount gamma per decision (one held action)."""
    initial_value: float = 0.0
    """Value every cell starts with."""
    average_first_visits: bool = True
    """Step size at least 1/n on a cell's n-th update: a rarely visited cell holds the average of its few
    targets instead of a value shrunk towards ``initial_value`` (False: no such floor)."""
    step_exponent: float = 0.7
    """omega: the step size on a cell's n-th update is ``learning_rate / n**omega`` (with the 1/n floor above).
    0 keeps it constant; omega in (0.5, 1] makes it shrink as the cell is revisited, a polynomial rate for
    which Q-learning converges (Even-Dar and Mansour, "Learning rates for Q-learning"), so that a long-trained
    table settles instead of following its latest, noisy targets. Against SmoothSpinBot, 1/n**0.7 took one
    seed's greedy play from 68-78% to 80-98% over the first 25,000 rounds (README, "Learning bots")."""

    def __post_init__(self) -> None:
        if self.algorithm not in ("q-learning", "sarsa"):
            raise ValueError(f"the algorithm is 'q-learning' or 'sarsa', not {self.algorithm!r}")
        if not 0 < self.learning_rate <= 1:
            raise ValueError(f"the learning rate must be in (0, 1], not {self.learning_rate}")
        if not 0 <= self.discount <= 1:
            raise ValueError(f"the discount must be in [0, 1], not {self.discount}")
        if not 0 <= self.step_exponent <= 1:
            raise ValueError(f"the step exponent omega must be in [0, 1], not {self.step_exponent}")


class LookupTableBrain:
    """Q-values in a table with one row per quantised state and one column per action."""

    kind = "lut"

    def __init__(self, layout: StateLayout, n_actions: int, settings: TabularSettings | None = None,
                 rng: np.random.Generator | None = None) -> None:
        self.layout = layout
        self.n_actions = n_actions
        self.settings = settings or TabularSettings()
        self.rng = rng if rng is not None else np.random.default_rng()
        self.q = np.full((layout.n_states, n_actions), self.settings.initial_value)
        self.visits = np.zeros((layout.n_states, n_actions), dtype=np.int64)
        self.epsilon = 0.0
        self.rounds_trained = 0
        """Rounds of training behind this table (kept in the file, for ``--resume`` and reports)."""
        self.training: dict = {}
        """How it was trained (opponent, seed, the pilot's settings), kept in the file."""

    # --- playing and learning ------------------------------------------------------------------------------
    def q_values(self, state: np.ndarray) -> np.ndarray:
        """The table's row for a raw state."""
        return self.q[self.layout.index(state)]

    def act(self, state: np.ndarray, explore: bool = False) -> int:
        """Greedy action (first best on ties), or epsilon-greedy with random tie-breaks when ``explore``."""
        return self.act_row(self.layout.index(state), explore)

    def act_row(self, row: int, explore: bool = False) -> int:
        """:meth:`act` for the state in table row ``row`` (its ``layout.index``)."""
        values = self.q[row].tolist()  # Python floats: a 4-value row is cheaper as a list
        if not explore:
            return values.index(max(values))
        if self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.n_actions))
        top = max(values)
        best = [action for action, value in enumerate(values) if value == top]
        # best[integers(len)] is what rng.choice(best) draws (numpy's own definition), without its overhead
        return best[0] if len(best) == 1 else best[int(self.rng.integers(0, len(best)))]

    def learn(self, transition: Transition) -> float:
        """One Q-learning or SARSA update; returns the TD error before the update."""
        row = self.layout.index(transition.state)
        next_row = None if transition.done else self.layout.index(transition.next_state)
        return self.learn_rows(row, transition.action, transition.reward, next_row, transition.next_action)

    def learn_rows(self, row: int, action: int, reward: float, next_row: int | None = None,
                   next_action: int | None = None) -> float:
        """:meth:`learn` from a transition given by the table rows of its states (``next_row`` None: the round
        ended, nothing is bootstrapped); returns the TD error before the update."""
        # Python floats and ints throughout: the same IEEE arithmetic as numpy's scalars, at a fraction of the cost
        settings = self.settings
        target = float(reward)  # a float (a C double when compiled) in both builds, whatever was paid
        if next_row is not None:
            values = self.q[next_row].tolist()
            if settings.algorithm == "sarsa" and next_action is not None:
                target += settings.discount * values[next_action]
            else:
                target += settings.discount * max(values)
        value = self.q.item(row, action)
        error = float(target - value)
        visits = self.visits.item(row, action) + 1
        self.visits[row, action] = visits
        step = settings.learning_rate
        if settings.step_exponent:
            step /= visits**settings.step_exponent
        if settings.average_first_visits:
            step = max(step, 1.0 / visits)
        self.q[row, action] = value + step * error
        return error

    @property
    def states_visited(self) -> int:
        """Rows with at least one update."""
        return int(np.count_nonzero(self.visits.sum(axis=1)))

    # --- files ---------------------------------------------------------------------------------------------
    def save(self, path: Path) -> None:
        """Write the table as a pickle-free ``.npz`` (atomically: a crash never leaves half a file)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        meta = {"format": FORMAT, "kind": self.kind, "layout": self.layout.to_dict(),
                "settings": asdict(self.settings), "n_actions": self.n_actions,
                "rounds_trained": self.rounds_trained, "training": self.training, "epsilon": self.epsilon}
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez_compressed(tmp, q=self.q, visits=self.visits, meta=np.array(json.dumps(meta)))
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path, layout: StateLayout | None = None, rng: np.random.Generator | None = None
             ) -> LookupTableBrain:
        """Read a table saved by :meth:`save`; with ``layout``, refuse a table made for another layout."""
        path = Path(path)
        if not path.is_file():
            raise BrainFileError(f"no table file at {path}")
        wrong = wrong_kind(path, "lut")
        if wrong is not None:
            raise wrong
        if zipfile.is_zipfile(path):
            _check_sizes(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                if not isinstance(data, np.lib.npyio.NpzFile):
                    raise ValueError("it holds one array, not a table's archive")
                arrays = {name: data[name] for name in data.files}
        except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
            reason = "it is not an .npz archive" if "pickled" in str(exc) else str(exc)
            raise BrainFileError(f"{path} is not a tankarena look-up table (.npz): {reason}") from None
        if not {"q", "visits", "meta"} <= arrays.keys():
            raise BrainFileError(f"{path} is an .npz file but not a tankarena look-up table "
                                 f"(it holds {sorted(arrays)}, a table holds q, visits and meta)")
        try:
            meta = json.loads(str(arrays["meta"]))
            found = StateLayout.from_dict(meta["layout"])
            settings = TabularSettings(**meta["settings"])
            n_actions = int(meta["n_actions"])
        except (ValueError, KeyError, TypeError) as exc:
            raise BrainFileError(f"{path} has an unreadable table description: {exc}") from None
        if meta.get("format") != FORMAT:
            raise BrainFileError(f"{path} has table format {meta.get('format')!r}; this version reads "
                                 f"{FORMAT!r}")
        if layout is not None:
            check_layout(layout, found, path)
        if arrays["q"].shape != (found.n_states, n_actions) or arrays["visits"].shape != arrays["q"].shape:
            raise BrainFileError(f"{path} holds a table of shape {arrays['q'].shape}, but its layout "
                                 f"{found.describe()} with {n_actions} actions needs "
                                 f"{(found.n_states, n_actions)}")
        brain = cls(found, n_actions, settings, rng)
        brain.q = arrays["q"].astype(np.float64)
        brain.visits = arrays["visits"].astype(np.int64)
        brain.rounds_trained = int(meta.get("rounds_trained", 0))
        brain.training = dict(meta.get("training", {}))
        brain.epsilon = float(meta.get("epsilon", 0.0))
        return brain
