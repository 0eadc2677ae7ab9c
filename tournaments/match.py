"""Play one match in this process and turn its outcome, or its failure, into a :class:`MatchRecord`."""

from __future__ import annotations

import tempfile
import time
import traceback
from collections.abc import Callable
from pathlib import Path

from arena import BattleResults
from bots import Robot, Team, create_battle
from bots.sandbox import SandboxedBot
from bots.team import is_team_spec, parse_team_spec
from tournaments.config import TournamentConfig
from tournaments.record import Fault, MatchRecord, trim_detail
from tournaments.schedule import Match

BotResolver = Callable[[str], "type[Robot] | SandboxedBot"]
"""Turns a bot spec into its class (``bots.loader.load_bot_class``, or a cache around it)."""


class BotCache:
    """Loads the bots of each match: a file or module bot afresh every time, a built-in or learned bot once.

    A bot's module-level state (a counter, a learned table kept in a global) would otherwise carry over from one
    match to the next on the same worker, and results would depend on how matches are spread over workers. The
    built-in samples keep no module state and learned bots (``lut:``, ``nn:``) play greedy from their file, so
    those are loaded once per process. ``aliases`` maps a spec to where it is loaded from instead (a copy of its
    file shipped to this machine). With ``sandbox``, a file or module bot is not loaded here at all: it becomes a
    ``SandboxedBot``, which each match plays in a fresh confined process.
    """

    def __init__(self, aliases: dict[str, str] | None = None, sandbox: bool = False) -> None:
        self._classes: dict[str, type[Robot] | SandboxedBot] = {}
        self._aliases = aliases or {}
        self.sandbox = sandbox

    def __call__(self, spec: str) -> type[Robot] | SandboxedBot:
        from bots.loader import is_code_spec, load_bot_class

        source = self._aliases.get(spec, spec)
        if is_code_spec(source):  # loaded afresh for every match, in a sandbox or here
            return SandboxedBot(source) if self.sandbox else load_bot_class(source)
        if spec not in self._classes:
            self._classes[spec] = load_bot_class(source)
        return self._classes[spec]


def play_match(config: TournamentConfig, match: Match, resolve: BotResolver) -> MatchRecord:
    """Run ``match`` here (in the main thread, where the engine's hang watchdog works) and record it.

    Each match gives its bots a fresh, empty data directory, so that what a bot wrote in an earlier match (on
    whichever worker) cannot change this one: the results stay the same however the matches are spread.

    A bot that raises, hangs or skips turns is a fault inside an ``ok`` match (the engine disables it and
    plays on); a bot that cannot be loaded, memory running out or an engine error makes the match ``failed``.
    """
    from bots.loader import BotLoadError

    specs = tuple(config.bots[i] for i in match.bots)
    started = time.perf_counter()
    try:
        classes = [_resolve_team(spec, resolve) if is_team_spec(spec) else resolve(spec) for spec in specs]
        with tempfile.TemporaryDirectory(prefix="tankarena-match-") as data_dir:
            battle = create_battle(classes, config.battle_settings(match.rounds), seed=match.seed,
                                   data_dir=Path(data_dir))
            robots = battle.names
            results = battle.run()
    except BotLoadError as exc:
        return failed_record(config, match, f"cannot load a bot: {exc}", time.perf_counter() - started)
    except MemoryError:
        return failed_record(config, match, "out of memory (MemoryError) while playing the match",
                             time.perf_counter() - started)
    except Exception as exc:  # noqa: BLE001 - an engine bug fails this match, not the tournament
        detail = trim_detail(traceback.format_exc())
        return failed_record(config, match, f"engine error: {type(exc).__name__}: {exc}\n{detail}",
                             time.perf_counter() - started)
    return _record(match, specs, robots, results, time.perf_counter() - started)


def _resolve_team(spec: str, resolve: BotResolver) -> Team:
    """A team spec's team, each member resolved as a bot of its own."""
    team = parse_team_spec(spec)
    return Team(team.name, tuple(resolve(member) for member in team.members))


def failed_record(config: TournamentConfig, match: Match, reason: str, elapsed: float = 0.0) -> MatchRecord:
    """The record of a match that could not be played to its end."""
    specs = tuple(config.bots[i] for i in match.bots)
    return MatchRecord(match.index, specs, match.seed, match.first_round, match.rounds, "failed", reason,
                       elapsed=elapsed)


def _record(match: Match, specs: tuple[str, ...], robots: list[str], results: BattleResults,
            elapsed: float) -> MatchRecord:
    team_of = {member: team for team, members in results.teams.items() for member in members}
    names = list(dict.fromkeys(team_of.get(robot, robot) for robot in robots))  # one per participant, in order
    position = {name: i for i, name in enumerate(names)}
    for team, members in results.teams.items():  # a team member's faults are its team's
        position.update(dict.fromkeys(members, position[team]))
    rows = {row.name: row for row in results.robots}
    totals = tuple(rows[name] for name in names)
    faults = tuple(Fault(position[f.name], f.round, f.time, f.reason, trim_detail(f.detail))
                   for f in results.faults)
    return MatchRecord(
        match.index, specs, match.seed, match.first_round, match.rounds, "ok",
        winners=tuple(None if r.winner is None else position[r.winner] for r in results.rounds),
        turns=tuple(r.turns for r in results.rounds),
        scores=tuple(tuple(sum(r.scores[m] for m in results.teams.get(name, (name,))) for name in names)
                     for r in results.rounds),
        totals=totals, faults=faults, elapsed=elapsed)

