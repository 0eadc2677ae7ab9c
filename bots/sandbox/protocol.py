"""The messages between the engine and a sandboxed bot's process.

Every message is a 4-byte little-endian length and a payload. The engine trusts its own messages to the child
(a pickle), never the child's: the child answers in fixed binary layouts that the engine unpacks with sizes
checked, so a bot that has taken over its process can send nothing but numbers and bounded text.
"""

from __future__ import annotations

import math
import os
import pickle
import struct

from arena import paint
from arena.controller import Commands
from bots.team import MAX_MESSAGE_SIZE

MAX_MESSAGE = 1 << 18
"""The largest message the engine reads from a child (bytes); a longer one is a protocol violation."""
MAX_TEXT = 16_000
"""The longest failure text kept from a child (characters)."""
MAX_LINE = 1_000
"""The longest console line kept from a child (characters)."""
MAX_LINES = 100
"""Console lines a child may send with one answer."""

LOADED, LOAD_FAILED, COMMANDS = b"L", b"E", b"C"
"""The tags of the child's answers: bot loaded, bot failed to load, commands (after a turn or a round's end)."""
THINK = b"T"
"""The tag of the engine's turn message; its other messages are pickles (which never start with this byte)."""
# the robot's status (12 floats, 5 integers), then the engine's command set as the turn left it: remaining move
# and turns, max velocity and turn rate (6 floats) and the four adjust flags and scan
_TURN = struct.Struct("<12d5q6d5B")

_HEADER = struct.Struct("<I")
_LOADED = struct.Struct("<B")
# remaining move and turns, max velocity, max turn rate; four adjust flags and scan; which extras follow
_COMMANDS = struct.Struct("<6d5BB")
_HAS_FIRE, _HAS_COLORS, _HAS_FAILURE, _HAS_LINES, _HAS_ERRORS, _HAS_PAINT, _HAS_MESSAGES = 1, 2, 4, 8, 16, 32, 64
# the bullet fired: power, assist flag and angle, the bullet's heading, x, y and id
_FIRE = struct.Struct("<dBd3dq")
# five colours (body, gun, radar, bullet, scan): flag, r, g, b
_COLORS = struct.Struct("<" + "4B" * 5)
_COLOR_PARTS = ("body", "gun", "radar", "bullet", "scan")
_COUNT = struct.Struct("<H")
_LENGTH = struct.Struct("<I")
_ERRORS = struct.Struct("<IH")  # handler exceptions since the last answer, how many of them follow in full
_ERROR_TIME = struct.Struct("<i")
MAX_ERRORS = 100
MAX_TEAM_BYTES = 128 * 1024
"""Team messages one answer carries at most, in bytes (pickled); a bot's process holds the rest for its next answer."""
_RECIPIENT = 200
"""Longest recipient name a team message may name."""
"""Handler exceptions a child may send in full with one answer."""
# one paint operation: its kind's code, colour (r, g, b, alpha), stroke width, how many numbers follow
_PAINT_OP = struct.Struct("<5BfH")
_PAINT_STRING = paint.KINDS.index("string")


_NO_ERRORS: tuple[int, list] = (0, [])


_CONTROLS = {code: "?" for code in (*range(0x00, 0x09), *range(0x0B, 0x20), *range(0x7F, 0xA0))}
"""Control characters (escape sequences among them) that a child's text must not carry to a terminal."""


class ProtocolError(Exception):
    """The child sent something that is not a well-formed answer."""


def frame(payload: bytes) -> bytes:
    """A message ready to write."""
    return _HEADER.pack(len(payload)) + payload


def read_exact(fd: int, size: int) -> bytes:
    """Read ``size`` bytes from a blocking fd; raises EOFError if it closes first."""
    chunks = []
    while size:
        chunk = os.read(fd, size)
        if not chunk:
            raise EOFError("the other side closed the channel")
        chunks.append(chunk)
        size -= len(chunk)
    return b"".join(chunks)


def read_message(fd: int, limit: int | None = None) -> bytes:
    """One message from a blocking fd."""
    (size,) = _HEADER.unpack(read_exact(fd, _HEADER.size))
    if limit is not None and size > limit:
        raise ProtocolError(f"a {size}-byte message, over the {limit}-byte limit")
    return read_exact(fd, size)


