"""Robocode's teams: ``TeamRobot`` (messages and teammates), the ``Droid`` marker and ``Team``, a team to battle.

A team battles as one contestant: its robots score for the team (not for hitting or ramming each other), its
first robot is the leader (100 energy more; when it dies every living teammate loses 30), a droid has 20 energy
more and no radar, and the round ends when one team (or robot) is left. Messages are pickled when sent and reach
their living teammates the next turn as a ``MessageEvent``, as Robocode serializes them (at most 32,768 bytes).
"""

from __future__ import annotations

import pickle
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from arena.events import Event, MessageEvent
from bots.robot import AdvancedRobot, Droid

__all__ = ["MAX_MESSAGE_SIZE", "Droid", "Team", "TeamRobot", "is_team_spec", "parse_team_spec"]

MAX_MESSAGE_SIZE = 32768
"""The largest message, pickled, in bytes (Robocode's ``TeamRobotProxy.MAX_MESSAGE_SIZE``)."""


class TeamRobot(AdvancedRobot):
    """Robocode's ``TeamRobot``: an ``AdvancedRobot`` that knows its teammates and sends them messages."""

    def _attach(self, *args: object, **kwargs: object) -> None:
        super()._attach(*args, **kwargs)  # type: ignore[arg-type]
        self._outbox: list[tuple[str | None, bytes]] = []

    def on_message_received(self, event: MessageEvent) -> None:
        """A teammate's message arrived (``event.sender``, ``event.message``)."""

    def get_teammates(self) -> tuple[str, ...] | None:
        """The names of this robot's teammates (itself left out), or None when it is in no team."""
        return self._statics.teammates

    def is_teammate(self, name: str | None) -> bool:
        """Whether ``name`` is this robot's own name or a teammate's."""
        if name is None:
            return False
        return name == self._statics.name or name in (self._statics.teammates or ())

    def send_message(self, name: str | None, message: Any) -> None:
        """Send a copy of ``message`` (any picklable object) to the teammates whose names start with ``name``
        (this robot too, if its own name does); they get it next turn. None: every other teammate."""
        data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
        if len(data) > MAX_MESSAGE_SIZE:
            raise ValueError(f"Message too big. {len(data)}>{MAX_MESSAGE_SIZE}")
        self._outbox.append((name, data))

    def broadcast_message(self, message: Any) -> None:
        """Send a copy of ``message`` to every other teammate; they get it next turn."""
        self.send_message(None, message)

    def get_message_events(self) -> list[Event]:
        """Waiting MessageEvents."""
        return self._events_of("MessageEvent")

    def _take_messages(self) -> list[tuple[str | None, bytes]]:
        """The messages sent since the engine last took them."""
        outbox = self._outbox
        self._outbox = []
        return outbox


@dataclass(frozen=True)
class Team:
    """A team to battle: its name and its robots' bot specs (its leader first), as a Robocode ``.team`` file."""

    name: str
    members: tuple[Any, ...]

    def __post_init__(self) -> None:
        if not self.name.strip():
            raise ValueError("a team needs a name")
        if not self.members:
            raise ValueError(f"team {self.name!r} has no members: name at least one robot")


TEAM_PREFIX = "team:"


def is_team_spec(spec: object) -> bool:
    """Whether ``spec`` names a team: 'team:Name=botA,botB' or a Robocode ``.team`` file."""
    return isinstance(spec, str) and (spec.startswith(TEAM_PREFIX) or spec.endswith(".team"))


def parse_team_spec(spec: str) -> Team:
    """A team from 'team:Name=botA,botB,...', a built-in team ('team:MyFirstTeam'), a Robocode ``.team`` file
    (its ``team.members`` line; members that are files are found next to the team file) or a compiled Robocode
    team ('team:java:sampleteam.MyFirstTeam', 'team:java:path/to/robots.jar:pkg.MyTeam': its ``.team`` file
    among the Java robots, its members played as ``java:`` robots).

    >>> parse_team_spec("team:Duo=SpinBot,Walls")
    Team(name='Duo', members=('SpinBot', 'Walls'))
    """
    if spec.startswith(TEAM_PREFIX):
        rest = spec[len(TEAM_PREFIX):]
        if rest.strip().casefold().startswith("java:"):
            from bots.java import parse_java_team

            return Team(*parse_java_team(rest))
        name, sep, members = rest.partition("=")
        if not sep:
            from bots.samples import SAMPLE_TEAMS

            if name.strip() in SAMPLE_TEAMS:
                return Team(name.strip(), SAMPLE_TEAMS[name.strip()])
            raise ValueError(f"no built-in team {name.strip()!r} (built in: {', '.join(SAMPLE_TEAMS)}); a team "
                             f"of your own reads 'team:Name=botA,botB'")
        return Team(name.strip(), _members(members.split(","), None))
    path = Path(spec)
    if not path.is_file():
        raise ValueError(f"no team file {spec!r}: give a Robocode .team file or 'team:Name=botA,botB'")
    members_line = None
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        key, sep, value = line.partition("=")
        if sep and key.strip() == "team.members":
            members_line = value
    if members_line is None:
        raise ValueError(f"team file {spec!r} has no 'team.members=...' line")
    return Team(path.stem, _members(members_line.split(","), path.parent))


def _members(names: Sequence[str], folder: Path | None) -> tuple[str, ...]:
    members = []
    for name in (n.strip() for n in names):
        if not name:
            continue
        if folder is not None and (folder / name.split(":")[0]).is_file():
            name = str(folder / name)
        members.append(name)
    return tuple(members)
