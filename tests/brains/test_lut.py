"""The look-up table: quantisation, the update rules, and its pickle-free file."""

from __future__ import annotations

import math

import numpy as np
import pytest

from brains.base import BrainFileError, Feature, StateLayout, Transition
from brains.lut import LookupTableBrain, TabularSettings
from brains.pilot import STUDY_LAYOUT
from envs import macro


def test_study_layout_matches_the_environments_quantisation() -> None:
    rng = np.random.default_rng(0)
    assert STUDY_LAYOUT.shape == (8, 6, 4, 4) and STUDY_LAYOUT.n_states == 768
    for _ in range(500):
        state = (rng.uniform(-0.1, 1.1), rng.uniform(-0.1, 1.1), rng.uniform(0, 1200), rng.uniform(0, 2 * math.pi))
        assert STUDY_LAYOUT.index(np.array(state)) == macro.state_index(state)
    centres = STUDY_LAYOUT.centres()
    assert [STUDY_LAYOUT.index(c) for c in centres] == list(range(768))



def test_a_state_changed_in_place_gets_its_new_row() -> None:
    # index() remembers the rows of the last states it placed; a caller's array or list edited in place must
    # not be served the old row
    layout = StateLayout((Feature("a", 0.0, 1.0, 4), Feature("b", 0.0, 1.0, 4)))
    state = np.array([0.1, 0.1])
    as_list = [0.1, 0.9]
    assert layout.index(state) == 0 and layout.index(as_list) == 3
    state[0], as_list[1] = 0.9, 0.1
    assert layout.index(state) == 12 and layout.index(as_list) == 0
    assert layout.index((0.9, 0.1)) == 12 and layout.index([0.1, 0.1]) == 0
    with pytest.raises(ValueError):
        layout.index([0.9])

def test_q_learning_and_sarsa_updates() -> None:
    s, s2 = np.array([0.1, 0.1, 100.0, 0.1]), np.array([0.9, 0.9, 900.0, 6.0])
    for algorithm, expected_target in (("q-learning", 1.0 + 0.5 * 4.0), ("sarsa", 1.0 + 0.5 * 2.0)):
        brain = LookupTableBrain(STUDY_LAYOUT, 4, TabularSettings(algorithm, 0.25, 0.5, average_first_visits=False))
        brain.q[STUDY_LAYOUT.index(s2)] = [2.0, 4.0, 0.0, 0.0]
        error = brain.learn(Transition(s, 1, 1.0, s2, False, next_action=0))
        assert error == pytest.approx(expected_target)
        assert brain.q[STUDY_LAYOUT.index(s), 1] == pytest.approx(0.25 * expected_target)
        assert brain.learn(Transition(s, 1, -1.0, s2, True)) == pytest.approx(-1.0 - 0.25 * expected_target)


def test_first_visits_average_their_targets() -> None:
    brain = LookupTableBrain(STUDY_LAYOUT, 4, TabularSettings(learning_rate=0.1))
    s = np.array([0.5, 0.5, 300.0, 1.0])
    for reward in (3.0, -3.0, 6.0):
        brain.learn(Transition(s, 2, reward, s, True))
    assert brain.q_values(s)[2] == pytest.approx(2.0)


def test_a_step_exponent_shrinks_each_cells_step_as_it_is_revisited() -> None:
    s = np.array([0.5, 0.5, 300.0, 1.0])
    brain = LookupTableBrain(STUDY_LAYOUT, 4, TabularSettings(learning_rate=0.5, step_exponent=0.5))
    value = 0.0
    for n, reward in enumerate((4.0, 4.0, 1.0, 9.0, 2.0, 2.0), start=1):
        step = max(1 / n, 0.5 / math.sqrt(n))  # 1, 1/2, 1/3 (0.289 < 1/3), 0.25, 0.224, 0.204
        value += step * (reward - value)
        brain.learn(Transition(s, 3, reward, s, True))
        assert brain.q_values(s)[3] == pytest.approx(value)
    other = np.array([0.1, 0.9, 800.0, 4.0])
    brain.learn(Transition(other, 3, 8.0, other, True))  # another cell starts at its own first step
    assert brain.q_values(other)[3] == pytest.approx(8.0)
    with pytest.raises(ValueError, match="step exponent"):
        TabularSettings(step_exponent=1.5)