def pack_turn(status: tuple, commands: Commands, events: list, updates: list) -> bytes:
    """The engine's turn message: status and command set in binary, events and bullet updates pickled if any."""
    c = commands
    head = THINK + _TURN.pack(*status, c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining,
                              c.radar_turn_remaining, c.max_velocity, c.max_turn_rate, c.adjust_gun_for_body_turn,
                              c.adjust_radar_for_body_turn, c.adjust_radar_for_gun_turn,
                              c.adjust_radar_for_body_turn_set, c.scan)
    if events or updates:
        return head + pickle.dumps((events, updates), protocol=pickle.HIGHEST_PROTOCOL)
    return head


def unpack_turn(message: bytes, commands: Commands) -> tuple[tuple, list, list]:
    """(status fields, events, bullet updates) of a turn message, the command set copied into ``commands``."""
    values = _TURN.unpack_from(message, 1)
    c = commands
    (c.distance_remaining, c.body_turn_remaining, c.gun_turn_remaining, c.radar_turn_remaining, c.max_velocity,
     c.max_turn_rate) = values[17:23]
    c.adjust_gun_for_body_turn = values[23] != 0
    c.adjust_radar_for_body_turn = values[24] != 0
    c.adjust_radar_for_gun_turn = values[25] != 0
    c.adjust_radar_for_body_turn_set = values[26] != 0
    c.scan = values[27] != 0
    c.fire_power = c.fire_assist_angle = c.fire_bullet = None  # the engine took the shot, if any
    if len(message) > 1 + _TURN.size:
        events, updates = pickle.loads(message[1 + _TURN.size:])
        return values[:17], events, updates
    return values[:17], [], []


# --- the child's side ---------------------------------------------------------------------------------------
_SENTRY_BIT = 0x80


def pack_loaded(kind_index: int, name: str, layers: list[str], sentry: bool = False) -> bytes:
    """The answer to a successful load: the robot's kind (its top bit: a sentry robot), its class name and the
    confinement layers in force."""
    return (LOADED + _LOADED.pack(kind_index | (_SENTRY_BIT if sentry else 0)) + _text(name, 200)
            + _text(",".join(layers), 500))


def pack_load_failed(message: str) -> bytes:
    """The answer to a failed load: the loader's one-line message."""
    return LOAD_FAILED + _text(message, MAX_TEXT)


def pack_commands(commands: Commands, failure: str | None, lines: list[str], colors: tuple | None,
                  errors: tuple[int, list[tuple[int, str, str]]] = (0, []), ops: tuple = (),
                  messages: list[tuple[str | None, bytes]] = ()) -> bytes:  # type: ignore[assignment]
    """The answer to a turn: the command set, then what is new, if anything: colours, failure text, console lines,
    handler exceptions, paint operations (``arena.paint.PaintOp``, sent only while painting is on), team messages
    as (recipient or None, pickled message): bytes the engine relays to teammates and never unpickles.

    ``colors`` is the robot's (body, gun, radar, bullet, scan) when they changed since the last answer; ``errors``
    the count of handler exceptions since then and the first of them as (turn, event class, exception text).
    """
    power = commands.fire_power
    extras = (_HAS_COLORS if colors is not None else 0) | (_HAS_FAILURE if failure else 0) | (
        _HAS_LINES if lines else 0) | (_HAS_ERRORS if errors[0] else 0) | (_HAS_PAINT if ops else 0) | (
        _HAS_MESSAGES if messages else 0)
    if power is None:
        body = _COMMANDS.pack(
            commands.distance_remaining, commands.body_turn_remaining, commands.gun_turn_remaining,
            commands.radar_turn_remaining, commands.max_velocity, commands.max_turn_rate,
            commands.adjust_gun_for_body_turn, commands.adjust_radar_for_body_turn,
            commands.adjust_radar_for_gun_turn, commands.adjust_radar_for_body_turn_set, commands.scan, extras)
        parts = [COMMANDS, body]
    else:
        bullet = commands.fire_bullet
        assist = commands.fire_assist_angle
        body = _COMMANDS.pack(
            commands.distance_remaining, commands.body_turn_remaining, commands.gun_turn_remaining,
            commands.radar_turn_remaining, commands.max_velocity, commands.max_turn_rate,
            commands.adjust_gun_for_body_turn, commands.adjust_radar_for_body_turn,
            commands.adjust_radar_for_gun_turn, commands.adjust_radar_for_body_turn_set, commands.scan,
            extras | _HAS_FIRE)
        parts = [COMMANDS, body, _FIRE.pack(power, assist is not None, 0.0 if assist is None else assist,
                                            bullet.heading_radians, bullet.x, bullet.y, bullet.bullet_id)]
    if colors is not None:
        fields: list[int] = []
        for color in colors:
            fields += [0, 0, 0, 0] if color is None else [1] + [min(max(int(c), 0), 255) for c in color[:3]]
        parts.append(_COLORS.pack(*fields))
    if failure:
        parts.append(_text(failure, MAX_TEXT))
    if lines:
        lines = lines[:MAX_LINES]
        parts.append(_COUNT.pack(len(lines)))
        parts.extend(_text(line, MAX_LINE) for line in lines)
    if errors[0]:
        count, kept = errors[0], errors[1][:MAX_ERRORS]
        parts.append(_ERRORS.pack(min(count, 2**32 - 1), len(kept)))
        for turn, event, exception in kept:
            parts += [_ERROR_TIME.pack(turn), _text(event, 100), _text(exception, MAX_LINE)]
    if ops:
        ops = ops[:paint.MAX_OPS]
        parts.append(_COUNT.pack(len(ops)))
        for op in ops:
            values = op.values[:2 * paint.MAX_POINTS]
            parts += [_PAINT_OP.pack(paint.KINDS.index(op.kind), *op.color, op.stroke, len(values)),
                      struct.pack(f"<{len(values)}d", *values)]
            if op.kind == "string":
                parts.append(_text(op.text, paint.MAX_TEXT))
    if messages:
        parts.append(_COUNT.pack(len(messages)))
        for recipient, data in messages:
            parts += [_LOADED.pack(recipient is not None), _text(recipient or "", _RECIPIENT), _LENGTH.pack(len(data)),
                      data]
    return b"".join(parts)


