"""Reader for real Robocode 1.9.3.9 `-recordXML` battle traces (streaming, stdlib only).

File layout (pixels, origin bottom-left, y up; angles in radians, 0 = north, clockwise):
`<record><recordInfo robotCount roundsCount><rules battlefieldWidth battlefieldHeight numRounds gunCoolingRate
inactivityTime/><rounds><turns value=N/>...</rounds></recordInfo><turns><turn round turn><robots><robot id
vsName state energy x y bodyHeading gunHeading radarHeading gunHeat velocity teamName name sName [out]><score
.../></robot>...</robots><bullets><bullet id state power [victim] x y [frame] [isExplosion explosion]/>...
</bullets></turn>...</turns></record>`. Rounds are 0-based; turn 0 (the start positions) is recorded, so a
round of N recorded turns holds turns 0..N-1. Bullets carry no heading (only state FIRED would, and it never
appears: a bullet moves in the turn it is fired), so `BulletTurn.heading` is derived from the motion.
"""

from __future__ import annotations

import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Collection, Iterator
from dataclasses import dataclass, replace
from typing import BinaryIO

__all__ = [
    "BattleSettings",
    "BulletState",
    "BulletTurn",
    "RobocodeRecording",
    "RobotScore",
    "RobotTurn",
    "RoundRecording",
    "Turn",
    "iter_robocode_turns",
    "read_robocode_xml",
]


@dataclass(frozen=True)
class BattleSettings:
    """Battle rules from `<recordInfo>` (field, rounds, cooling, round lengths) and the robots' names."""

    width: int
    height: int
    num_rounds: int
    gun_cooling_rate: float
    inactivity_time: int
    robot_count: int
    rounds_count: int
    turns_per_round: tuple[int, ...]
    robot_names: tuple[str, ...] = ()


@dataclass(frozen=True)
class RobotScore:
    """A robot's `<score>`: battle totals so far (`total_*`) and the current round's (`current_*`)."""

    total_score: float
    total_survival_score: float
    total_last_survivor_bonus: float
    total_bullet_damage_score: float
    total_bullet_kill_bonus: float
    total_ramming_damage_score: float
    total_ramming_kill_bonus: float
    total_firsts: int
    total_seconds: int
    total_thirds: int
    current_score: float
    current_survival_score: float
    current_bullet_damage_score: float
    current_bullet_kill_bonus: float
    current_ramming_damage_score: float
    current_ramming_kill_bonus: float


@dataclass(frozen=True)
class RobotTurn:
    """One robot's state at the end of a turn (`<robot>`); state is ACTIVE, HIT_WALL, HIT_ROBOT or DEAD."""

    index: int
    name: str
    short_name: str
    state: str
    energy: float
    x: float
    y: float
    body_heading: float
    gun_heading: float
    radar_heading: float
    velocity: float
    gun_heat: float
    score: RobotScore | None
    output: str | None


class BulletState:
    """Bullet state names used by the file (`robocode.control.snapshot.BulletState`)."""

    FIRED = "FIRED"
    MOVING = "MOVING"
    HIT_VICTIM = "HIT_VICTIM"
    HIT_BULLET = "HIT_BULLET"
    HIT_WALL = "HIT_WALL"
    EXPLODED = "EXPLODED"
    INACTIVE = "INACTIVE"


@dataclass(frozen=True)
class BulletTurn:
    """One bullet (or robot-death explosion) at the end of a turn (`<bullet>`).

    `id` is "owner-n"; `x`, `y` are the paint position (for HIT_VICTIM: victim position + impact offset).
    `heading` is the recorded heading if present (FIRED only), else derived from the motion, else None.
    """

    id: str
    owner: int
    bullet_id: int
    state: str
    power: float
    x: float
    y: float
    heading: float | None
    heading_recorded: bool
    victim: int | None
    frame: int
    is_explosion: bool
    explosion_image: int | None


@dataclass(frozen=True)
class Turn:
    """All robots (in index order) and bullets at the end of one turn."""

    round: int
    turn: int
    robots: tuple[RobotTurn, ...]
    bullets: tuple[BulletTurn, ...]

    def robot(self, name: str) -> RobotTurn:
        """The robot with this full or short name (e.g. "sample.SpinBot" or "SpinBot")."""
        for r in self.robots:
            if name in (r.name, r.short_name):
                return r
        raise KeyError(name)


