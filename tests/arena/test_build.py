"""The optional compiled build (setup.py, arena/_compiled.py): same battles as the sources, never stale."""

from __future__ import annotations

import dataclasses
import json
import os
import pickle
import subprocess
import sys
import tracemalloc
from pathlib import Path

import pytest

from arena import BattleSettings
from arena._compiled import compiled_modules
from arena.events import RobotStatus, ScannedRobotEvent
from bots import AdvancedRobot, create_battle

ROOT = Path(__file__).resolve().parents[2]
COMPILED = compiled_modules()
needs_build = pytest.mark.skipif(not COMPILED, reason="pure-Python install: setup.py compiled nothing")

# a battle's results and a digest of every robot's state on every turn, printed as JSON
_BATTLE = """
import hashlib, json, arena._compiled as c
from arena import BattleSettings
from bots import create_battle
battle = create_battle(["SpinBot", "Walls", "Crazy", "RamFire"], BattleSettings(num_rounds=3), seed=11)
digest = hashlib.sha256()
battle.add_observer(lambda snap: digest.update(repr([(r.x, r.y, r.energy, r.heading, r.gun_heat)
                                                      for r in snap.robots]).encode()))
results = battle.run()
print(json.dumps({"compiled": c.compiled_modules(), "results": results.to_dict(), "turns": digest.hexdigest()}))
"""


# a short rollout of the parallel environment with random actions: every observation and reward, digested
_ROLLOUT = """
import hashlib, json, numpy as np, arena._compiled as c
from envs import parallel_env
env = parallel_env(opponents=["SpinBot"], max_cycles=300)
rng = np.random.default_rng(3)
digest = hashlib.sha256()
observations, _ = env.reset(seed=5)
for _ in range(600):
    if not env.agents:
        observations, _ = env.reset()
    actions = {a: rng.uniform(-1, 1, env.action_space(a).shape).astype(np.float32) for a in env.agents}
    observations, rewards, *_ = env.step(actions)
    digest.update(repr([(observations[a].tobytes(), rewards[a]) for a in sorted(observations)]).encode())
print(json.dumps({"compiled": c.compiled_modules(), "steps": digest.hexdigest()}))
"""


# the network's online arithmetic (brains.qkernel): a few hundred replay updates, every error and the weights
_LEARN = """
import hashlib, json, numpy as np, arena._compiled as c
from brains.base import Transition
from brains.nn import NetSettings, QNetworkBrain
from brains.pilot import STUDY_LAYOUT
digest = hashlib.sha256()
for settings in (NetSettings(hidden=(17,), replay_size=64, batch_size=16, target_sync=10, anchor=0.3),
                 NetSettings(head="action-outputs", activation="sigmoid", hidden=(6,), learning_rate=0.05)):
    brain = QNetworkBrain(STUDY_LAYOUT, 4, settings, seed=8)
    brain.set_anchor()
    rng = np.random.default_rng(1)
    for step in range(150):
        state, after = rng.random(4) * [1, 1, 1000, 6.28], rng.random(4) * [1, 1, 1000, 6.28]
        error = brain.learn(Transition(state, int(rng.integers(4)), float(rng.normal(0, 3)), after, step % 17 == 0))
        digest.update(repr(error).encode())
    digest.update(brain.twin.parameters.tobytes() + brain.q_values(state).tobytes())
print(json.dumps({"compiled": c.compiled_modules(), "twin": type(brain.twin).__name__, "learned": digest.hexdigest()}))
"""


def _run(code: str, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          env={**os.environ, **env}, timeout=120)


@needs_build
def test_the_compiled_engine_plays_the_same_battle_as_the_sources_turn_for_turn():
    compiled = json.loads(_run(_BATTLE, TANKARENA_PURE_PYTHON="0").stdout)
    source = json.loads(_run(_BATTLE, TANKARENA_PURE_PYTHON="1").stdout)
    assert "arena.battle" in compiled["compiled"] and "bots.robot" in compiled["compiled"]
    assert source["compiled"] == []
    assert compiled["turns"] == source["turns"]
    assert compiled["results"] == source["results"]


@needs_build
def test_the_compiled_environment_gives_the_same_observations_and_rewards_as_the_sources():
    compiled = json.loads(_run(_ROLLOUT, TANKARENA_PURE_PYTHON="0").stdout)
    source = json.loads(_run(_ROLLOUT, TANKARENA_PURE_PYTHON="1").stdout)
    assert "envs.core" in compiled["compiled"] and source["compiled"] == []
    assert compiled["steps"] == source["steps"]


@needs_build
def test_a_compiled_module_whose_source_changed_is_not_used(tmp_path):
    manifest = json.loads((ROOT / "arena" / "_build_manifest.json").read_text())
    manifest["arena.battle"]["py"] = "0" * 64  # as if battle.py had been edited since the build
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    run = _run("import arena, bots, arena._compiled as c; print(c.compiled_modules())",
               TANKARENA_BUILD_MANIFEST=str(tmp_path / "manifest.json"), TANKARENA_PURE_PYTHON="0")
    assert run.returncode == 0, run.stderr
    assert "arena.battle" not in run.stdout and "bots.robot" in run.stdout
    assert "arena.battle: the compiled module was built from another battle.py" in run.stderr


