"""Build a battle from bot names or classes: the Python API beside ``tankarena battle``."""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial
from pathlib import Path

import numpy as np

from arena import Battle, BattleSettings, Controller, InitialPosition
from bots.robot import BotController, Robot
from bots.sandbox import SandboxedBot
from bots.team import Team, is_team_spec, parse_team_spec

BotSpec = str | type[Robot] | type | Controller | SandboxedBot | Team
"""A bot: a name or path understood by :func:`bots.loader.load_bot_class`, a bot class (or a class with a
``controller(entropy, hang_timeout)`` class method, as :class:`bots.java.JavaBot`), a controller, a
:class:`bots.sandbox.SandboxedBot` (played in a confined process of its own), or a team: a
:class:`bots.team.Team`, 'team:Name=botA,botB' or a Robocode ``.team`` file."""


def expand_teams(bots: Sequence[BotSpec]) -> tuple[list[BotSpec], list[str | None]]:
    """The robots of ``bots`` with each team's members in its place, and each robot's team name (None: none)."""
    robots: list[BotSpec] = []
    teams: list[str | None] = []
    for spec in bots:
        team = parse_team_spec(spec) if is_team_spec(spec) else spec
        if isinstance(team, Team):
            robots.extend(team.members)
            teams.extend([team.name] * len(team.members))
        else:
            robots.append(spec)
            teams.append(None)
    return robots, teams


def make_controllers(bots: Sequence[BotSpec], seed: int | None = None, sandbox: bool = False,
                     hang_timeout: float = 1.0, hang_wall_timeout: float | None = None) -> list[Controller]:
    """One controller per bot; each bot's own random generator is derived from ``seed``.

    With ``sandbox``, bots named by a file or module spec run in a sandbox (``bots.sandbox``); built-in samples
    and learned bots stay in this process. ``hang_timeout`` and ``hang_wall_timeout`` are the battle's, for the
    sandboxed bots.
    """
    entropy = np.random.SeedSequence(seed).entropy
    controllers: list[Controller] = []
    for spec in bots:
        if isinstance(spec, str) and sandbox:
            from bots.loader import is_code_spec

            if is_code_spec(spec):
                spec = SandboxedBot(spec)
        if isinstance(spec, SandboxedBot):
            try:
                controllers.append(spec.controller(entropy, hang_timeout, hang_wall_timeout))
            except BaseException:
                _close(controllers)
                raise
        elif isinstance(spec, str):
            from bots.loader import is_code_spec, load_bot_class

            # a file or module is executed afresh for each battle (its statics per battle); built-ins are ours
            reload = partial(load_bot_class, spec) if is_code_spec(spec) else None
            try:
                bot_class = load_bot_class(spec)
                if issubclass(bot_class, Robot):
                    controllers.append(BotController(bot_class, entropy=entropy, reload=reload))
                else:  # a class that plays through a controller of its own (a Java robot)
                    controllers.append(bot_class.controller(entropy, hang_timeout))
            except BaseException:
                _close(controllers)
                raise
        elif isinstance(spec, type) and issubclass(spec, Robot):
            controllers.append(BotController(spec, entropy=entropy))
        elif isinstance(spec, type) and hasattr(spec, "controller"):
            controllers.append(spec.controller(entropy, hang_timeout))
        else:
            controllers.append(spec)  # already a controller
    return controllers


def _close(controllers: Sequence[Controller]) -> None:
    """End the processes of the sandboxed bots already made when a later bot fails to load."""
    for controller in controllers:
        close = getattr(controller, "close", None)
        if close is not None:
            close()


def create_battle(bots: Sequence[BotSpec], settings: BattleSettings | None = None, seed: int | None = None,
                  positions: Sequence[InitialPosition | None] | None = None,
                  data_dir: Path | None = None,
                  obstacles: Sequence[Sequence[tuple[float, float]]] | None = None,
                  sandbox: bool = False) -> Battle:
    """A ready-to-run battle between ``bots``; ``sandbox`` plays file and module bots in sandboxes.

    >>> results = create_battle(["SpinBot", "Walls"], BattleSettings(num_rounds=3), seed=1).run()  # doctest: +SKIP
    >>> print(results.table())                                                                     # doctest: +SKIP
    """
    settings = settings or BattleSettings()
    robots, teams = expand_teams(bots)
    if positions is not None:
        check_positions(positions, len(robots), settings.width, settings.height)
    controllers = make_controllers(robots, seed, sandbox, settings.hang_timeout, settings.hang_wall_timeout)
    try:
        return Battle(settings, controllers, seed=seed, positions=positions, data_dir=data_dir,
                      obstacles=obstacles, teams=teams if any(t is not None for t in teams) else None)
    except BaseException:
        _close(controllers)
        raise


def check_positions(positions: Sequence[InitialPosition | None], bots: int, width: float, height: float) -> None:
    """Refuse fixed starts that do not fit the battle: one per bot, each tank wholly on the field."""
    if len(positions) != bots:
        raise ValueError(f"{len(positions)} position(s) for {bots} bot(s): give one per bot, in the bots' order "
                         "('(?,?,?)' for a random one)")
    half = 18.0  # half a tank: its centre must keep the whole box on the field
    for i, position in enumerate(positions, 1):
        if position is None:
            continue
        x, y, heading = position
        for name, value, low, high in (("x", x, half, width - half), ("y", y, half, height - half)):
            if value is not None and not low <= value <= high:
                raise ValueError(f"position {i}: {name} = {value:g} puts the tank off the {width:g}x{height:g} "
                                 f"field ({name} runs from {low:g} to {high:g})")
        if heading is not None and not np.isfinite(heading):
            raise ValueError(f"position {i}: the heading must be a number of degrees, not {heading:g}")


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
                value = float(part)
            except ValueError:
                raise ValueError(f"{part!r} in {text!r} is not a number or '?'") from None
            if not np.isfinite(value):
                raise ValueError(f"{part!r} in {text!r} is not a finite number or '?'")
            values.append(value)
        positions.append((values[0], values[1], values[2]))
    return positions
