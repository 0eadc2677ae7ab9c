"""Battle recordings: every turn of every round as numpy arrays, saved in a small, versioned zip file.

A recording holds what a replay needs: the settings, each turn's robot states, colours and bullets, the
robots' deaths (to draw their explosions) and the results. Record a battle with a :class:`Recorder`, import a
real Robocode ``-recordXML`` trace with :meth:`Recording.from_robocode_xml`, read either with
:func:`open_recording`.

File format ``tankarena-recording``, version 1: a zip archive (deflate) of ``header.json`` and ``.npy`` files.

- ``header.json``: ``{"format": "tankarena-recording", "version": 1, "source": "tankarena" | "robocode-xml",
  "settings": {BattleSettings fields}, "names": [...], "seed": int | null, "robot_fields": [...],
  "bullet_states": [...], "event_kinds": [...], "results": BattleResults.to_dict() | null}``.
- ``rounds.npy``, ``times.npy``: int32 (F,), the round and turn of each of the F frames in order (turn 0
  is the start of a round).
- ``robots.npy``: float64 (F, N, 11), per frame and robot the ``robot_fields`` (x, y, heading, gun_heading,
  radar_heading, velocity, energy, gun_heat, alive, scan_start, scan_sweep) as in ``RobotSnapshot``.
- ``colors.npy``: int16 (F, N, 5, 3), body, gun, radar, bullet and scan colour; -1 = Robocode's default.
- ``bullet_offsets.npy``: int64 (F + 1,); frame i's bullets are rows ``offsets[i]:offsets[i + 1]`` of
  ``bullets.npy`` (float64 (B, 4): x, y, heading, power) and ``bullet_codes.npy`` (int32 (B, 4): owner,
  state as an index into ``bullet_states``, frame, victim or -1).
- ``events.npy``: int32 (E, 4), round, turn, kind (index into ``event_kinds``), robot; ``death`` is the turn a
  robot died (its explosion starts then).

- ``paint.json`` (only in recordings of battles with painting on, ``tankarena battle --paint``): what the robots
  painted, a list of ``[frame, robot, kind, [r, g, b, alpha], stroke, [values...], text]`` with ``kind`` an
  index into ``arena.paint.KINDS`` (see ``arena.paint.PaintOp``). Readers that do not know it ignore it.

The two float64 arrays are stored packed so that deflate shrinks them, losslessly: as uint8 (8, size), the
byte planes of the values laid out with the frame (bullet) axis last, each XOR'd with the value before it on
that axis. Replaying a recording therefore gives back the battle's snapshots exactly.
"""

from __future__ import annotations

import functools
import io
import json
import math
import operator
import os
import zipfile
import zlib
from collections.abc import Callable, Collection, Iterator, Mapping
from dataclasses import asdict, dataclass, field, fields
from typing import TYPE_CHECKING, Any

import numpy as np

from arena.battle import BattleSettings
from arena.paint import KINDS as PAINT_KINDS
from arena.paint import PaintOp
from arena.snapshot import BulletSnapshot, RobotSnapshot, TurnSnapshot

if TYPE_CHECKING:
    from arena import robocode_xml
    from arena.battle import Battle, BattleResults

__all__ = ["FORMAT", "VERSION", "Recorder", "Recording", "RecordingError", "open_recording"]

FORMAT = "tankarena-recording"
"""The ``format`` value of a recording's header."""
VERSION = 1
"""The file-format version this module writes and reads."""
ROBOT_FIELDS = ("x", "y", "heading", "gun_heading", "radar_heading", "velocity", "energy", "gun_heat",
                "alive", "scan_start", "scan_sweep")
COLOR_FIELDS = ("body_color", "gun_color", "radar_color", "bullet_color", "scan_color")
BULLET_STATES = ("fired", "moving", "hit_victim", "hit_bullet", "hit_wall")
EVENT_KINDS = ("death",)
_DEATH = EVENT_KINDS.index("death")
_STATE_CODE = {state: code for code, state in enumerate(BULLET_STATES)}
_ARRAYS: dict[str, tuple[str, Callable[[int], tuple[int, ...]]]] = {
    # member -> (dtype, shape after the first axis for n robots)
    "rounds": ("int32", lambda n: ()),
    "times": ("int32", lambda n: ()),
    "colors": ("int16", lambda n: (n, len(COLOR_FIELDS), 3)),
    "bullet_offsets": ("int64", lambda n: ()),
    "bullet_codes": ("int32", lambda n: (4,)),
    "events": ("int32", lambda n: (4,)),
    "robots": ("float64", lambda n: (n, len(ROBOT_FIELDS))),
    "bullets": ("float64", lambda n: (4,)),
}
_PACKED = ("robots", "bullets")
_robot_values = operator.attrgetter(*ROBOT_FIELDS)
_robot_colors = operator.attrgetter(*COLOR_FIELDS)


