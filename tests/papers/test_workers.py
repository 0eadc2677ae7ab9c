"""An experiment killed outright leaves none of its worker processes running (Linux's parent-death signal)."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.brains.test_study import _children, _state


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the kernel's parent-death signal is Linux's")
def test_a_killed_experiment_leaves_no_worker_running(tmp_path) -> None:
    code = "import sys; from tankarena.cli import main; sys.argv = ['tankarena'] + sys.argv[1:]; main()"
    parent = subprocess.Popen([sys.executable, "-c", code, "experiment", "000-fig2", "--repeats", "10", "--workers",
                               "2", "--out", str(tmp_path / "e")], cwd=Path(__file__).parents[2],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    children: set[int] = set()
    deadline = time.monotonic() + 60
    while len(children) < 2 and time.monotonic() < deadline:
        time.sleep(0.2)
        children = set(_children(parent.pid))
    assert len(children) >= 2, "the experiment started no workers"
    parent.kill()
    parent.wait()
    deadline = time.monotonic() + 20
    while any(Path(f"/proc/{pid}").exists() and _state(pid) != "Z" for pid in children):
        assert time.monotonic() < deadline, f"workers still running after their experiment was killed: {children}"
        time.sleep(0.2)