def test_a_build_is_recognised_with_or_without_its_pxd_installed_beside_it(tmp_path):
    from arena._compiled import _matches, source_digests

    source = tmp_path / "battle.py"
    source.write_text("x = 1\n")
    (tmp_path / "battle.pxd").write_text("cdef int x\n")
    recorded = source_digests(source)
    assert _matches(recorded, source)
    (tmp_path / "battle.pxd").unlink()  # a wheel without the .pxd: the .py alone decides
    assert _matches(recorded, source)
    (tmp_path / "battle.pxd").write_text("cdef double x\n")  # declarations edited since the build
    assert not _matches(recorded, source)
    (tmp_path / "battle.pxd").unlink()
    source.write_text("x = 2\n")  # source edited since the build
    assert not _matches(recorded, source)
    assert not _matches(None, source) and not _matches("an old manifest's string", source)


@pytest.mark.skipif(os.environ.get("TANKARENA_PURE_PYTHON", "") not in ("", "0"), reason="pure Python asked for")
def test_every_module_that_was_built_is_the_one_that_runs():
    import importlib.machinery

    import arena
    import bots  # noqa: F401 - loads bots.robot
    import bots.samples.smooth_spin_bot  # noqa: F401 - the study's opponent, compiled
    import brains.pilot  # noqa: F401
    import brains.qkernel  # noqa: F401 - the network's loops, imported when a network is made
    import envs  # noqa: F401 - loads the environments' modules

    suffixes = tuple(importlib.machinery.EXTENSION_SUFFIXES)
    built = sorted(".".join(path.relative_to(ROOT).with_name(path.name.split(".")[0]).parts)
                   for package in ("arena", "bots", "envs", "brains") for path in (ROOT / package).rglob("*")
                   if path.name.endswith(suffixes))
    stale = [name for name in built if name not in arena.compiled_modules()]
    assert not stale, f"{stale} were compiled from older sources: rebuild with `pip install -e .`"


@needs_build
def test_the_compiled_network_kernel_learns_as_its_source_to_the_last_bit():
    compiled = json.loads(_run(_LEARN, TANKARENA_PURE_PYTHON="0").stdout)
    source = json.loads(_run(_LEARN, TANKARENA_PURE_PYTHON="1").stdout)
    assert "brains.qkernel" in compiled["compiled"] and "brains.qkernel" not in source["compiled"]
    assert compiled["twin"] == source["twin"] == "KernelTwin"
    assert compiled["learned"] == source["learned"]


_PLAYED: list[AdvancedRobot] = []  # module-level: a battle gives each bot class fresh class attributes


class _Recorder(AdvancedRobot):
    """Sweeps its radar and keeps every scan and status the engine hands it."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)
        self.scans, self.statuses = [], []
        _PLAYED.append(self)

    def run(self) -> None:
        while True:
            self.set_turn_radar_right(45)
            self.execute()

    def on_scanned_robot(self, event) -> None:  # noqa: ANN001
        self.scans.append(event)

    def on_status(self, event) -> None:  # noqa: ANN001
        self.statuses.append(event.status)


def test_the_compiled_engine_hands_bots_the_events_and_statuses_their_constructors_make():
    """The compiled build fills ScannedRobotEvents' slots and RobotStatus tuples in C (arena/_fastnew.pxd): they
    must be the objects the classes make, equal, hashable, picklable, and hold their values no longer than the bot."""
    _PLAYED.clear()
    name = "SittingDuck"  # the name every scan holds (interned: the bot class's name is this very string)
    held_before = sys.getrefcount(name)
    results = create_battle([_Recorder, name], BattleSettings(num_rounds=1, turn_time_limit=None),
                            seed=3).run()
    assert not results.errors
    scans, statuses = _PLAYED[0].scans, _PLAYED[0].statuses
    assert len(scans) > 50 and len(statuses) > 200
    for event in scans[:60]:
        made = ScannedRobotEvent(**{f.name: getattr(event, f.name) for f in dataclasses.fields(event)})
        assert type(event) is ScannedRobotEvent and event == made and hash(event) == hash(made)
        assert repr(event) == repr(made) and pickle.loads(pickle.dumps(event)) == event
        assert dataclasses.replace(event, energy=1.5).energy == 1.5 and event.bearing == made.bearing
    for status in statuses[:60]:
        assert type(status) is RobotStatus and status == RobotStatus(*status) and status._asdict()["x"] == status.x
    assert scans[0].name is name
    scans.clear()  # a reference too many per scan would outlive the scans
    assert sys.getrefcount(name) - held_before < 50


def test_the_compiled_named_tuples_are_the_ones_their_class_makes_and_leak_nothing():
    from envs.macro import EnemyTrack, track_enemy

    track = track_enemy(None, 100.0, 200.0, 0.5, 0.25, 300.0, 1.0, 8.0, 50.0, 7)
    assert type(track) is EnemyTrack and track == EnemyTrack(*track) and track._replace(time=8).time == 8
    assert pickle.loads(pickle.dumps(track)) == track
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        for time in range(20_000):  # 7 fresh floats and ints each: leaked, about 3 MB
            track = track_enemy(track, 100.0, 200.0, 0.5, 0.25, 300.0 + time, 1.0, 8.0, 50.0, time)
        grown = tracemalloc.get_traced_memory()[0] - before
    finally:
        tracemalloc.stop()
    assert grown < 100_000