@dataclass(frozen=True)
class RoundRecording:
    """The recorded turns of one round (possibly cut at `max_turns`)."""

    round: int
    turns: tuple[Turn, ...]
    complete: bool


@dataclass(frozen=True)
class RobocodeRecording:
    """A parsed `-recordXML` trace: settings, robot names in index order and the selected rounds."""

    settings: BattleSettings
    robot_names: tuple[str, ...]
    rounds: tuple[RoundRecording, ...]

    def round(self, index: int) -> RoundRecording:
        """The round with this 0-based index."""
        for r in self.rounds:
            if r.round == index:
                return r
        raise KeyError(index)


_SCORE_FIELDS = tuple(RobotScore.__dataclass_fields__)


def _camel(name: str) -> str:
    """snake_case -> camelCase."""
    head, *rest = name.split("_")
    return head + "".join(p.capitalize() for p in rest)


_SCORE_ATTRS = tuple(
    (_camel(f), f, f in ("total_firsts", "total_seconds", "total_thirds")) for f in _SCORE_FIELDS
)
_ID_RE = re.compile(r"^(\d+)-(\d+)$")


def _attr(elem: ET.Element, name: str, where: str) -> str:
    """A required attribute, or ValueError naming the element."""
    value = elem.get(name)
    if value is None:
        raise ValueError(f"{where}: <{elem.tag}> lacks attribute {name!r}")
    return value


def _float(elem: ET.Element, name: str, where: str) -> float:
    """A required float attribute (Java's Double.toString syntax)."""
    text = _attr(elem, name, where)
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"{where}: <{elem.tag} {name}={text!r}> is not a number") from None


def _int(elem: ET.Element, name: str, where: str, default: int | None = None) -> int:
    """A required (or defaulted) integer attribute."""
    text = elem.get(name)
    if text is None:
        if default is None:
            raise ValueError(f"{where}: <{elem.tag}> lacks attribute {name!r}")
        return default
    try:
        return int(text)
    except ValueError:
        raise ValueError(f"{where}: <{elem.tag} {name}={text!r}> is not an integer") from None


def _parse_score(elem: ET.Element | None, where: str) -> RobotScore | None:
    """The `<score>` child of a robot, if any."""
    if elem is None:
        return None
    values: dict[str, float | int] = {}
    for attr, field, is_int in _SCORE_ATTRS:
        text = elem.get(attr)
        values[field] = 0 if text is None else (int(text) if is_int else float(text))
    try:
        return RobotScore(**values)  # type: ignore[arg-type]
    except ValueError as exc:
        raise ValueError(f"{where}: bad <score>: {exc}") from None


def _parse_robot(elem: ET.Element, where: str) -> RobotTurn:
    """One `<robot>` element."""
    name = elem.get("name") or elem.get("sName") or elem.get("vsName") or f"robot{elem.get('id')}"
    return RobotTurn(
        index=_int(elem, "id", where),
        name=name,
        short_name=elem.get("sName") or name,
        state=_attr(elem, "state", where),
        energy=_float(elem, "energy", where),
        x=_float(elem, "x", where),
        y=_float(elem, "y", where),
        body_heading=_float(elem, "bodyHeading", where),
        gun_heading=_float(elem, "gunHeading", where),
        radar_heading=_float(elem, "radarHeading", where),
        velocity=_float(elem, "velocity", where),
        gun_heat=_float(elem, "gunHeat", where),
        score=_parse_score(elem.find("score"), where),
        output=elem.get("out"),
    )


def _heading(dx: float, dy: float) -> float:
    """Robocode heading of the vector (dx, dy) in [0, 2pi)."""
    h = math.atan2(dx, dy)
    return h + 2.0 * math.pi if h < 0.0 else h


