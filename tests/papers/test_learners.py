"""Each update rule against a hand-computed example (alpha 0.5, gamma 0.9, lambda 0.8 unless said)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from brains.grid import STUDY_320, STUDY_4096, GridStates
from brains.tabular import EpsilonSchedule, TabularLearner, TraceSettings


def learner(algorithm: str, **options: float) -> TabularLearner:
    settings = TraceSettings(algorithm, learning_rate=0.5, discount=0.9, trace_decay=0.8, **options)  # type: ignore[arg-type]
    return TabularLearner(2, settings, np.random.default_rng(0), n_states=2)


def test_q_learning_bootstraps_from_the_best_next_action() -> None:
    q = learner("q-learning")
    q.q[1] = [0.0, 2.0]
    delta = q.update(0, 0, 1.0, 1, 0, terminal=False)
    assert delta == pytest.approx(1 + 0.9 * 2.0)
    assert q.q[0, 0] == pytest.approx(0.5 * 2.8)


def test_terminal_steps_bootstrap_nothing() -> None:
    q = learner("q-learning")
    q.q[1] = [5.0, 5.0]
    q.update(0, 1, -1.0, 1, None, terminal=True)
    assert q.q[0, 1] == pytest.approx(-0.5)


def test_sarsa_lambda_spreads_the_error_along_accumulating_traces() -> None:
    s = learner("sarsa")
    s.start_episode()
    assert s.update(0, 0, 1.0, 1, 1, terminal=False) == pytest.approx(1.0)
    assert s.q[0, 0] == pytest.approx(0.5)
    assert s.traces[(0, 0)] == pytest.approx(0.72)
    # delta = 0 + 0.9 Q(0,0) - Q(1,1) = 0.45; Q(1,1) += 0.5 * 0.45; Q(0,0) += 0.5 * 0.45 * 0.72
    assert s.update(1, 1, 0.0, 0, 0, terminal=False) == pytest.approx(0.45)
    assert s.q[1, 1] == pytest.approx(0.225)
    assert s.q[0, 0] == pytest.approx(0.5 + 0.162)
    # accumulating: a revisit adds 1 to the decayed trace
    s.update(0, 0, 0.0, 1, 1, terminal=False)
    assert s.traces[(0, 0)] == pytest.approx((0.72 * 0.72 + 1) * 0.72)


def test_replacing_traces_reset_to_one() -> None:
    s = learner("sarsa", traces="replacing")  # type: ignore[arg-type]
    s.update(0, 0, 0.0, 0, 0, terminal=False)
    s.update(0, 0, 0.0, 0, 0, terminal=False)
    assert s.traces[(0, 0)] == pytest.approx(0.72)


@pytest.mark.parametrize(("algorithm", "expected_q00"), [("watkins", 0.45), ("naive", 0.45 + 0.5 * 0.405 * 0.72)])
def test_watkins_cuts_the_traces_after_an_exploratory_action_and_naive_does_not(algorithm: str,
                                                                                expected_q00: float) -> None:
    w = learner(algorithm)
    w.q[1] = [1.0, 0.0]  # action 1 in state 1 is not greedy
    w.start_episode()
    assert w.update(0, 0, 0.0, 1, 1, terminal=False) == pytest.approx(0.9)  # 0.9 * max Q(1) - 0
    assert w.q[0, 0] == pytest.approx(0.45)
    assert (w.traces == {}) == (algorithm == "watkins")
    assert w.update(1, 1, 0.0, 0, 0, terminal=False) == pytest.approx(0.9 * 0.45)
    assert w.q[1, 1] == pytest.approx(0.2025)
    assert w.q[0, 0] == pytest.approx(expected_q00)


def test_time_before_failure_follows_equations_5_and_6() -> None:
    t = learner("tbf")
    g = math.exp(-1 / 50)
    t.update(0, 0, -1.0, 1, None, terminal=True)
    t.update(0, 1, -1.0, 1, None, terminal=True)
    assert t.q[0].tolist() == pytest.approx([-g, -g])  # a failure: Q = -e^(-1/50), Tbf = one period
    assert t.time_before_failure(0) == pytest.approx([1.0, 1.0])
    delta = t.update(1, 0, 0.0, 0, None, terminal=False)
    assert delta == pytest.approx(g * -g)
    assert t.q[1, 0] == pytest.approx(0.5 * g * -g)  # beta (e^(-1/50) max Q(s') - Q(s, a))
    assert t.time_before_failure(1)[1] > 1e4  # an action that never failed: no failure in sight


def test_the_table_grows_for_new_states() -> None:
    q = TabularLearner(3, TraceSettings("q-learning"), np.random.default_rng(0))
    assert q.n_states == 0
    q.update(0, 0, 1.0, 40, 0, terminal=False)
    assert q.n_states >= 41 and q.values(40).tolist() == [0.0, 0.0, 0.0]


def test_settings_reject_wrong_values_with_a_reason() -> None:
    with pytest.raises(ValueError, match="algorithm is one of"):
        TraceSettings("td")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="lambda"):
        TraceSettings(trace_decay=1.5)
    with pytest.raises(ValueError, match="starts with a point at decision 0"):
        EpsilonSchedule(((5, 0.1),))


def test_epsilon_schedule_is_piecewise_constant() -> None:
    schedule = EpsilonSchedule(((0, 0.2), (100, 0.1), (500, 0.0)))
    assert [schedule.value(d) for d in (0, 99, 100, 499, 500, 10**6)] == [0.2, 0.2, 0.1, 0.1, 0.0, 0.0]


def test_grid_states_number_cells_in_c_order() -> None:
    grid = GridStates(((1.0,), (1.0, 2.0)))
    assert grid.n_states == 6
    assert [grid.index(v) for v in ((0.5, 0.5), (0.5, 1.5), (0.5, 9.0), (3.0, 0.0))] == [0, 1, 2, 3]
    assert STUDY_320.n_states == 320 and STUDY_4096.n_states == 4096
    assert GridStates.uniform(2, 4).index((0.3, 0.9)) == 1 * 4 + 3


def test_any_rule_flies_the_duel_as_a_brain(tmp_path) -> None:  # noqa: ANN001 - pytest fixture
    from brains.base import Brain
    from brains.pilot import STUDY_LAYOUT
    from brains.tabular import TraceBrain
    from brains.train import Exploration, TrainSettings, evaluate, train_online

    brain = TraceBrain(STUDY_LAYOUT, 4, TraceSettings("watkins", learning_rate=0.1))
    assert isinstance(brain, Brain)
    settings = TrainSettings(opponent="SittingDuck", rounds=3, seed=1, exploration=Exploration(0.5, 0.1),
                             max_turns_per_round=300, checkpoint_every=3)
    train_online(brain, settings, tmp_path / "watkins.npz")
    assert brain.rounds_trained == 3 and np.count_nonzero(brain.table.q) > 0
    loaded = TraceBrain.load(tmp_path / "watkins.npz")
    assert np.array_equal(loaded.table.q, brain.table.q) and loaded.table.settings == brain.table.settings
    assert evaluate(loaded, "SittingDuck", rounds=1, seed=2).rounds == 1
