"""The Q-network: heads, learning, and safe loading."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest
import torch

from brains.base import BrainFileError, Transition
from brains.lut import LookupTableBrain
from brains.nn import NetSettings, QNetworkBrain
from brains.pilot import STUDY_LAYOUT

STATE = np.array([0.3, 0.6, 250.0, 2.0])


def test_import_arena_and_brains_do_not_import_torch() -> None:
    code = ("import sys, arena, brains, brains.specs, brains.train, tankarena.cli; "
            "print('torch' in sys.modules, 'matplotlib' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


@pytest.mark.parametrize("settings", [
    NetSettings(), NetSettings(head="action-outputs", activation="tanh"),
    NetSettings(head="net-per-action", hidden=(8, 8), activation="relu", optimizer="adam"),
    NetSettings(action_encoding="one-hot", replay_size=50, batch_size=8, target_sync=5),
])
def test_every_head_learns_a_constant_return(settings: NetSettings) -> None:
    brain = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=3)
    assert brain.q_values(STATE).shape == (4,)
    errors = [abs(brain.learn(Transition(STATE, 1, 2.0, STATE, True))) for _ in range(300)]
    assert errors[-1] < 0.5 * errors[0]
    assert brain.q_values(STATE)[1] == pytest.approx(2.0, abs=0.5)


def test_seeded_networks_are_identical() -> None:
    a, b = QNetworkBrain(STUDY_LAYOUT, 4, seed=5), QNetworkBrain(STUDY_LAYOUT, 4, seed=5)
    assert np.array_equal(a.q_values(STATE), b.q_values(STATE))
    assert not np.array_equal(a.q_values(STATE), QNetworkBrain(STUDY_LAYOUT, 4, seed=6).q_values(STATE))


def test_save_and_load_round_trip(tmp_path) -> None:
    brain = QNetworkBrain(STUDY_LAYOUT, 4, NetSettings(hidden=(7,), head="action-outputs"), seed=2)
    brain.learn(Transition(STATE, 0, 1.0, STATE, False))
    brain.rounds_trained, brain.pretraining = 9, {"chosen": {"hidden": 7}}
    brain.save(tmp_path / "m.pt")
    loaded = QNetworkBrain.load(tmp_path / "m.pt", layout=STUDY_LAYOUT)
    assert np.array_equal(loaded.q_values(STATE), brain.q_values(STATE))
    assert loaded.settings == brain.settings and loaded.rounds_trained == 9
    assert loaded.pretraining == {"chosen": {"hidden": 7}}


def test_wrong_files_are_clear_errors(tmp_path) -> None:
    with pytest.raises(BrainFileError, match="no model file"):
        QNetworkBrain.load(tmp_path / "missing.pt")
    LookupTableBrain(STUDY_LAYOUT, 4).save(tmp_path / "table.npz")
    with pytest.raises(BrainFileError, match="not a network model"):
        QNetworkBrain.load(tmp_path / "table.npz")
    torch.save({"weights": torch.zeros(2)}, tmp_path / "other.pt")
    with pytest.raises(BrainFileError, match="no meta and state_dict"):
        QNetworkBrain.load(tmp_path / "other.pt")


class Payload:
    """An arbitrary object: unpickling it could run code, so loading must refuse it."""


def test_loading_never_unpickles_objects(tmp_path) -> None:
    brain = QNetworkBrain(STUDY_LAYOUT, 4)
    brain.save(tmp_path / "m.pt")
    data = torch.load(tmp_path / "m.pt", weights_only=True)
    data["extra"] = Payload()
    torch.save(data, tmp_path / "evil.pt")
    with pytest.raises(BrainFileError, match="loads safely"):
        QNetworkBrain.load(tmp_path / "evil.pt")
    bad = QNetworkBrain(STUDY_LAYOUT, 4, NetSettings(hidden=(3,)))
    data = torch.load(tmp_path / "m.pt", weights_only=True)
    data["state_dict"] = bad.net.state_dict()
    torch.save(data, tmp_path / "mismatch.pt")
    with pytest.raises(BrainFileError, match="do not fit"):
        QNetworkBrain.load(tmp_path / "mismatch.pt")


@pytest.mark.parametrize("settings", [
    NetSettings(hidden=(17,), replay_size=64, batch_size=16, target_sync=10, learning_rate=0.01),
    NetSettings(head="action-outputs", activation="tanh", hidden=(6, 5), learning_rate=0.01, momentum=0.5),
    NetSettings(activation="relu", action_encoding="scalar", learning_rate=0.01, momentum=0.0),
    NetSettings(activation="sigmoid", replay_size=20, batch_size=4, learning_rate=0.05),
])
def test_the_numpy_twin_learns_exactly_as_torch_does(settings: NetSettings, tmp_path) -> None:
    fast, slow = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=8), QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=8)
    slow.twin = None  # torch's own forward, backward and SGD
    assert fast.twin is not None
    rng = np.random.default_rng(1)
    for step in range(120):
        state = np.array([rng.random(), rng.random(), rng.uniform(0, 1000), rng.uniform(0, 6.28)])
        after = np.array([rng.random(), rng.random(), rng.uniform(0, 1000), rng.uniform(0, 6.28)])
        transition = Transition(state, int(rng.integers(4)), float(rng.normal(0, 3)), after, step % 17 == 0)
        assert fast.learn(transition) == pytest.approx(slow.learn(transition), rel=1e-4, abs=1e-4)
    assert np.allclose(fast.q_values(STATE), slow.q_values(STATE), rtol=1e-4, atol=1e-4)
    assert not np.allclose(fast.q_values(STATE), QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=8).q_values(STATE))
    fast.save(tmp_path / "m.pt")  # the twin's weights are what the file holds
    assert np.array_equal(QNetworkBrain.load(tmp_path / "m.pt").q_values(STATE), fast.q_values(STATE))


def _random_transitions(count: int, seed: int = 1) -> list[Transition]:
    rng = np.random.default_rng(seed)
    point = lambda: np.array([rng.random(), rng.random(), rng.uniform(0, 1000), rng.uniform(0, 6.28)])  # noqa: E731
    return [Transition(point(), int(rng.integers(4)), float(rng.normal(0, 3)), point(), step % 17 == 0)
            for step in range(count)]


def _distance(brain: QNetworkBrain, start: QNetworkBrain) -> float:
    brain.sync_torch()
    return float(sum(((p - q) ** 2).sum() for p, q in zip(brain.net.parameters(), start.net.parameters(),
                                                           strict=True)) ** 0.5)


def test_the_anchor_pulls_refinement_towards_the_pretrained_weights_in_the_twin_as_in_torch() -> None:
    settings = NetSettings(hidden=(9,), replay_size=64, batch_size=16, target_sync=10, learning_rate=0.01,
                           anchor=0.5)
    start = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=3)
    fast, slow = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=3), QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=3)
    free = QNetworkBrain(STUDY_LAYOUT, 4, replace(settings, anchor=0.0), seed=3)
    slow.twin = None
    for brain in (fast, slow, free):
        brain.set_anchor()
    for transition in _random_transitions(300):
        assert fast.learn(transition) == pytest.approx(slow.learn(transition), rel=1e-4, abs=1e-4)
        free.learn(transition)
    assert np.allclose(fast.q_values(STATE), slow.q_values(STATE), rtol=1e-4, atol=1e-4)
    # the pulled network moved, but stayed nearer its start than the free one
    assert 0 < _distance(fast, start) < 0.5 * _distance(free, start)


def test_an_anchored_refinement_resumes_towards_the_pretrained_network(tmp_path) -> None:
    settings = NetSettings(hidden=(5,), learning_rate=0.01, anchor=1.0)
    pretrained = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=4)
    moved = QNetworkBrain(STUDY_LAYOUT, 4, replace(settings, anchor=0.0), seed=4)
    for transition in _random_transitions(200, seed=2):
        moved.learn(transition)
    resumed = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=9)
    moved.sync_torch()
    resumed.net.load_state_dict(moved.net.state_dict())
    resumed.sync_target()
    resumed.set_anchor(pretrained)  # as train_nn does on --resume
    before = _distance(resumed, pretrained)
    for transition in _random_transitions(400, seed=3):
        resumed.learn(transition)
    assert _distance(resumed, pretrained) < before


def test_a_table_and_a_model_given_to_the_wrong_loader_name_the_right_one(tmp_path) -> None:
    LookupTableBrain(STUDY_LAYOUT, 4).save(tmp_path / "table.npz")
    QNetworkBrain(STUDY_LAYOUT, 4).save(tmp_path / "model.pt")
    (tmp_path / "notes.txt").write_text("not a brain")
    with pytest.raises(BrainFileError, match=r"is a look-up table \(.npz\), not a network model: name it as lut:"):
        QNetworkBrain.load(tmp_path / "table.npz")
    with pytest.raises(BrainFileError, match=r"is a network model .*, not a look-up table: name it as nn:"):
        LookupTableBrain.load(tmp_path / "model.pt")
    with pytest.raises(BrainFileError, match="not a tankarena look-up table .*: it is not an .npz archive"):
        LookupTableBrain.load(tmp_path / "notes.txt")
    with pytest.raises(BrainFileError, match="it is not a torch file"):
        QNetworkBrain.load(tmp_path / "notes.txt")


def test_a_state_changed_in_place_is_encoded_afresh() -> None:
    """The encodings act and learn reuse are keyed by the state's contents: the same array, changed, is new."""
    brain = QNetworkBrain(STUDY_LAYOUT, 4, seed=0)
    state = np.array([0.25, 0.5, 300.0, 1.0])
    first = brain._encode_state(state).copy()
    assert np.array_equal(brain._encode_state(state), first)
    state[2] = 700.0
    assert np.array_equal(brain._encode_state(state), brain.encode(state))
    assert not np.array_equal(brain._encode_state(state), first)
    assert np.array_equal(brain._encode_state(np.array([0.25, 0.5, 300.0, 1.0])), first)