def _parse_bullet(
    elem: ET.Element,
    where: str,
    prev_bullets: dict[str, BulletTurn],
    prev_robots: dict[int, RobotTurn],
) -> BulletTurn:
    """One `<bullet>` element; the heading is derived from the previous turn when not recorded."""
    bid = _attr(elem, "id", where)
    m = _ID_RE.match(bid)
    if m is None:
        raise ValueError(f"{where}: bullet id {bid!r} is not 'owner-n'")
    owner = _int(elem, "owner", where, default=int(m.group(1)))
    state = _attr(elem, "state", where)
    x, y = _float(elem, "x", where), _float(elem, "y", where)
    recorded = elem.get("heading")
    heading: float | None
    if recorded is not None:
        heading = _float(elem, "heading", where)
    else:
        heading = None
        prev = prev_bullets.get(bid)
        if state == BulletState.MOVING:
            if prev is not None and prev.state in (BulletState.MOVING, BulletState.FIRED):
                if (x, y) != (prev.x, prev.y):
                    heading = _heading(x - prev.x, y - prev.y)
            elif (
                prev is None
                and (shooter := prev_robots.get(owner)) is not None
                and (x, y) != (shooter.x, shooter.y)
            ):
                # first sighting: fired from the owner's start-of-turn (= previous turn's) position
                heading = _heading(x - shooter.x, y - shooter.y)
        if heading is None and prev is not None:
            heading = prev.heading
    victim = elem.get("victim")
    explosion = elem.get("explosion")
    return BulletTurn(
        id=bid,
        owner=owner,
        bullet_id=int(m.group(2)),
        state=state,
        power=_float(elem, "power", where) if elem.get("power") is not None else 0.0,
        x=x,
        y=y,
        heading=heading,
        heading_recorded=recorded is not None,
        victim=None if victim is None else _int(elem, "victim", where),
        frame=_int(elem, "frame", where, default=0),
        is_explosion=elem.get("isExplosion") == "true",
        explosion_image=None if explosion is None else _int(elem, "explosion", where),
    )


def _parse_settings(info: ET.Element, where: str) -> BattleSettings:
    """The `<recordInfo>` element (with its `<rules>` and `<rounds>` children)."""
    rules = info.find("rules")
    if rules is None:
        raise ValueError(f"{where}: <recordInfo> has no <rules>")
    rounds = info.find("rounds")
    turns = tuple(_int(t, "value", where) for t in rounds.findall("turns")) if rounds is not None else ()
    return BattleSettings(
        width=_int(rules, "battlefieldWidth", where),
        height=_int(rules, "battlefieldHeight", where),
        num_rounds=_int(rules, "numRounds", where),
        gun_cooling_rate=_float(rules, "gunCoolingRate", where),
        inactivity_time=_int(rules, "inactivityTime", where, default=450),
        robot_count=_int(info, "robotCount", where),
        rounds_count=_int(info, "roundsCount", where),
        turns_per_round=turns,
    )


def _round_filter(rounds: int | Collection[int] | None) -> tuple[Collection[int] | None, int | None]:
    """Normalise `rounds` to (wanted indices or None for all, last wanted index or None)."""
    if rounds is None:
        return None, None
    if isinstance(rounds, int):
        if rounds < 0:
            raise ValueError("rounds must be >= 0")
        return range(rounds), rounds - 1
    wanted = frozenset(rounds)
    return wanted, max(wanted) if wanted else -1


def iter_robocode_turns(
    path: str | os.PathLike[str],
    rounds: int | Collection[int] | None = None,
    max_turns: int | None = None,
) -> Iterator[BattleSettings | Turn]:
    """Stream a trace: yields its BattleSettings (with robot names) first, then each selected Turn in order.

    `rounds`: an int keeps the first n rounds, a collection keeps those 0-based indices; `max_turns` keeps at
    most that many turns (0..max_turns-1) per round. Reading stops once nothing more is wanted.
    """
    where = os.fspath(path)
    wanted, last_round = _round_filter(rounds)
    if max_turns is not None and max_turns < 0:
        raise ValueError("max_turns must be >= 0")
    with open(where, "rb") as fh:
        yield from _iter_file(fh, where, wanted, last_round, max_turns)