def _text(text: str, limit: int) -> bytes:
    data = text[:limit].encode("utf-8", "replace")
    return _LENGTH.pack(len(data)) + data


# --- the engine's side --------------------------------------------------------------------------------------
class Reader:
    """Unpacks one answer from the child, every size checked."""

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.pos = 0

    def take(self, size: int) -> bytes:
        end = self.pos + size
        if size < 0 or end > len(self.data):
            raise ProtocolError("a truncated answer")
        chunk = self.data[self.pos:end]
        self.pos = end
        return chunk

    def text(self, limit: int) -> str:
        (size,) = _LENGTH.unpack(self.take(_LENGTH.size))
        if size > 4 * limit:
            raise ProtocolError(f"a {size}-byte text, over its limit")
        return self.take(size).decode("utf-8", "replace")[:limit].translate(_CONTROLS)

    def done(self) -> None:
        if self.pos != len(self.data):
            raise ProtocolError("trailing bytes after an answer")


def unpack_loaded(reader: Reader) -> tuple[int, str, list[str], bool]:
    """(kind index, class name, layers, sentry) from a LOADED answer (tag already read)."""
    (kind,) = _LOADED.unpack(reader.take(_LOADED.size))
    name = reader.text(200)
    layers = [layer for layer in reader.text(500).split(",") if layer]
    reader.done()
    return kind & ~_SENTRY_BIT, name, layers, bool(kind & _SENTRY_BIT)


class FiredBullet:
    """What the engine needs of a bullet the child fired: its id and where it starts."""

    __slots__ = ("heading", "x", "y", "bullet_id")

    def __init__(self, heading: float, x: float, y: float, bullet_id: int) -> None:
        self.heading, self.x, self.y, self.bullet_id = heading, x, y, bullet_id


