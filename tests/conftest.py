"""Shared helpers for the test suite."""

from __future__ import annotations

import os
from pathlib import Path

from bots.java.jvm import ROBOCODE_JAR_ENV, ROBOTS_PATH_ENV, JavaUnavailable, default_robots_path, robocode_jar

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

ROBOCODE_FIXTURES = Path(__file__).parent / "fixtures" / "robocode-1.9.3.9"
"""Robocode's robot API jar and sample robots, unchanged (see its README): used where none is installed."""


def _use_vendored_robocode() -> None:
    """Point the Java host at the vendored robocode.jar and sample robots where no Robocode is installed."""
    try:
        robocode_jar()
    except JavaUnavailable:
        os.environ[ROBOCODE_JAR_ENV] = str(ROBOCODE_FIXTURES / "robocode.jar")
    if not default_robots_path().is_dir():
        os.environ[ROBOTS_PATH_ENV] = str(ROBOCODE_FIXTURES / "robots")


_use_vendored_robocode()
