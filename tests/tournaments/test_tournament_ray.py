"""The Ray backend (the ``ray`` extra, in the test extras) on a small local Ray: the same results as serial and as
the process backend, from the command line too; broken bots recorded."""

from __future__ import annotations

from pathlib import Path

import pytest
from tournament_helpers import HEALTHY, comparable, small_config, spec

from tankarena.cli import app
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
    # unsandboxed, a bot that kills its process kills the Ray worker: only its match fails
    summary = run_tournament(config, tmp_path, RunOptions(backend="ray", workers=2, sandbox=False))
    assert summary.complete
    failed = {f.bots[1].rsplit(":", 1)[-1] for f in summary.failures}
    assert failed == {"Crasher"}
    rows = {row.bot.rsplit(":", 1)[-1]: row for row in summary.rows}
    assert rows["Looper"].faults == {"hang": 2} and rows["Fire"].rounds == 2


def test_the_tournament_command_on_ray_gives_the_process_backends_summary(local_ray: object, tmp_path: Path) -> None:
    import json

    from typer.testing import CliRunner

    args = ["tournament", "SpinBot", "Walls", "Crazy", "--rounds", "4", "--rounds-per-match", "2", "--seed", "5",
            "--width", "400", "--height", "400", "--turn-time-limit", "0", "--workers", "2"]
    runner = CliRunner()
    summaries = {}
    for backend in ("ray", "process"):
        result = runner.invoke(app, [*args, "--backend", backend, "--out", str(tmp_path / backend)])
        assert result.exit_code == 0, result.output
        summaries[backend] = comparable(json.loads((tmp_path / backend / "summary.json").read_text()))
    assert summaries["ray"] == summaries["process"]