@functools.lru_cache(maxsize=256)
def _color_values(colors: tuple[tuple[int, int, int] | None, ...]) -> tuple[int, ...]:
    """A robot's five colours as 15 numbers, -1 for Robocode's default (cached: colours rarely change)."""
    return tuple(v for c in colors for v in (c if c is not None else (-1, -1, -1)))
_ColorRow = tuple[tuple[int, int, int] | None, ...]


class RecordingError(ValueError):
    """Not a readable recording: truncated, corrupt, of another format or of an unknown version."""


@dataclass(frozen=True, eq=False)
class Recording:
    """A recorded battle in memory: per-frame numpy arrays, laid out as in the module docstring."""

    settings: BattleSettings
    names: tuple[str, ...]
    seed: int | None
    rounds: np.ndarray
    times: np.ndarray
    colors: np.ndarray
    bullet_offsets: np.ndarray
    bullet_codes: np.ndarray
    events: np.ndarray
    robots: np.ndarray
    bullets: np.ndarray
    results: dict[str, Any] | None = None
    source: str = "tankarena"
    paint: Mapping[int, tuple[tuple[PaintOp, ...], ...]] = field(default_factory=dict)
    """What the robots painted: frame -> each robot's paint operations (only frames where some robot painted)."""

    @property
    def num_frames(self) -> int:
        """Recorded turns over all rounds (each round's turn 0 included)."""
        return len(self.times)

    @property
    def round_numbers(self) -> list[int]:
        """The rounds in the recording, in order."""
        return [int(r) for r in np.unique(self.rounds)]

    def frames(self, round_num: int | None = None) -> range:
        """Indices of the frames of one round (or of all rounds); KeyError for a round not recorded."""
        if round_num is None:
            return range(self.num_frames)
        where = np.flatnonzero(self.rounds == round_num)
        if len(where) == 0:
            raise KeyError(round_num)
        return range(int(where[0]), int(where[-1]) + 1)

    def deaths(self, round_num: int) -> dict[int, int]:
        """The turn each robot died in a round (robot index -> turn), for drawing explosions."""
        rows = self.events[(self.events[:, 0] == round_num) & (self.events[:, 2] == _DEATH)]
        return {int(robot): int(turn) for _, turn, _, robot in rows}

    def snapshot(self, frame: int, paint: bool = True) -> TurnSnapshot:
        """The battle as it was at one frame, with what the robots painted if recorded (and ``paint``)."""
        robots = tuple(
            RobotSnapshot(name, *values[:8], bool(values[8]), values[9], values[10],
                          *(None if c[0] < 0 else tuple(c) for c in colors))
            for name, values, colors
            in zip(self.names, self.robots[frame].tolist(), self.colors[frame].tolist(), strict=True))
        start, stop = int(self.bullet_offsets[frame]), int(self.bullet_offsets[frame + 1])
        bullets = tuple(
            BulletSnapshot(owner, x, y, heading, power, BULLET_STATES[state], age,
                           None if victim < 0 else victim)
            for (x, y, heading, power), (owner, state, age, victim)
            in zip(self.bullets[start:stop].tolist(), self.bullet_codes[start:stop].tolist(), strict=True))
        painted = self.paint.get(frame, ()) if paint else ()
        return TurnSnapshot(int(self.rounds[frame]), int(self.times[frame]), robots, bullets, paint=painted)

    def snapshots(self, round_num: int | None = None, paint: bool = True) -> Iterator[TurnSnapshot]:
        """The snapshots of one round (or of all rounds), in order."""
        for frame in self.frames(round_num):
            yield self.snapshot(frame, paint)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the recording as a compressed zip file (format version :data:`VERSION`)."""
        header = {"format": FORMAT, "version": VERSION, "source": self.source,
                  "settings": asdict(self.settings), "names": list(self.names), "seed": self.seed,
                  "robot_fields": list(ROBOT_FIELDS), "bullet_states": list(BULLET_STATES),
                  "event_kinds": list(EVENT_KINDS), "results": self.results}
        with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=6) as archive:
            archive.writestr("header.json", json.dumps(header, indent=1))
            for name, (dtype, _tail) in _ARRAYS.items():
                array = np.asarray(getattr(self, name), dtype=dtype)
                buffer = io.BytesIO()
                np.save(buffer, _pack_floats(array) if name in _PACKED else array, allow_pickle=False)
                archive.writestr(f"{name}.npy", buffer.getvalue())
            if self.paint:
                archive.writestr("paint.json", json.dumps(
                    [[frame, robot, PAINT_KINDS.index(op.kind), list(op.color), op.stroke, list(op.values), op.text]
                     for frame, per_robot in sorted(self.paint.items())
                     for robot, ops in enumerate(per_robot) for op in ops], separators=(",", ":")))

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Recording:
        """Read a recording file; :class:`RecordingError` if truncated, corrupt or of an unknown version."""
        where = os.fspath(path)
        try:
            with zipfile.ZipFile(path) as archive:
                header = _read_header(archive, where)
                stored = {name: _read_array(archive, name, where) for name in _ARRAYS}
                painted = archive.read("paint.json") if "paint.json" in archive.namelist() else None
        except (zipfile.BadZipFile, zlib.error, EOFError) as exc:
            raise RecordingError(f"{where}: not a tankarena recording, or a truncated or corrupt one "
                                 f"({exc})") from None
        except OSError as exc:
            raise RecordingError(f"cannot read {where}: {exc.strerror or exc}") from None
        names = tuple(str(n) for n in header["names"])
        arrays = _checked_arrays(stored, len(names), where)
        known = {f.name for f in fields(BattleSettings)}
        try:
            settings = BattleSettings(**{k: v for k, v in header["settings"].items() if k in known})
        except (TypeError, ValueError, AttributeError) as exc:
            raise RecordingError(f"{where}: bad battle settings in the recording's header: {exc}") from None
        paint = _read_paint(painted, len(names), len(arrays["times"]), where) if painted is not None else {}
        return cls(settings, names, header.get("seed"), **arrays, results=header.get("results"),
                   source=str(header.get("source", "tankarena")), paint=paint)

    @classmethod
    def from_robocode_xml(cls, path: str | os.PathLike[str], rounds: int | Collection[int] | None = None,
                          max_turns: int | None = None) -> Recording:
        """Import a real Robocode 1.9.3.9 ``-recordXML`` trace (``rounds``, ``max_turns``: as its reader's).

        Each turn's scan arc is the radar's turn since the turn before; the colours are the first turn's.
        """
        from arena import robocode_xml

        where = os.fspath(path)
        packer = _Packer()
        info: robocode_xml.BattleSettings | None = None
        previous: robocode_xml.Turn | None = None
        try:
            colors = _robocode_colors(where)
            for item in robocode_xml.iter_robocode_turns(where, rounds=rounds, max_turns=max_turns):
                if isinstance(item, robocode_xml.BattleSettings):
                    info = item
                    continue
                same_round = previous is not None and previous.round == item.round
                packer.add(_snapshot_from_robocode(item, previous if same_round else None, colors))
                previous = item
            if info is None or previous is None:
                raise RecordingError(f"{where}: the Robocode recording holds no turns")
            settings = BattleSettings(width=info.width, height=info.height, num_rounds=info.num_rounds,
                                      gun_cooling_rate=info.gun_cooling_rate,
                                      inactivity_time=info.inactivity_time)
        except RecordingError:
            raise
        except ValueError as exc:
            raise RecordingError(str(exc)) from None
        except OSError as exc:
            raise RecordingError(f"cannot read {where}: {exc.strerror or exc}") from None
        return packer.recording(settings, None, _robocode_results(previous), "robocode-xml")


class Recorder:
    """A battle observer that records every turn: ``battle.add_observer(recorder := Recorder(battle))``."""

    def __init__(self, battle: Battle) -> None:
        self.settings = battle.settings
        self.seed = battle.seed
        self._packer = _Packer()

    def __call__(self, snapshot: TurnSnapshot) -> None:
        """Record one snapshot (the battle calls this after every turn)."""
        self._packer.add(snapshot)

    def recording(self, results: BattleResults | dict[str, Any] | None = None) -> Recording:
        """The recording so far, with the battle's results if given."""
        return self._packer.recording(self.settings, self.seed, results, "tankarena")

    def save(self, path: str | os.PathLike[str], results: BattleResults | None = None) -> None:
        """Write the recording so far to ``path``."""
        self.recording(results).save(path)


def open_recording(path: str | os.PathLike[str], rounds: Collection[int] | None = None) -> Recording:
    """A tankarena recording or a Robocode ``-recordXML`` trace (told apart by their content).

    ``rounds`` limits what is read from a Robocode trace (a tankarena recording is always read whole).
    """
    where = os.fspath(path)
    try:
        with open(path, "rb") as file:
            start = file.read(64)
    except OSError as exc:
        raise RecordingError(f"cannot read {where}: {exc.strerror or exc}") from None
    if start.startswith(b"PK"):
        return Recording.load(path)
    if start.lstrip().startswith(b"<"):
        return Recording.from_robocode_xml(path, rounds=rounds)
    raise RecordingError(f"{where}: neither a tankarena recording nor a Robocode -recordXML file")


class _Packer:
    """Turns a stream of snapshots into a recording's arrays, packing one round at a time."""

    def __init__(self) -> None:
        self.names: tuple[str, ...] | None = None
        self._chunks: list[dict[str, np.ndarray]] = []
        self._pending: list[TurnSnapshot] = []
        self._events: list[tuple[int, int, int, int]] = []
        self._last_alive: tuple[int, np.ndarray] = (-1, np.ones(0, bool))
        self._frames = 0
        self._paint: dict[int, tuple[tuple[PaintOp, ...], ...]] = {}

    def add(self, snapshot: TurnSnapshot) -> None:
        if self.names is None:
            self.names = tuple(r.name for r in snapshot.robots)
        if self._pending and self._pending[-1].round != snapshot.round:
            self._flush()
        if snapshot.paint and any(snapshot.paint):
            self._paint[self._frames] = snapshot.paint
        self._frames += 1
        self._pending.append(snapshot)

    def _flush(self) -> None:
        snaps, self._pending = self._pending, []
        if not snaps:
            return
        n = len(snaps[0].robots)
        robots = np.array([v for s in snaps for r in s.robots for v in _robot_values(r)],
                          dtype=np.float64).reshape(len(snaps), n, len(ROBOT_FIELDS))
        colors = np.array([v for s in snaps for r in s.robots for v in _color_values(_robot_colors(r))],
                          dtype=np.int16).reshape(len(snaps), n, len(COLOR_FIELDS), 3)
        flat = [b for s in snaps for b in s.bullets]
        bullets = np.array([(b.x, b.y, b.heading, b.power) for b in flat], dtype=np.float64).reshape(-1, 4)
        codes = np.array([(b.owner, _STATE_CODE[b.state], b.frame, -1 if b.victim is None else b.victim)
                          for b in flat], dtype=np.int32).reshape(-1, 4)
        times = np.array([s.time for s in snaps], dtype=np.int32)
        round_num = snaps[0].round
        alive = robots[:, :, ROBOT_FIELDS.index("alive")] != 0
        before = self._last_alive[1] if self._last_alive[0] == round_num else np.ones(alive.shape[1], bool)
        was_alive = np.vstack([before[None, :], alive[:-1]])
        dead = {robot for r, _, _, robot in self._events if r == round_num}
        for frame, robot in zip(*np.nonzero(was_alive & ~alive), strict=True):
            if robot not in dead:  # a robot dies once a round
                dead.add(robot)
                self._events.append((round_num, int(times[frame]), _DEATH, int(robot)))
        self._last_alive = (round_num, alive[-1])
        self._chunks.append({
            "rounds": np.full(len(snaps), snaps[0].round, dtype=np.int32),
            "times": times,
            "robots": robots, "colors": colors, "bullets": bullets, "bullet_codes": codes,
            "counts": np.array([len(s.bullets) for s in snaps], dtype=np.int64)})

    def recording(self, settings: BattleSettings, seed: int | None,
                  results: BattleResults | dict[str, Any] | None, source: str) -> Recording:
        self._flush()
        if self.names is None:
            raise RecordingError("nothing was recorded: the battle has not started")
        arrays = {name: np.concatenate([chunk[name] for chunk in self._chunks])
                  for name in ("rounds", "times", "colors", "bullet_codes", "robots", "bullets")}
        counts = np.concatenate([chunk["counts"] for chunk in self._chunks])
        offsets = np.zeros(len(counts) + 1, dtype=np.int64)
        np.cumsum(counts, out=offsets[1:])
        events = np.array(self._events, dtype=np.int32).reshape(-1, 4)
        as_dict = results if results is None or isinstance(results, dict) else results.to_dict()
        return Recording(settings, self.names, seed, bullet_offsets=offsets, events=events, results=as_dict,
                         source=source, paint=dict(self._paint), **arrays)


def _pack_floats(values: np.ndarray) -> np.ndarray:
    """float64 values -> byte planes of their XOR deltas along the first axis (lossless, deflates well)."""
    bits = np.ascontiguousarray(np.moveaxis(values, 0, -1)).view(np.uint64)
    deltas = bits.copy()
    deltas[..., 1:] ^= bits[..., :-1]
    return np.ascontiguousarray(deltas.reshape(-1).view(np.uint8).reshape(-1, 8).T)


def _unpack_floats(planes: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """The float64 array of this shape that :func:`_pack_floats` turned into ``planes``."""
    deltas = np.ascontiguousarray(planes.T).view(np.uint64).reshape(*shape[1:], shape[0])
    bits = np.bitwise_xor.accumulate(deltas, axis=-1) if shape[0] else deltas
    return np.ascontiguousarray(np.moveaxis(bits.view(np.float64), -1, 0))


def _read_paint(data: bytes, robot_count: int, frames: int, where: str) -> dict[int, tuple[tuple[PaintOp, ...], ...]]:
    """The ``paint.json`` member as frame -> each robot's paint operations."""
    try:
        rows = json.loads(data)
        per_frame: dict[int, list[list[PaintOp]]] = {}
        for frame, robot, kind, color, stroke, values, text in rows:
            if not (0 <= frame < frames and 0 <= robot < robot_count and 0 <= kind < len(PAINT_KINDS)):
                raise ValueError("a paint operation out of range")
            ops = per_frame.setdefault(int(frame), [[] for _ in range(robot_count)])
            ops[robot].append(PaintOp(PAINT_KINDS[kind], tuple(int(c) for c in color), float(stroke),
                                      tuple(float(v) for v in values), str(text)))
    except (json.JSONDecodeError, UnicodeDecodeError, ValueError, TypeError) as exc:
        raise RecordingError(f"{where}: corrupt paint.json in the recording ({exc})") from None
    return {frame: tuple(tuple(ops) for ops in robots) for frame, robots in per_frame.items()}


def _read_header(archive: zipfile.ZipFile, where: str) -> dict[str, Any]:
    """The parsed and checked ``header.json``."""
    try:
        header = json.loads(archive.read("header.json"))
    except KeyError:
        raise RecordingError(f"{where}: a zip file but not a tankarena recording (no header.json)") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise RecordingError(f"{where}: corrupt recording header ({exc})") from None
    if not isinstance(header, dict):
        raise RecordingError(f"{where}: corrupt recording header")
    if header.get("format") != FORMAT:
        raise RecordingError(f"{where}: not a tankarena recording (format {header.get('format')!r})")
    version = header.get("version")
    if version != VERSION:
        raise RecordingError(f"{where}: recording format version {version!r}, but this tankarena reads "
                             f"version {VERSION} (a newer file needs a newer tankarena)")
    for key in ("settings", "names"):
        if key not in header:
            raise RecordingError(f"{where}: the recording's header lacks {key!r}")
    if (tuple(header.get("robot_fields", ROBOT_FIELDS)) != ROBOT_FIELDS
            or tuple(header.get("bullet_states", BULLET_STATES)) != BULLET_STATES):
        raise RecordingError(f"{where}: the recording's field lists do not match format version {VERSION}")
    return header


def _read_array(archive: zipfile.ZipFile, name: str, where: str) -> np.ndarray:
    """One ``.npy`` member, as stored."""
    try:
        data = archive.read(f"{name}.npy")
    except KeyError:
        raise RecordingError(f"{where}: the recording lacks {name}.npy") from None
    try:
        return np.load(io.BytesIO(data), allow_pickle=False)
    except (ValueError, EOFError) as exc:
        raise RecordingError(f"{where}: corrupt {name}.npy in the recording ({exc})") from None


def _checked_arrays(stored: Mapping[str, np.ndarray], robot_count: int, where: str) -> dict[str, np.ndarray]:
    """The arrays with the packed ones unpacked, after checking dtypes and shapes against each other."""
    frames = len(stored["times"])
    offsets = stored["bullet_offsets"]
    bullet_count = int(offsets[-1]) if len(offsets) else -1
    arrays: dict[str, np.ndarray] = {}
    for name, (dtype, tail) in _ARRAYS.items():
        array = stored[name]
        if name in _PACKED:
            shape = ((frames if name == "robots" else bullet_count), *tail(robot_count))
            if array.dtype != np.uint8 or array.shape != (8, math.prod(shape)):
                raise RecordingError(f"{where}: {name}.npy does not hold {shape} values (a corrupt file)")
            array = _unpack_floats(array, shape)
        elif array.dtype != np.dtype(dtype) or array.shape[1:] != tail(robot_count):
            raise RecordingError(f"{where}: {name}.npy has dtype {array.dtype} and shape {array.shape}, "
                                 f"not {dtype} and (*, {', '.join(map(str, tail(robot_count)))}): corrupt")
        arrays[name] = array
    if not (len(arrays["rounds"]) == len(arrays["colors"]) == frames and len(offsets) == frames + 1
            and offsets[0] == 0 and len(arrays["bullet_codes"]) == bullet_count
            and bool(np.all(np.diff(offsets) >= 0))):
        raise RecordingError(f"{where}: the recording's arrays disagree in length (a corrupt file)")
    codes = arrays["bullet_codes"]
    if len(codes) and not (codes[:, 1].min() >= 0 and codes[:, 1].max() < len(BULLET_STATES)):
        raise RecordingError(f"{where}: unknown bullet states in the recording (a corrupt file)")
    return arrays


def _argb(text: str | None) -> tuple[int, int, int] | None:
    """Robocode's ``AARRGGBB`` hex colour as RGB (None if absent)."""
    if text is None or len(text) != 8:
        return None
    try:
        value = int(text, 16)
    except ValueError:
        return None
    return (value >> 16) & 255, (value >> 8) & 255, value & 255


def _robocode_colors(where: str) -> dict[int, _ColorRow]:
    """The robots' colours on a trace's first turn (index -> 5 colours); the reader does not keep them."""
    import xml.etree.ElementTree as ET

    colors: dict[int, _ColorRow] = {}
    try:
        for _, elem in ET.iterparse(where, events=("end",)):
            if elem.tag == "robot":
                colors[int(elem.get("id", len(colors)))] = tuple(
                    _argb(elem.get(f"{part}Color")) for part in ("body", "gun", "radar", "bullet", "scan"))
            elif elem.tag == "robots":
                break
    except (ET.ParseError, ValueError):
        return {}  # the reader says what is wrong with the file
    return colors


def _snapshot_from_robocode(turn: robocode_xml.Turn, previous: robocode_xml.Turn | None,
                            colors: Mapping[int, _ColorRow]) -> TurnSnapshot:
    """One Robocode turn as a snapshot; death explosions are left out (deaths come from the states)."""
    robots = []
    for robot in turn.robots:
        before = previous.robots[robot.index].radar_heading if previous is not None else robot.radar_heading
        sweep = (robot.radar_heading - before + math.pi) % (2 * math.pi) - math.pi
        robots.append(RobotSnapshot(robot.short_name, robot.x, robot.y, robot.body_heading, robot.gun_heading,
                                    robot.radar_heading, robot.velocity, robot.energy, robot.gun_heat,
                                    robot.state != "DEAD", before, sweep,
                                    *colors.get(robot.index, (None,) * len(COLOR_FIELDS))))
    bullets = tuple(BulletSnapshot(b.owner, b.x, b.y, b.heading or 0.0, b.power, b.state.lower(), b.frame,
                                   b.victim)
                    for b in turn.bullets if not b.is_explosion and b.state.lower() in _STATE_CODE)
    return TurnSnapshot(turn.round, turn.turn, tuple(robots), bullets)


def _robocode_results(last: robocode_xml.Turn) -> dict[str, Any]:
    """Result rows shaped as ``BattleResults.to_dict()``'s, from the scores on a trace's last turn.

    Robocode adds the last round's survival bonus and placings after its last recorded turn, so those may lag.
    """
    rows = sorted(((r.short_name, r.score) for r in last.robots if r.score is not None),
                  key=lambda row: -row[1].total_score)
    return {"robots": [
        {"rank": i + 1, "name": name, "total_score": s.total_score, "survival": s.total_survival_score,
         "last_survivor_bonus": s.total_last_survivor_bonus, "bullet_damage": s.total_bullet_damage_score,
         "bullet_kill_bonus": s.total_bullet_kill_bonus, "ram_damage": s.total_ramming_damage_score,
         "ram_kill_bonus": s.total_ramming_kill_bonus, "firsts": s.total_firsts, "seconds": s.total_seconds,
         "thirds": s.total_thirds}
        for i, (name, s) in enumerate(rows)]}
