"""Tabular learners with eligibility traces, for the robot-learning papers' tasks (and any discrete task).

One class, :class:`TabularLearner`, runs five update rules over a table that grows as a state builder (Fuzzy
ART, :mod:`brains.fuzzy_art`) adds states:

- ``"q-learning"``: Watkins' one-step Q-learning.
- ``"watkins"``: Watkins' Q(lambda): traces decay by gamma*lambda while greedy actions are taken, and are cut
  after an exploratory one (Sutton and Barto 1998, section 7.6).
- ``"naive"``: naive Q(lambda): Watkins' Q(lambda) without cutting the traces.
- ``"sarsa"``: SARSA(lambda) with accumulating (or replacing) traces, the ``002`` paper's Algorithm 1.
- ``"tbf"``: learning the time before failure (the ``000`` paper, equations 2 to 6): ``Q = -exp(-Tbf/(h T))``
  with ``h = 50``; a failure (negative reinforcement) sets ``Q(s, a) = -exp(-1/h)``, otherwise
  ``Q += beta (exp(-1/h) max_a Q(s', a) - Q(s, a))``. Its only parameter is the learning rate ``beta``.

States are plain integers (rows of the table); actions are ``range(n_actions)``. Traces are kept sparse (a
dict of the cells whose trace is above ``trace_cutoff``), so an update costs as many cells as are eligible.
:class:`TraceBrain` puts any of the rules behind the duel's :class:`brains.base.Brain` protocol.
"""

from __future__ import annotations

import json
import math
import zipfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Literal

import numpy as np

from brains.base import BrainFileError, StateLayout, Transition

Algorithm = Literal["q-learning", "watkins", "naive", "sarsa", "tbf"]
ALGORITHMS: tuple[str, ...] = ("q-learning", "watkins", "naive", "sarsa", "tbf")
"""The update rules :class:`TabularLearner` runs."""

ALGORITHM_NAMES = {"q-learning": "Q-learning", "watkins": "Watkins' Q(lambda)", "naive": "Naive Q(lambda)",
                   "sarsa": "SARSA(lambda)", "tbf": "Time before failure"}
"""Display names, as the papers write them."""


@dataclass(frozen=True, slots=True)
class TraceSettings:
    """Hyper-parameters of a :class:`TabularLearner`."""

    algorithm: Algorithm = "sarsa"
    """The update rule: ``"q-learning"``, ``"watkins"``, ``"naive"``, ``"sarsa"`` or ``"tbf"``."""
    learning_rate: float = 0.1
    """Step size: alpha of the TD rules, beta of time-before-failure learning."""
    discount: float = 0.9
    """gamma per decision (time-before-failure learning uses ``exp(-1 / tbf_horizon)`` instead)."""
    trace_decay: float = 0.8
    """lambda of the trace rules (ignored by ``"q-learning"``, and by ``"tbf"`` unless ``tbf_traces``)."""
    traces: Literal["accumulating", "replacing"] = "accumulating"
    """``e(s, a) += 1`` on a visit, or ``e(s, a) = 1``."""
    initial_value: float = 0.0
    """Value of every new cell (0 is optimistic for ``"tbf"``: an unknown action has not failed yet)."""
    tbf_horizon: float = 50.0
    """The 50 of ``Q = -exp(-Tbf / (50 T))``, in control periods (``"tbf"`` only)."""
    tbf_traces: bool = False
    """``"tbf"`` with naive Q(lambda)'s accumulating traces: every eligible cell moves by ``beta delta e`` (a failure's
    own cell is still set to ``-exp(-1/h)``), traces decay by ``exp(-1/h) lambda`` (a reading of the ``000`` paper,
    which lists lambda among "the parameters of the learning algorithms"; its equations have none)."""
    trace_cutoff: float = 1e-4
    """Traces below this are dropped (they change nothing measurable and cost time)."""

    def __post_init__(self) -> None:
        if self.algorithm not in ALGORITHMS:
            raise ValueError(f"the algorithm is one of {', '.join(ALGORITHMS)}, not {self.algorithm!r}")
        if not 0 < self.learning_rate <= 1:
            raise ValueError(f"the learning rate must be in (0, 1], not {self.learning_rate}")
        if not 0 <= self.discount <= 1:
            raise ValueError(f"the discount must be in [0, 1], not {self.discount}")
        if not 0 <= self.trace_decay <= 1:
            raise ValueError(f"lambda (trace_decay) must be in [0, 1], not {self.trace_decay}")
        if self.traces not in ("accumulating", "replacing"):
            raise ValueError(f"traces are 'accumulating' or 'replacing', not {self.traces!r}")
        if not self.tbf_horizon > 0:
            raise ValueError(f"the time-before-failure horizon must be positive, not {self.tbf_horizon}")

    @property
    def failure_value(self) -> float:
        """``-exp(-1/h)``: the time-before-failure Q-value of an action that fails at once (Tbf = T)."""
        return -math.exp(-1.0 / self.tbf_horizon)

    @property
    def uses_traces(self) -> bool:
        """Whether the rule keeps eligibility traces."""
        return (self.algorithm in ("watkins", "naive", "sarsa") or self.tbf_traces) and self.trace_decay > 0


