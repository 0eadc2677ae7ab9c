"""Cross-validation on a synthetic table whose answer is known."""

from __future__ import annotations

import numpy as np
import pytest

from brains.lut import LookupTableBrain
from brains.nn import NetSettings
from brains.pilot import STUDY_LAYOUT
from brains.pretrain import PretrainSettings, cross_validate

NOISE = 0.5


def synthetic_table() -> tuple[LookupTableBrain, np.ndarray]:
    """A smooth Q-function of the scaled state plus N(0, 0.5) noise on every cell."""
    scaled = STUDY_LAYOUT.scaled(STUDY_LAYOUT.centres())
    truth = np.stack([np.sin(scaled[:, 0] / 2) + 0.5 * scaled[:, 2] - 0.3 * a * scaled[:, 3] for a in range(4)], 1)
    table = LookupTableBrain(STUDY_LAYOUT, 4)
    table.q = truth + np.random.default_rng(0).normal(0.0, NOISE, truth.shape)
    table.visits[:] = 1
    return table, truth


@pytest.mark.parametrize("head", ["action-outputs", "net-per-action"])
def test_cross_validation_finds_the_noise_floor_and_the_learning_step(head: str) -> None:
    table, truth = synthetic_table()
    grid = PretrainSettings(hidden_sizes=(4, 12), learning_rates=(1e-6, 0.03), momenta=(0.9,), epochs=60)
    brain, result = cross_validate(table, NetSettings(head=head), grid)
    assert len(result.rows) == 4 and result.cells == 768  # one row per state: all four actions visited
    by_lr = {r.learning_rate: r for r in result.rows if r.hidden == 12}
    spread = table.q.std()
    assert by_lr[1e-6].validation_rms > 0.9 * spread  # a step too small learns nothing: the targets' spread
    assert by_lr[0.03].validation_rms < 0.6 * spread
    assert result.chosen.learning_rate == 0.03
    assert NOISE * 0.8 < result.chosen.validation_rms < NOISE * 1.4  # the noise is what cannot be learnt
    assert result.chosen.train_rms <= result.chosen.validation_rms + 0.05
    predicted = np.array([brain.q_values(s) for s in STUDY_LAYOUT.centres()])
    assert np.sqrt(np.mean((predicted - table.q) ** 2)) == pytest.approx(result.final_rms, rel=1e-3)
    assert np.sqrt(np.mean((predicted - truth) ** 2)) < NOISE  # it learnt the function, not the noise
    assert brain.settings.hidden == (result.chosen.hidden,) and brain.pretraining["chosen"]["learning_rate"] == 0.03


def test_action_input_head_and_visited_cells_only() -> None:
    table, _ = synthetic_table()
    table.visits[::2] = 0
    brain, result = cross_validate(table, NetSettings(), PretrainSettings(
        hidden_sizes=(6,), learning_rates=(0.01,), momenta=(0.9,), epochs=5))
    assert result.cells == int((table.visits > 0).sum())
    assert brain.settings.head == "action-input"


def test_a_table_without_data_is_refused() -> None:
    with pytest.raises(ValueError, match="visited cells"):
        cross_validate(LookupTableBrain(STUDY_LAYOUT, 4))