def test_greedy_and_exploring_actions() -> None:
    brain = LookupTableBrain(STUDY_LAYOUT, 4, rng=np.random.default_rng(1))
    s = np.array([0.5, 0.5, 300.0, 1.0])
    brain.q[STUDY_LAYOUT.index(s)] = [0.0, 0.0, 5.0, 0.0]
    assert brain.act(s) == 2
    brain.epsilon = 1.0
    assert {brain.act(s, explore=True) for _ in range(100)} == {0, 1, 2, 3}


def test_save_and_load_round_trip(tmp_path) -> None:
    brain = LookupTableBrain(STUDY_LAYOUT, 4, TabularSettings("sarsa", 0.2, 0.8))
    brain.q[:] = np.random.default_rng(0).normal(size=brain.q.shape)
    brain.visits[3, 1] = 7
    brain.rounds_trained = 42
    brain.training = {"opponent": "SpinBot"}
    brain.save(tmp_path / "t.npz")
    loaded = LookupTableBrain.load(tmp_path / "t.npz", layout=STUDY_LAYOUT)
    assert np.array_equal(loaded.q, brain.q) and np.array_equal(loaded.visits, brain.visits)
    assert loaded.settings == brain.settings and loaded.layout == STUDY_LAYOUT
    assert loaded.rounds_trained == 42 and loaded.training == {"opponent": "SpinBot"}
    with np.load(tmp_path / "t.npz", allow_pickle=False) as data:  # plain arrays only
        assert sorted(data.files) == ["meta", "q", "visits"]


def test_wrong_layout_and_wrong_files_are_clear_errors(tmp_path) -> None:
    other = StateLayout((Feature("x", 0.0, 1.0, 4), Feature("y", 0.0, 1.0, 4)))
    LookupTableBrain(other, 4).save(tmp_path / "small.npz")
    with pytest.raises(BrainFileError, match="state layout x:4"):
        LookupTableBrain.load(tmp_path / "small.npz", layout=STUDY_LAYOUT)
    with pytest.raises(BrainFileError, match="no table file"):
        LookupTableBrain.load(tmp_path / "missing.npz")
    (tmp_path / "text.npz").write_text("not a table")
    with pytest.raises(BrainFileError, match="not a tankarena look-up table"):
        LookupTableBrain.load(tmp_path / "text.npz")
    np.savez(tmp_path / "other.npz", weights=np.zeros(3))
    with pytest.raises(BrainFileError, match="holds \\['weights'\\]"):
        LookupTableBrain.load(tmp_path / "other.npz")
    np.savez(tmp_path / "pickled.npz", q=np.array([{"evil": 1}], dtype=object), visits=np.zeros(1), meta=np.array("{}"))
    with pytest.raises(BrainFileError):
        LookupTableBrain.load(tmp_path / "pickled.npz")


def test_a_crafted_table_is_refused_before_anything_is_allocated(tmp_path) -> None:
    import io
    import zipfile

    from brains.base import BrainFileError

    header = io.BytesIO()
    np.lib.format.write_array_header_1_0(header, {"descr": "<f8", "fortran_order": False, "shape": (2**20, 2**10)})
    with zipfile.ZipFile(tmp_path / "big.npz", "w") as archive:  # an 8 GB array declared in a few bytes
        archive.writestr("q.npy", header.getvalue())
    with pytest.raises(BrainFileError, match="would take 8,589,934,592 bytes"):
        LookupTableBrain.load(tmp_path / "big.npz")