@dataclass(frozen=True, slots=True)
class EpsilonSchedule:
    """A piecewise-constant exploration rate over decisions: ``points`` are (from decision, epsilon) pairs.

    The ``002`` paper decays its greedy threshold as a piecewise function of the steps learned.
    """

    points: tuple[tuple[int, float], ...] = ((0, 0.1), (2000, 0.05), (5000, 0.01))
    """(first decision, epsilon from then on), in increasing order of decisions."""

    def __post_init__(self) -> None:
        if not self.points or self.points[0][0] != 0:
            raise ValueError("an epsilon schedule starts with a point at decision 0, e.g. ((0, 0.1),)")
        steps = [p[0] for p in self.points]
        if steps != sorted(steps):
            raise ValueError(f"the schedule's decisions must increase, not {steps}")
        if any(not 0 <= p[1] <= 1 for p in self.points):
            raise ValueError(f"every epsilon must be in [0, 1]: {self.points}")

    def value(self, decision: int) -> float:
        """Epsilon at ``decision``."""
        epsilon = self.points[0][1]
        for start, value in self.points:
            if decision < start:
                break
            epsilon = value
        return epsilon

    @classmethod
    def constant(cls, epsilon: float) -> EpsilonSchedule:
        """The same epsilon throughout."""
        return cls(((0, epsilon),))


class TabularLearner:
    """Action values in a growing table, learned by one of :data:`ALGORITHMS`.

    >>> learner = TabularLearner(3, TraceSettings("sarsa"), np.random.default_rng(1))
    >>> learner.start_episode()
    >>> a = learner.act(0)
    >>> td = learner.update(0, a, -1.0, 1, learner.act(1), terminal=False)
    """

    def __init__(self, n_actions: int, settings: TraceSettings | None = None,
                 rng: np.random.Generator | None = None, n_states: int = 0) -> None:
        if n_actions < 1:
            raise ValueError(f"a learner needs at least one action, not {n_actions}")
        self.n_actions = n_actions
        self.settings = settings or TraceSettings()
        self.rng = rng if rng is not None else np.random.default_rng()
        self.q = np.full((max(n_states, 0), n_actions), self.settings.initial_value)
        self.epsilon = 0.0
        """Exploration rate of ``act(..., explore=True)``; training loops set it from their schedule."""
        self.traces: dict[tuple[int, int], float] = {}
        """The eligible cells and their traces."""
        self.updates = 0

    @property
    def n_states(self) -> int:
        """Rows in the table (states seen so far, or the fixed size it was made with)."""
        return self.q.shape[0]

    def ensure(self, state: int) -> None:
        """Grow the table so that row ``state`` exists."""
        rows = self.q.shape[0]
        if state >= rows:
            grown = max(state + 1, 2 * rows, 16)
            extra = np.full((grown - rows, self.n_actions), self.settings.initial_value)
            self.q = np.vstack([self.q, extra])

    def values(self, state: int) -> np.ndarray:
        """The action values of ``state``."""
        self.ensure(state)
        return self.q[state]

    def greedy(self, state: int) -> int:
        """A best action of ``state`` (random among ties)."""
        row = self.values(state)
        best = np.flatnonzero(row == row.max())
        return int(best[0] if len(best) == 1 else self.rng.choice(best))

    def act(self, state: int, explore: bool = True) -> int:
        """Epsilon-greedy (``explore``) or greedy action; ties are broken at random."""
        if explore and self.epsilon > 0 and self.rng.random() < self.epsilon:
            return int(self.rng.integers(self.n_actions))
        return self.greedy(state)

    def start_episode(self) -> None:
        """Forget the traces: a new episode (the robot was put back after a failure)."""
        self.traces.clear()

    def time_before_failure(self, state: int) -> np.ndarray:
        """The expected control periods before a failure per action, ``-h ln(-Q)`` (``"tbf"`` learners)."""
        q = np.minimum(self.values(state), -1e-300)
        return -self.settings.tbf_horizon * np.log(-q)

    def update(self, state: int, action: int, reward: float, next_state: int, next_action: int | None,
               terminal: bool) -> float:
        """Learn from one step; returns the TD error (target minus the old estimate).

        ``next_action`` is the action already chosen in ``next_state`` (SARSA bootstraps from it, Watkins'
        Q(lambda) cuts its traces when it is not greedy); ``terminal``: no value is bootstrapped.
        """
        s = self.settings
        self.ensure(max(state, next_state))
        q = self.q
        self.updates += 1
        old = q[state, action]
        if s.algorithm == "tbf":
            failed = reward < 0
            target = s.failure_value if failed else (0.0 if terminal else -s.failure_value * q[next_state].max())
            delta = target - old
            if not s.uses_traces:
                q[state, action] = target if failed else old + s.learning_rate * delta
                return delta
            return self._trace_step(state, action, delta, terminal, -s.failure_value,
                                    exact=target if failed else None)
        if terminal:
            target = reward
        elif s.algorithm == "sarsa":
            if next_action is None:
                raise ValueError("SARSA needs the next action unless the step is terminal")
            target = reward + s.discount * q[next_state, next_action]
        else:
            target = reward + s.discount * q[next_state].max()
        delta = target - old
        if not s.uses_traces:
            q[state, action] = old + s.learning_rate * delta
            return delta
        exploratory = (s.algorithm == "watkins" and not terminal and next_action is not None
                       and q[next_state, next_action] < q[next_state].max())
        return self._trace_step(state, action, delta, terminal or exploratory, s.discount)

    def _trace_step(self, state: int, action: int, delta: float, cut: bool, discount: float,
                    exact: float | None = None) -> float:
        """Visit (state, action), move every eligible cell by ``alpha delta e``, then decay the traces by
        ``discount * lambda`` (or drop them all if ``cut``); ``exact``: the visited cell's value afterwards."""
        s = self.settings
        q = self.q
        traces = self.traces
        key = (state, action)
        traces[key] = (traces.get(key, 0.0) + 1.0) if s.traces == "accumulating" else 1.0
        step = s.learning_rate * delta
        for (ts, ta), e in traces.items():
            q[ts, ta] += step * e
        if exact is not None:
            q[state, action] = exact
        if cut:
            traces.clear()
            return delta
        decay = discount * s.trace_decay
        cutoff = s.trace_cutoff
        self.traces = {k: e * decay for k, e in traces.items() if e * decay >= cutoff}
        return delta

    def to_arrays(self) -> dict[str, np.ndarray]:
        """The table as plain arrays (for ``np.savez``)."""
        return {"q": self.q.copy()}