def _iter_file(
    fh: BinaryIO,
    where: str,
    wanted: Collection[int] | None,
    last_round: int | None,
    max_turns: int | None,
) -> Iterator[BattleSettings | Turn]:
    """The body of iter_robocode_turns on an open file."""
    stack: list[str] = []
    turns_parent: ET.Element | None = None
    seen_info = seen_turns = False
    pending: BattleSettings | None = None
    prev_key: tuple[int, int] | None = None
    prev_bullets: dict[str, BulletTurn] = {}
    prev_robots: dict[int, RobotTurn] = {}
    try:
        for event, elem in ET.iterparse(fh, events=("start", "end")):
            if event == "start":
                stack.append(elem.tag)
                if len(stack) == 1 and elem.tag != "record":
                    raise ValueError(f"{where}: root element is <{elem.tag}>, expected <record>")
                if stack == ["record", "turns"]:
                    if not seen_info:
                        raise ValueError(f"{where}: <turns> before <recordInfo>")
                    turns_parent, seen_turns = elem, True
                continue
            stack.pop()
            if elem.tag == "recordInfo" and len(stack) == 1:
                seen_info = True
                pending = _parse_settings(elem, where)
                elem.clear()
            elif elem.tag == "turn" and len(stack) == 2 and turns_parent is not None:
                rnd, tnum = _int(elem, "round", where), _int(elem, "turn", where)
                if pending is not None:
                    names = tuple(
                        r.get("name") or r.get("sName") or f"robot{r.get('id')}" for r in elem.iter("robot")
                    )
                    yield replace(pending, robot_names=names)
                    pending = None
                    if last_round is not None and last_round < 0:
                        return  # no rounds wanted
                if prev_key is not None and rnd != prev_key[0]:
                    prev_bullets, prev_robots = {}, {}
                    if last_round is not None and prev_key[0] >= last_round:
                        return
                keep = (wanted is None or rnd in wanted) and (max_turns is None or tnum < max_turns)
                if keep:
                    w = f"{where}: round {rnd} turn {tnum}"
                    robots_elem = elem.find("robots")
                    bullets_elem = elem.find("bullets")
                    robots = tuple(
                        _parse_robot(r, w) for r in (robots_elem if robots_elem is not None else ())
                    )
                    bullets = tuple(
                        _parse_bullet(b, w, prev_bullets, prev_robots)
                        for b in (bullets_elem if bullets_elem is not None else ())
                    )
                    prev_bullets = {b.id: b for b in bullets}
                    prev_robots = {r.index: r for r in robots}
                    yield Turn(round=rnd, turn=tnum, robots=robots, bullets=bullets)
                elif (
                    max_turns is not None
                    and tnum >= max_turns
                    and last_round is not None
                    and rnd >= last_round
                ):
                    return
                prev_key = (rnd, tnum)
                turns_parent.clear()
        if not seen_info:
            raise ValueError(f"{where}: no <recordInfo> element: not a Robocode -recordXML file")
        if pending is not None:
            yield pending
        if not seen_turns:
            raise ValueError(f"{where}: no <turns> element: not a Robocode -recordXML file")
    except ET.ParseError as exc:
        line, col = exc.position
        raise ValueError(
            f"{where}: malformed or truncated Robocode XML at line {line}, column {col}: {exc}"
        ) from None


def read_robocode_xml(
    path: str | os.PathLike[str],
    rounds: int | Collection[int] | None = None,
    max_turns: int | None = None,
) -> RobocodeRecording:
    """Read a Robocode `-recordXML` trace; ValueError if it is truncated, malformed or not a trace.

    `rounds` (an int = the first n rounds, or 0-based indices) and `max_turns` (per round) limit what is kept.
    """
    settings: BattleSettings | None = None
    by_round: dict[int, list[Turn]] = {}
    for item in iter_robocode_turns(path, rounds=rounds, max_turns=max_turns):
        if isinstance(item, BattleSettings):
            settings = item
            continue
        by_round.setdefault(item.round, []).append(item)
    where = os.fspath(path)
    if settings is None:
        raise ValueError(f"{where}: no <recordInfo> element: not a Robocode -recordXML file")
    if rounds is None and max_turns is None and len(by_round) != len(settings.turns_per_round):
        raise ValueError(
            f"{where}: {len(by_round)} rounds recorded, header lists {len(settings.turns_per_round)}"
        )
    out: list[RoundRecording] = []
    for rnd, turns in by_round.items():
        expected = settings.turns_per_round[rnd] if rnd < len(settings.turns_per_round) else None
        complete = expected is not None and len(turns) == expected
        if max_turns is None and expected is not None and len(turns) != expected:
            raise ValueError(f"{where}: round {rnd} has {len(turns)} turns, header says {expected}")
        out.append(RoundRecording(round=rnd, turns=tuple(turns), complete=complete))
    return RobocodeRecording(settings=settings, robot_names=settings.robot_names, rounds=tuple(out))