def unpack_commands(data: bytes, commands: Commands
                    ) -> tuple[FiredBullet | None, str | None, list[str], tuple, tuple[paint.PaintOp, ...],
                               list[tuple[str | None, bytes]]]:
    """Copy a COMMANDS answer into ``commands``; returns (bullet fired, failure, console lines, handler errors,
    paint operations, team messages).

    The handler errors are (count, [(turn, event class, exception text), ...]), as ``pack_commands`` takes them.
    """
    if len(data) < 1 + _COMMANDS.size:
        raise ProtocolError("a truncated answer")
    (commands.distance_remaining, commands.body_turn_remaining, commands.gun_turn_remaining,
     commands.radar_turn_remaining, commands.max_velocity, commands.max_turn_rate, gun_body, radar_body,
     radar_gun, radar_body_set, scan, extras) = _COMMANDS.unpack_from(data, 1)
    commands.adjust_gun_for_body_turn = gun_body != 0
    commands.adjust_radar_for_body_turn = radar_body != 0
    commands.adjust_radar_for_gun_turn = radar_gun != 0
    commands.adjust_radar_for_body_turn_set = radar_body_set != 0
    commands.scan = scan != 0
    if extras == 0 and len(data) == 1 + _COMMANDS.size:  # the usual turn: nothing fired, nothing new
        commands.fire_power = None
        commands.fire_assist_angle = None
        return None, None, [], _NO_ERRORS, (), []
    reader = Reader(data)
    reader.pos = 1 + _COMMANDS.size
    fired = None
    commands.fire_power = None
    commands.fire_assist_angle = None
    if extras & _HAS_FIRE:
        power, has_assist, assist, heading, x, y, bullet_id = _FIRE.unpack(reader.take(_FIRE.size))
        if math.isfinite(power):
            commands.fire_power = power
            commands.fire_assist_angle = assist if has_assist and math.isfinite(assist) else None
            fired = FiredBullet(heading, x, y, bullet_id)
    if extras & _HAS_COLORS:
        values = _COLORS.unpack(reader.take(_COLORS.size))
        colors = commands.colors
        for i, part in enumerate(_COLOR_PARTS):
            flag, r, g, b = values[4 * i:4 * i + 4]
            setattr(colors, part, (r, g, b) if flag else None)
    failure = reader.text(MAX_TEXT) if extras & _HAS_FAILURE else None
    lines = []
    if extras & _HAS_LINES:
        (count,) = _COUNT.unpack(reader.take(_COUNT.size))
        if count > MAX_LINES:
            raise ProtocolError(f"{count} console lines in one answer, over the limit of {MAX_LINES}")
        lines = [reader.text(MAX_LINE) for _ in range(count)]
    errors = _NO_ERRORS
    if extras & _HAS_ERRORS:
        total, kept = _ERRORS.unpack(reader.take(_ERRORS.size))
        if kept > MAX_ERRORS or kept > total:
            raise ProtocolError(f"{kept} handler exceptions in one answer, over the limit of {MAX_ERRORS}")
        errors = (total, [(_ERROR_TIME.unpack(reader.take(_ERROR_TIME.size))[0], reader.text(100),
                           reader.text(MAX_LINE)) for _ in range(kept)])
    ops = _unpack_paint(reader) if extras & _HAS_PAINT else ()
    messages = _unpack_messages(reader) if extras & _HAS_MESSAGES else []
    reader.done()
    return fired, failure or None, lines, errors, ops, messages


def _unpack_messages(reader: Reader) -> list[tuple[str | None, bytes]]:
    (count,) = _COUNT.unpack(reader.take(_COUNT.size))
    messages: list[tuple[str | None, bytes]] = []
    total = 0
    for _ in range(count):
        (named,) = _LOADED.unpack(reader.take(_LOADED.size))
        recipient = reader.text(_RECIPIENT)
        (size,) = _LENGTH.unpack(reader.take(_LENGTH.size))
        total += size
        if size > MAX_MESSAGE_SIZE or total > MAX_TEAM_BYTES:
            raise ProtocolError(f"team messages of {total:,} bytes in one answer, over the limit")
        messages.append((recipient if named else None, reader.take(size)))
    return messages


def _unpack_paint(reader: Reader) -> tuple[paint.PaintOp, ...]:
    """The paint operations of an answer, every count, kind and number checked."""
    (count,) = _COUNT.unpack(reader.take(_COUNT.size))
    if count > paint.MAX_OPS:
        raise ProtocolError(f"{count} paint operations in one answer, over the limit of {paint.MAX_OPS}")
    ops = []
    for _ in range(count):
        kind, r, g, b, alpha, stroke, size = _PAINT_OP.unpack(reader.take(_PAINT_OP.size))
        if kind >= len(paint.KINDS) or size > 2 * paint.MAX_POINTS:
            raise ProtocolError("a malformed paint operation")
        values = struct.unpack(f"<{size}d", reader.take(8 * size))
        text = reader.text(paint.MAX_TEXT) if kind == _PAINT_STRING else ""
        if math.isfinite(stroke) and all(math.isfinite(v) for v in values):
            ops.append(paint.PaintOp(paint.KINDS[kind], (r, g, b, alpha), max(0.0, stroke), values, text))
    return tuple(ops)
