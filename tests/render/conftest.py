"""The rendering tests run without a display: SDL's dummy video driver."""

from __future__ import annotations

import os

os.environ["SDL_VIDEODRIVER"] = "dummy"
os.environ["SDL_AUDIODRIVER"] = "dummy"

import pytest  # noqa: E402

from tests.render.helpers import Duel, Plain, Turret, make_battle, play  # noqa: E402


@pytest.fixture(scope="session")
def duel(tmp_path_factory: pytest.TempPathFactory) -> Duel:
    """A Turret shooting a sitting duck for two rounds (both end with a death), recorded."""
    from arena.recording import Recorder

    battle = make_battle([Turret, Plain], rounds=2, seed=3)
    recorder = Recorder(battle)
    battle.add_observer(recorder)
    snapshots, results = play(battle)
    path = tmp_path_factory.mktemp("rec") / "duel.tankrec"
    recorder.save(path, results)
    return Duel(snapshots, results, path)
