"""An experiment killed outright leaves none of its worker processes running (Linux's parent-death signal)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.brains.test_study import kill_and_check_workers_end


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the kernel's parent-death signal is Linux's")
def test_a_killed_experiment_leaves_no_worker_running(tmp_path) -> None:
    code = "import sys; from tankarena.cli import main; sys.argv = ['tankarena'] + sys.argv[1:]; main()"
    parent = subprocess.Popen([sys.executable, "-c", code, "experiment", "000-fig2", "--repeats", "10", "--workers",
                               "2", "--out", str(tmp_path / "e")], cwd=Path(__file__).parents[2],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    kill_and_check_workers_end(parent, 2)
