"""The Ray backend (the ``ray`` extra) on a small local Ray: same results as serial; broken bots recorded."""

from __future__ import annotations

from pathlib import Path

import pytest
from tournament_helpers import HEALTHY, comparable, small_config, spec

from tournaments import RunOptions, run_tournament

ray = pytest.importorskip("ray")


@pytest.fixture(scope="module")
def local_ray() -> object:
    """One local Ray with 2 CPUs for the module's tests (starting Ray takes seconds)."""
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False)
    yield ray
    ray.shutdown()


def test_ray_gives_the_serial_results(local_ray: object, tmp_path: Path) -> None:
    config = small_config(*HEALTHY, rounds=4)
    on_ray = run_tournament(config, tmp_path / "ray", RunOptions(backend="ray", workers=2))
    serial = run_tournament(config, tmp_path / "serial", RunOptions(backend="serial"))
    assert comparable(on_ray.to_dict()) == comparable(serial.to_dict())


def test_ray_records_broken_bots_and_completes(local_ray: object, tmp_path: Path) -> None:
    config = small_config("SpinBot", spec("Looper"), spec("Crasher"), "Fire", mode="gauntlet", rounds=2)
    summary = run_tournament(config, tmp_path, RunOptions(backend="ray", workers=2))
    assert summary.complete
    failed = {f.bots[1].rsplit(":", 1)[-1] for f in summary.failures}
    assert failed == {"Crasher"}
    rows = {row.bot.rsplit(":", 1)[-1]: row for row in summary.rows}
    assert rows["Looper"].faults == {"hang": 2} and rows["Fire"].rounds == 2
