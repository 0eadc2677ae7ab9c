"""The study's jobs give, bit for bit, what they gave before the fast paths: the same seed, the same table, network
and results. The fingerprints were recorded on the engine as it was before the study's speed-ups (branch
``study-speed``), so any change that alters a round, a reward or an update shows up here. The network's weights
were recorded again when its arithmetic moved to ``brains.qkernel`` (doubles, rounded to float32 where stored,
instead of numpy's float32): the same rounds, weights that differ in their last bits."""

from __future__ import annotations

import hashlib
from dataclasses import replace

import numpy as np
import pytest

from brains.study import StudyConfig, sample_opponents
from brains.train import Exploration, TrainSettings, evaluate, train_lut, train_online

CONFIG = StudyConfig(learning_rate=0.1, lut_step_exponent=0.0, refine_learning_rate=1e-4)
"""The study's settings when the fingerprints were recorded (the LUT's constant step size and the network's online
step of then)."""


def _digest(*parts: object) -> str:
    h = hashlib.sha256()
    for part in parts:
        h.update(np.ascontiguousarray(part).tobytes() if isinstance(part, np.ndarray) else repr(part).encode())
    return h.hexdigest()[:16]


def _rows(rows: list[dict]) -> list[tuple]:
    return [(r["reward"], r["won"], r["turns"], r["decisions"], r["td_rms"], r["pair_td"]) for r in rows]


@pytest.fixture(scope="module")
def lut_run(tmp_path_factory):
    rows: list[dict] = []
    settings = TrainSettings(CONFIG.opponent, 40, 1, Exploration(*CONFIG.lut_exploration), CONFIG.pilot(),
                             CONFIG.max_turns, checkpoint_every=20)
    table = train_lut(settings, tmp_path_factory.mktemp("lut") / "lut.npz", CONFIG.tabular(), on_round=rows.append)
    return table, rows


def test_lut_training_gives_the_recorded_table(lut_run) -> None:
    table, rows = lut_run
    assert _digest(table.q, table.visits) == LUT_TABLE
    assert _digest(_rows(rows)) == LUT_ROWS


def test_nn_refinement_gives_the_recorded_network(lut_run, tmp_path) -> None:
    torch = pytest.importorskip("torch")
    from brains.nn import NetSettings
    from brains.pretrain import PretrainSettings, cross_validate

    torch.set_num_threads(1)
    table, _ = lut_run
    net = NetSettings(discount=CONFIG.discount, replay_size=CONFIG.replay, target_sync=CONFIG.target_sync)
    brain, _ = cross_validate(table, net, PretrainSettings(hidden_sizes=(19,), learning_rates=(0.03,),
                                                           momenta=(0.9,), epochs=20))
    brain.optimizer.param_groups[0]["lr"] = CONFIG.refine_learning_rate
    brain.settings = replace(brain.settings, learning_rate=CONFIG.refine_learning_rate)
    rows: list[dict] = []
    settings = TrainSettings(CONFIG.opponent, 20, 2, Exploration(*CONFIG.nn_exploration), CONFIG.pilot(),
                             CONFIG.max_turns, checkpoint_every=10)
    train_online(brain, settings, tmp_path / "nn.pt", on_round=rows.append)
    assert _digest(*brain.twin.weights, *brain.twin.biases) == NN_WEIGHTS
    assert _digest(_rows(rows)) == NN_ROWS


def test_greedy_evaluation_gives_the_recorded_results(lut_run) -> None:
    table, _ = lut_run
    results = [evaluate(table, CONFIG.opponent, 20, 7_000_001, pilot=CONFIG.pilot())]
    results += [evaluate(table, bot, 2, 9_000_002 + i, pilot=CONFIG.pilot())
                for i, bot in enumerate(sample_opponents())]
    assert _digest([(r.wins, r.mean_reward, r.mean_turns) for r in results]) == EVALUATION


LUT_TABLE = "2b3e56445d5f0c2f"
LUT_ROWS = "f6aee49016bd870a"
NN_WEIGHTS = "55ae9353fdad98d6"  # re-recorded for brains.qkernel (double arithmetic): the rows are unchanged
NN_ROWS = "7a1479b9cd1ac174"
EVALUATION = "fdca3f0713712887"
