"""Build a battle from bot names or classes: the Python API beside ``tankarena battle``."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from arena import Battle, BattleSettings, Controller, InitialPosition
from bots.robot import BotController, Robot

BotSpec = str | type[Robot] | Controller
"""A bot: a name or path understood by :func:`bots.loader.load_bot_class`, a bot class, or a controller."""


def make_controllers(bots: Sequence[BotSpec], seed: int | None = None) -> list[Controller]:
    """One controller per bot; each bot's own random generator is derived from ``seed``."""
    entropy = np.random.SeedSequence(seed).entropy
    controllers: list[Controller] = []
    for spec in bots:
        if isinstance(spec, str):
            from bots.loader import load_bot_class

            controllers.append(BotController(load_bot_class(spec), entropy=entropy))
        elif isinstance(spec, type) and issubclass(spec, Robot):
            controllers.append(BotController(spec, entropy=entropy))
        else:
            controllers.append(spec)  # already a controller
    return controllers


def create_battle(bots: Sequence[BotSpec], settings: BattleSettings | None = None, seed: int | None = None,
                  positions: Sequence[InitialPosition | None] | None = None,
                  data_dir: Path | None = None,
                  obstacles: Sequence[Sequence[tuple[float, float]]] | None = None) -> Battle:
    """A ready-to-run battle between ``bots``.

    >>> results = create_battle(["SpinBot", "Walls"], BattleSettings(num_rounds=3), seed=1).run()  # doctest: +SKIP
    >>> print(results.table())                                                                     # doctest: +SKIP
    """
    return Battle(settings or BattleSettings(), make_controllers(bots, seed), seed=seed, positions=positions,
                  data_dir=data_dir, obstacles=obstacles)


def parse_positions(text: str) -> list[InitialPosition]:
    """Parse Robocode's ``initialPositions`` syntax: ``(50,50,0),(?,?,90)``; '?' is random."""
    positions: list[InitialPosition] = []
    body = text.strip()
    if not body:
        return positions
    for chunk in body.replace(" ", "").split("),"):
        parts = chunk.strip("()").split(",")
        if len(parts) != 3:
            raise ValueError(f"a position is (x,y,heading), not {chunk.strip('()')!r}")
        values: list[float | None] = []
        for part in parts:
            if part in ("?", ""):
                values.append(None)
                continue
            try:
                values.append(float(part))
            except ValueError:
                raise ValueError(f"{part!r} in {text!r} is not a number or '?'") from None
        positions.append((values[0], values[1], values[2]))
    return positions