def _transitions(seed: int, count: int) -> list[Transition]:
    rng = np.random.default_rng(seed)
    scale = np.array([1.0, 1.0, 1000.0, 6.28])
    return [Transition(rng.random(4) * scale, int(rng.integers(4)), float(rng.normal(0, 3)), rng.random(4) * scale,
                       bool(rng.random() < 0.1)) for _ in range(count)]


def _play(brain: QNetworkBrain, transitions: list[Transition]) -> list:
    """What a brain does with ``transitions``: an exploring action and a learning step each."""
    return [(brain.act(t.state, explore=True), brain.learn(t)) for t in transitions]


@pytest.mark.parametrize("settings", [
    NetSettings(replay_size=64, batch_size=8, target_sync=10, anchor=0.1),  # the compiled kernel's twin
    NetSettings(hidden=(6, 5), replay_size=32, batch_size=4, target_sync=7),  # the numpy twin
    NetSettings(head="net-per-action", hidden=(8,), optimizer="adam", replay_size=32, batch_size=4),  # torch
    NetSettings(),  # no replay, no target network
])
@pytest.mark.parametrize("how", ["deepcopy", "pickle"])
def test_a_copied_network_plays_and_learns_on_as_the_original_would(settings: NetSettings, how: str) -> None:
    import copy
    import pickle

    original = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=5)
    original.set_anchor()
    original.epsilon = 0.3
    _play(original, _transitions(1, 40))  # momentum, replay, a target synced and the generator moved on
    copied = copy.deepcopy(original) if how == "deepcopy" else pickle.loads(pickle.dumps(original))
    assert copied.updates == original.updates and copied.epsilon == original.epsilon
    later = _transitions(2, 30)
    assert _play(copied, later) == _play(original, later)  # the same actions and errors, to the bit
    assert np.array_equal(copied.q_values(STATE), original.q_values(STATE))
    before = original.q_values(STATE)
    _play(copied, _transitions(3, 10))  # the copy learns alone: the original is not moved
    assert np.array_equal(original.q_values(STATE), before)
    assert not np.array_equal(copied.q_values(STATE), before)
