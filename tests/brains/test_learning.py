"""Seeded small runs: the table learns, training resumes exactly, and learned bots play like any bot."""

from __future__ import annotations

import re

import numpy as np
import pytest

from arena import BattleSettings
from bots import create_battle
from brains.lut import LookupTableBrain
from brains.pilot import STUDY_LAYOUT, PilotSettings
from brains.specs import is_brain_spec, load_brain, load_brain_bot, spec_name
from brains.train import Exploration, TrainSettings, evaluate, train_lut, train_online

FAST = dict(max_turns_per_round=600, pilot=PilotSettings(turns_per_action=5))


def test_a_few_hundred_rounds_of_q_learning_beat_the_untrained_table(tmp_path) -> None:
    settings = TrainSettings(opponent="SpinBot", rounds=200, seed=4, checkpoint_every=100,
                             exploration=Exploration(0.9, 0.05, 0.7), **FAST)
    rows: list[dict] = []
    trained = train_lut(settings, tmp_path / "t.npz", metrics=tmp_path / "t.csv", on_round=rows.append)
    assert len(rows) == 200 and trained.rounds_trained == 200 and trained.states_visited > 50
    untrained = LookupTableBrain(STUDY_LAYOUT, 4)
    before = evaluate(untrained, "SpinBot", 25, seed=11, pilot=settings.pilot, max_turns_per_round=600)
    after = evaluate(trained, "SpinBot", 25, seed=11, pilot=settings.pilot, max_turns_per_round=600)
    assert after.mean_reward > before.mean_reward + 20  # fewer walls and bullets taken
    assert after.wins >= before.wins - 1
    early = np.mean([r["reward"] for r in rows[:50]])
    late = np.mean([r["reward"] for r in rows[-50:]])
    assert late > early


def test_a_resumed_run_equals_an_uninterrupted_one(tmp_path) -> None:
    whole = TrainSettings(opponent="SittingDuck", rounds=6, seed=2, checkpoint_every=3, **FAST)
    one = train_lut(whole, tmp_path / "one.npz", metrics=tmp_path / "one.csv")

    def crash(row: dict) -> None:
        if row["round"] == 4:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        train_lut(whole, tmp_path / "two.npz", metrics=tmp_path / "two.csv", on_round=crash)
    assert LookupTableBrain.load(tmp_path / "two.npz").rounds_trained == 3
    two = train_lut(whole, tmp_path / "two.npz", metrics=tmp_path / "two.csv", resume=True)
    assert np.array_equal(one.q, two.q) and two.rounds_trained == 6
    lines = (tmp_path / "two.csv").read_text().splitlines()
    assert len(lines) == 7 and lines[0].startswith("round,reward,won,turns,epsilon,states_visited")


def test_the_pilots_table_steps_learn_what_act_and_learn_would(tmp_path) -> None:
    # the pilot calls a LookupTableBrain's act_row and learn_rows; any other brain, a subclass included, gets
    # act and learn with Transitions: both ways must draw the same actions and make the same updates
    class Plain(LookupTableBrain):
        pass

    settings = TrainSettings(opponent="SmoothSpinBot", rounds=8, seed=5, checkpoint_every=4,
                             tracked_pair=(STUDY_LAYOUT.index(np.array([0.7, 0.75, 375.0, 3.9])), 1), **FAST)
    runs = []
    for kind in (LookupTableBrain, Plain):
        rows: list[dict] = []
        brain = train_online(kind(STUDY_LAYOUT, 4), settings, tmp_path / f"{kind.__name__}.npz", on_round=rows.append)
        runs.append((brain, [{k: v for k, v in row.items() if k != "seconds"} for row in rows]))
    (table, table_rows), (plain, plain_rows) = runs
    assert type(plain) is Plain and np.array_equal(table.q, plain.q) and np.array_equal(table.visits, plain.visits)
    assert table_rows == plain_rows and table.visits.sum() > 100
    assert sum(row["pair_td"] != "" for row in table_rows) >= 2  # the tracked pair's errors were recorded


def test_learned_bot_specs_play_in_ordinary_battles(tmp_path) -> None:
    brain = LookupTableBrain(STUDY_LAYOUT, 4)
    brain.q[:, 2] = 1.0  # always towards the enemy
    brain.training = {"pilot": PilotSettings(turns_per_action=3).to_dict()}
    brain.save(tmp_path / "table.npz")
    spec = f"lut:{tmp_path / 'table.npz'}"
    assert is_brain_spec(spec) and not is_brain_spec("SpinBot") and spec_name(spec) == "lut:table"
    bot = load_brain_bot(spec)
    assert bot.__name__ == "lut:table" and bot.pilot_settings.turns_per_action == 3
    results = create_battle([bot, "SittingDuck"], BattleSettings(num_rounds=2, turn_time_limit=None), seed=3).run()
    assert not results.faults
    assert [r.winner for r in results.rounds] == ["lut:table", "lut:table"]
    with pytest.raises(ValueError, match="lut:path/to/table.npz"):
        load_brain("lut:")


def test_tables_train_and_play_without_the_rl_and_learn_extras(tmp_path) -> None:
    """A base install (no gymnasium, pettingzoo or torch) trains a table and plays it in a battle."""
    import subprocess
    import sys

    code = f"""
import sys
for name in ("gymnasium", "pettingzoo", "torch"):
    sys.modules[name] = None  # as if not installed: importing them raises
from arena import BattleSettings
from bots import create_battle
from brains.pilot import PilotSettings
from brains.specs import load_brain_bot
from brains.train import TrainSettings, train_lut
train_lut(TrainSettings(opponent="SittingDuck", rounds=2, seed=1, max_turns_per_round=200,
                        pilot=PilotSettings(turns_per_action=5)), r"{tmp_path / 't.npz'}")
bot = load_brain_bot(r"lut:{tmp_path / 't.npz'}")
print(create_battle([bot, "SittingDuck"], BattleSettings(num_rounds=1, turn_time_limit=None), seed=2).run().table())
import envs
try:
    envs.parallel_env
except ModuleNotFoundError as exc:
    print(exc)
"""
    result = subprocess.run([sys.executable, "-W", "ignore", "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert "lut:t" in result.stdout
    # whichever of the two the (compiled or source) environment module imports first
    assert re.search(r"the environments need (gymnasium|pettingzoo): pip install 'tankarena\[rl\]'", result.stdout)
