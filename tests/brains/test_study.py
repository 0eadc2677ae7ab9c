"""The whole study on a tiny scale: its jobs, its report, resuming, and results that do not depend on workers."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from brains.baselines import BASELINES
from brains.lut import LookupTableBrain
from brains.study import StudyConfig, plan, run_job, run_study
from brains.study_report import Rate, difference
from tankarena.cli import app

TINY = StudyConfig(opponent="SittingDuck", seeds=(1, 2), lut_rounds=40, nn_rounds=20, checkpoint_every=20,
                   checkpoint_rounds=3, final_rounds=4, general_rounds=1, seed_reward_seeds=(1,),
                   seed_reward_rounds=20, max_turns=300)


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    return out, run_study(TINY, out, workers=2)


def test_every_job_runs_and_the_report_has_every_part(tiny_study) -> None:
    out, run = tiny_study
    assert not run.failures
    assert set(run.results) == {job.name for job in plan(TINY)}
    assert {f"baseline-{name}" for name in BASELINES} <= set(run.results)
    lut = run.results["lut-1"]["checkpoints"]
    assert [row["round"] for row in lut] == [0, 20, 40]  # the all-zero table, then every checkpoint
    nn = run.results["nn-1"]
    assert [row["round"] for row in nn["checkpoints"]] == [0, 20]  # round 0: the pretrained network
    best = next(row for row in nn["checkpoints"] if row["round"] == nn["best_round"])
    assert best["wins"] >= nn["checkpoints"][0]["wins"]  # never worse than pretraining on validation
    evaluation = run.results["eval-1"]
    assert set(evaluation) == {"lut", "lut_best", "nn_pretrained", "nn_refined", "nn_best"}
    lut_best = next(row for row in lut if row["round"] == run.results["lut-1"]["best_round"])
    assert lut_best["wins"] == max(row["wins"] for row in lut)
    assert (out / "lut-1.best.npz").is_file()
    assert evaluation["lut"]["rounds"] == 4 and len(evaluation["lut"]["general"]) == 13

    from brains.study_report import write_study_report

    text = write_study_report(out / "report", out, "tankarena study ...").read_text()
    assert "min wall on a machine with" in text
    for part in ("## Headline", "Best baseline:", "gap to the best baseline", "## Baselines",
                 "## What the seed's rewards teach", "## Settings", "| gun | head-on", "## Against every sample bot",
                 "## The seed study's figures beside ours", "win_rate.png", "cv_rms.png", "td_error.png"):
        assert part in text, part
    assert "not the seed study's scale" in text
    assert {p.name for p in (out / "report").glob("*.png")} >= {"win_rate.png", "cumulative_reward.png"}


def test_a_finished_study_resumes_without_work_and_refuses_other_settings(tiny_study) -> None:
    out, run = tiny_study
    again = run_study(TINY, out, workers=2)
    assert again.results == run.results and not again.failures
    with pytest.raises(ValueError, match="other settings .*lut_rounds"):
        run_study(StudyConfig(**{**TINY.to_dict(), "lut_rounds": 60}), out)


def test_the_longest_chains_start_first_so_no_network_refines_alone_at_the_end() -> None:
    jobs = plan(StudyConfig())  # the seed-scale study
    by_name = {job.name: job for job in jobs}
    for job in jobs:  # a job outranks everything that waits on it
        assert all(by_name[name].priority > job.priority for name in job.after)
    first = sorted(jobs, key=lambda j: -j.priority)
    assert [j.kind for j in first[:10]] == ["lut"] * 5 + ["nn"] * 5  # every table before any network


def test_a_job_gives_the_same_result_in_any_process(tiny_study, tmp_path) -> None:
    out, run = tiny_study
    job = next(j for j in plan(TINY) if j.name == "lut-2")
    again = run_job(job, TINY, tmp_path)  # here, not in a worker, and alone
    drop = lambda r: {k: v for k, v in r.items() if k != "seconds"}  # noqa: E731
    assert drop(again) == drop(run.results["lut-2"])
    assert np.array_equal(LookupTableBrain.load(tmp_path / "lut-2.npz").q, LookupTableBrain.load(out / "lut-2.npz").q)


def test_a_saved_study_carries_its_gun_and_settings(tiny_study) -> None:
    out, _ = tiny_study
    saved = StudyConfig.from_dict(json.loads((out / "study.json").read_text()))
    assert saved == TINY
    table = LookupTableBrain.load(out / "lut-1.npz")
    assert table.training["pilot"]["fire"]["aim"] == "head-on"
    assert table.training["pilot"]["energy_reward"] == TINY.pilot().energy_reward
    from brains.nn import QNetworkBrain
    from brains.specs import trained_pilot

    for name in ("nn-1.pt", "nn-1.pretrained.pt", "nn-1.best.pt"):
        assert trained_pilot(QNetworkBrain.load(out / name)) == TINY.pilot(), name
    seed_table = LookupTableBrain.load(out / "lut-seed-rewards-1.npz")
    assert seed_table.training["pilot"]["rewards"]["hit_robot"] == -2.0


def test_another_refinement_method_takes_the_finished_tables_and_trains_only_networks(tiny_study, tmp_path) -> None:
    from brains.study import copy_tables

    source, run = tiny_study
    anchored = StudyConfig(**{**TINY.to_dict(), "anchor": 0.5, "replay": 100})
    out = tmp_path / "anchored"
    assert copy_tables(source, out, anchored) == 2 + 2 + len(BASELINES)  # lut-1, lut-2, the seed arm's two
    again = run_study(anchored, out, workers=1)
    assert not again.failures
    trained = set(json.loads((out / "runs.json").read_text())[0]["jobs"])
    assert trained == {"nn-1", "nn-2", "eval-1", "eval-2"}
    assert again.results["lut-1"] == run.results["lut-1"]
    assert again.results["eval-1"]["lut"] == run.results["eval-1"]["lut"]  # the same table, the same test rounds
    with pytest.raises(ValueError, match="other settings .*lut_rounds"):
        copy_tables(source, tmp_path / "other", StudyConfig(**{**TINY.to_dict(), "lut_rounds": 60}))
    with pytest.raises(ValueError, match="holds no study"):
        copy_tables(tmp_path, tmp_path / "other", TINY)


def test_newcombe_interval_of_a_difference() -> None:
    d, low, high = difference(Rate(90, 100), Rate(70, 100))
    assert d == pytest.approx(0.2) and 0.08 < low < 0.1 and 0.3 < high < 0.32
    assert difference(Rate(50, 100), Rate(50, 100))[1] < 0 < difference(Rate(50, 100), Rate(50, 100))[2]


def test_bad_study_options_are_clear_errors(tmp_path) -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["study", "--gun", "sniper", "--out", str(tmp_path / "s")])
    assert result.exit_code == 2 and "the gun aims head-on, linear, circular" in result.output
    result = runner.invoke(app, ["study", "--scale", "huge", "--out", str(tmp_path / "s")])
    assert result.exit_code == 2 and "--scale is seed or quick" in result.output
    result = runner.invoke(app, ["study", "--rewards", "money", "--out", str(tmp_path / "s")])
    assert result.exit_code == 2 and "the reward options are seed, winning" in result.output
    result = runner.invoke(app, ["study", "--lut-rounds", "0", "--out", str(tmp_path / "s")])
    assert result.exit_code == 2 and "lut_rounds must be at least 1" in result.output


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the kernel's parent-death signal is Linux's")
@pytest.mark.parametrize("stopped", [False, True], ids=["running", "stopped"])
def test_a_killed_study_leaves_no_worker_running(tmp_path, stopped) -> None:
    code = ("from pathlib import Path; import sys\n"
            "from brains.study import StudyConfig, run_study\n"
            "if __name__ == '__main__':\n"
            "    config = StudyConfig(opponent='SittingDuck', seeds=(1, 2), lut_rounds=100_000, nn_rounds=0,\n"
            "                         seed_reward_seeds=(), general_rounds=0)\n"
            "    run_study(config, Path(sys.argv[1]), workers=2)\n")
    script = tmp_path / "study.py"
    script.write_text(code)
    parent = subprocess.Popen([sys.executable, str(script), str(tmp_path / "s")], cwd=Path(__file__).parents[2])
    # stopped: both tables' jobs have begun (so have both workers) when the study is paused and its parent killed
    training = (lambda: all((tmp_path / "s" / f"lut-{seed}.csv").is_file() for seed in (1, 2))) if stopped else None
    kill_and_check_workers_end(parent, 3, training)  # the manager and two workers


def kill_and_check_workers_end(parent: subprocess.Popen, workers: int,
                               stop_when: Callable[[], bool] | None = None) -> None:
    """Wait for ``parent`` to start ``workers`` child processes, SIGKILL it, and check that they all end; with
    ``stop_when``, once it is true the workers are stopped (SIGSTOP, as a paused job's are) before their parent is
    killed."""
    children: set[int] = set()
    deadline = time.monotonic() + 60
    while (len(children) < workers or (stop_when is not None and not stop_when())) and time.monotonic() < deadline:
        time.sleep(0.2)
        children = set(_children(parent.pid))
    assert len(children) >= workers, "no workers started"
    assert stop_when is None or stop_when(), "the workers did not get to work"
    if stop_when is not None:
        # Python's resource tracker is left running: it is no worker, and ends when its pipe closes (once continued)
        children = {pid for pid in children if b"resource_tracker" not in Path(f"/proc/{pid}/cmdline").read_bytes()}
        for pid in children:
            os.kill(pid, signal.SIGSTOP)
    parent.kill()  # SIGKILL: nothing of the parent's runs to clean up
    parent.wait()
    deadline = time.monotonic() + 20
    try:
        while running := [pid for pid in children if _alive(pid)]:
            assert time.monotonic() < deadline, f"workers still running after their parent was killed: {running}"
            time.sleep(0.2)
    finally:  # a failed check leaves no worker behind
        for pid in children:
            if _alive(pid):
                with contextlib.suppress(OSError):
                    os.kill(pid, signal.SIGKILL)


def _children(pid: int) -> list[int]:
    found = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        text = (task / "children").read_text() if (task / "children").exists() else ""
        found += [int(p) for p in text.split()]
    return found


def _alive(pid: int) -> bool:
    """True while ``pid`` runs or is stopped: not ended (a zombie, dead or gone)."""
    return _state(pid) not in {"Z", "X", "gone"}


def _state(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return "gone"