class TraceBrain:
    """Any :class:`TabularLearner` rule as a :class:`brains.base.Brain`, so it can fly the tank duel's pilot.

    States are the duel's raw feature vectors, quantised by ``layout``; a ``done`` transition ends the
    episode's traces. Saved as a pickle-free ``.npz`` (``TraceBrain.load`` reads it back).

    >>> from brains.pilot import STUDY_LAYOUT                                      # doctest: +SKIP
    >>> brain = TraceBrain(STUDY_LAYOUT, 4, TraceSettings("watkins"))               # doctest: +SKIP
    >>> train_online(brain, TrainSettings(opponent="SpinBot", rounds=200), out)    # doctest: +SKIP
    """

    kind = "trace"

    def __init__(self, layout: StateLayout, n_actions: int, settings: TraceSettings | None = None,
                 rng: np.random.Generator | None = None) -> None:
        self.layout = layout
        self.n_actions = n_actions
        self.table = TabularLearner(n_actions, settings, rng, n_states=layout.n_states)
        self.rounds_trained = 0
        self.training: dict = {}

    @property
    def epsilon(self) -> float:
        """Exploration rate of ``act(..., explore=True)``."""
        return self.table.epsilon

    @epsilon.setter
    def epsilon(self, value: float) -> None:
        self.table.epsilon = value

    @property
    def rng(self) -> np.random.Generator:
        """The learner's random generator."""
        return self.table.rng

    @rng.setter
    def rng(self, value: np.random.Generator) -> None:
        self.table.rng = value

    def q_values(self, state: np.ndarray) -> np.ndarray:
        """The action values of a raw state."""
        return self.table.values(self.layout.index(state))

    def act(self, state: np.ndarray, explore: bool = False) -> int:
        """Greedy, or epsilon-greedy when ``explore``."""
        return self.table.act(self.layout.index(state), explore)

    def learn(self, transition: Transition) -> float:
        """One update of the rule; the traces end with a ``done`` transition."""
        error = self.table.update(self.layout.index(transition.state), transition.action, transition.reward,
                                  self.layout.index(transition.next_state), transition.next_action,
                                  transition.done)
        if transition.done:
            self.table.start_episode()
        return error

    def save(self, path: Path) -> None:
        """Write the table and its description as ``.npz``."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        meta = {"format": TRACE_FORMAT, "layout": self.layout.to_dict(), "settings": asdict(self.table.settings),
                "n_actions": self.n_actions, "rounds_trained": self.rounds_trained, "training": self.training}
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez_compressed(tmp, q=self.table.q, meta=np.array(json.dumps(meta)))
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path, rng: np.random.Generator | None = None) -> TraceBrain:
        """Read a brain :meth:`save` wrote."""
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as data:
                q, meta = data["q"], json.loads(str(data["meta"]))
        except (OSError, KeyError, ValueError, zipfile.BadZipFile) as exc:
            raise BrainFileError(f"{path} is not a tankarena trace-learner file (.npz): {exc}") from None
        if meta.get("format") != TRACE_FORMAT:
            raise BrainFileError(f"{path} has format {meta.get('format')!r}, not {TRACE_FORMAT!r}")
        brain = cls(StateLayout.from_dict(meta["layout"]), int(meta["n_actions"]),
                    TraceSettings(**meta["settings"]), rng)
        brain.table.q = q.astype(np.float64)
        brain.rounds_trained = int(meta.get("rounds_trained", 0))
        brain.training = dict(meta.get("training", {}))
        return brain


TRACE_FORMAT = "tankarena-trace-1"
"""The format tag of :class:`TraceBrain` files."""
