"""Robots' own drawings (Robocode's ``onPaint(Graphics2D)`` and ``getGraphics()``), as plain data.

A robot draws on a :class:`Graphics` in battlefield coordinates (pixels, y up, as Robocode's robot graphics). Each
call is kept as a :class:`PaintOp`: a small tuple the engine hands on with the turn's snapshot, a recording stores
and the renderer draws. Nothing here imports a drawing library: drawing is :mod:`arena.render`'s job.

Painting is off unless the battle turns it on (``Battle.set_painting``, ``tankarena battle --paint``), as in
Robocode, where each robot's painting is switched on in the battle view. While it is off a ``Graphics`` drops its
calls and ``on_paint`` is never called.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

RGBA = tuple[int, int, int, int]

KINDS = ("line", "draw_rect", "fill_rect", "draw_oval", "fill_oval", "draw_arc", "fill_arc", "draw_polygon",
         "fill_polygon", "string")
"""The kinds of paint operations, in the order their codes (recordings, the sandbox protocol) number them."""
MAX_OPS = 2000
"""Operations a robot may paint in one turn; later ones that turn are dropped."""
MAX_POINTS = 512
"""Vertices one polygon may have (more are dropped)."""
MAX_TEXT = 200
"""Characters one string may have (more are cut)."""
DEFAULT_COLOR: RGBA = (255, 255, 255, 255)
"""The colour a robot's graphics start with each turn until it sets one."""
DEFAULT_FONT_SIZE = 12.0
"""Robocode's default font: Dialog, 12 points (battlefield pixels)."""


class PaintOp(NamedTuple):
    """One drawing call: its kind (one of :data:`KINDS`), colour with alpha, stroke width, numbers and text.

    ``values`` by kind: ``line`` x1, y1, x2, y2; ``*_rect`` and ``*_oval`` x, y, width, height (the lower left
    corner and size, y up); ``*_arc`` the same and start and extent in degrees (Java's: 0 at 3 o'clock, positive
    counter-clockwise in Java's coordinates, which with y up turns clockwise on the screen, as in Robocode);
    ``*_polygon`` x0, y0, x1, y1, ...; ``string`` x, y (the baseline's left end) and the font size.
    """

    kind: str
    color: RGBA
    stroke: float
    values: tuple[float, ...]
    text: str = ""


def _rgba(color: Sequence[int]) -> RGBA:
    """An RGB or RGBA sequence as four bytes (alpha 255 when not given)."""
    if len(color) not in (3, 4):
        raise ValueError(f"a colour is (r, g, b) or (r, g, b, alpha), each 0-255, not {color!r}")
    values = [min(max(int(c), 0), 255) for c in color]
    return (values[0], values[1], values[2], values[3] if len(values) == 4 else 255)


def _finite(*values: float) -> tuple[float, ...] | None:
    """The values as floats, or None if any is NaN or infinite (Java2D draws nothing for those)."""
    out = tuple(float(v) for v in values)
    return out if all(math.isfinite(v) for v in out) else None


class Graphics:
    """A Graphics2D-like canvas in battlefield coordinates (y up): what ``on_paint(g)`` and ``get_graphics()`` give.

    The names are Java's in snake case: ``set_color``, ``set_stroke``, ``draw_line``, ``draw_rect``/``fill_rect``,
    ``draw_oval``/``fill_oval``, ``draw_arc``/``fill_arc``, ``draw_polygon``/``fill_polygon``, ``draw_string``;
    ``draw_circle``/``fill_circle`` are shorthands by centre and radius. Colours are (r, g, b) or (r, g, b, alpha).
    """

    __slots__ = ("enabled", "ops", "color", "stroke", "font_size")

    def __init__(self, enabled: bool = False) -> None:
        self.enabled = enabled
        """Whether calls are kept: painting is on for this robot."""
        self.ops: list[PaintOp] = []
        self.color: RGBA = DEFAULT_COLOR
        self.stroke = 1.0
        self.font_size = DEFAULT_FONT_SIZE

    def take(self) -> tuple[PaintOp, ...]:
        """The operations painted since the last call (the engine takes them once per turn)."""
        ops = tuple(self.ops)
        self.ops.clear()
        return ops

    # --- state --------------------------------------------------------------------------------------------------
    def set_color(self, color: Sequence[int]) -> None:
        """The colour of what is drawn next: (r, g, b) or (r, g, b, alpha), 0-255."""
        self.color = _rgba(color)

    def set_paint(self, color: Sequence[int]) -> None:
        """Java's ``setPaint`` with a colour: the same as :meth:`set_color`."""
        self.set_color(color)

    def get_color(self) -> RGBA:
        """The current colour."""
        return self.color

    def set_stroke(self, width: float) -> None:
        """The width of lines and outlines, in battlefield pixels (Java's ``new BasicStroke(width)``)."""
        width = float(width)
        self.stroke = width if math.isfinite(width) and width >= 0 else 1.0

    def set_font_size(self, size: float) -> None:
        """The size of strings drawn next, in battlefield pixels."""
        size = float(size)
        self.font_size = size if math.isfinite(size) and size > 0 else DEFAULT_FONT_SIZE

    # --- shapes -------------------------------------------------------------------------------------------------
    def _add(self, kind: str, values: tuple[float, ...] | None, text: str = "") -> None:
        if values is not None and len(self.ops) < MAX_OPS:
            self.ops.append(PaintOp(kind, self.color, self.stroke, values, text))

    def draw_line(self, x1: float, y1: float, x2: float, y2: float) -> None:
        """A line from (x1, y1) to (x2, y2)."""
        if self.enabled:
            self._add("line", _finite(x1, y1, x2, y2))

    def draw_rect(self, x: float, y: float, width: float, height: float) -> None:
        """A rectangle's outline from its corner (x, y) (the lower left one, y up)."""
        if self.enabled:
            self._add("draw_rect", _finite(x, y, width, height))

    def fill_rect(self, x: float, y: float, width: float, height: float) -> None:
        """A filled rectangle."""
        if self.enabled:
            self._add("fill_rect", _finite(x, y, width, height))

    def draw_oval(self, x: float, y: float, width: float, height: float) -> None:
        """An ellipse's outline inside the rectangle (x, y, width, height)."""
        if self.enabled:
            self._add("draw_oval", _finite(x, y, width, height))

    def fill_oval(self, x: float, y: float, width: float, height: float) -> None:
        """A filled ellipse."""
        if self.enabled:
            self._add("fill_oval", _finite(x, y, width, height))

    def draw_circle(self, x: float, y: float, radius: float) -> None:
        """A circle's outline around (x, y)."""
        self.draw_oval(x - radius, y - radius, 2 * radius, 2 * radius)

    def fill_circle(self, x: float, y: float, radius: float) -> None:
        """A filled circle around (x, y)."""
        self.fill_oval(x - radius, y - radius, 2 * radius, 2 * radius)

    def draw_arc(self, x: float, y: float, width: float, height: float, start: float, extent: float) -> None:
        """Part of an ellipse's outline, from ``start`` over ``extent`` degrees (Java's ``drawArc``)."""
        if self.enabled:
            self._add("draw_arc", _finite(x, y, width, height, start, extent))

    def fill_arc(self, x: float, y: float, width: float, height: float, start: float, extent: float) -> None:
        """A filled pie slice (Java's ``fillArc``)."""
        if self.enabled:
            self._add("fill_arc", _finite(x, y, width, height, start, extent))

    def draw_polygon(self, xs: Sequence[float], ys: Sequence[float], count: int | None = None) -> None:
        """A closed outline through the points (Java's ``drawPolygon(xPoints, yPoints, nPoints)``)."""
        if self.enabled:
            self._add("draw_polygon", _points(xs, ys, count))

    def fill_polygon(self, xs: Sequence[float], ys: Sequence[float], count: int | None = None) -> None:
        """A filled polygon."""
        if self.enabled:
            self._add("fill_polygon", _points(xs, ys, count))

    def draw_string(self, text: object, x: float, y: float) -> None:
        """Text with its baseline starting at (x, y), upright, in the current colour and font size."""
        if self.enabled:
            self._add("string", _finite(x, y, self.font_size), str(text)[:MAX_TEXT])


def _points(xs: Sequence[float], ys: Sequence[float], count: int | None) -> tuple[float, ...] | None:
    n = min(len(xs), len(ys), MAX_POINTS if count is None else max(0, min(int(count), MAX_POINTS)))
    if n < 2:
        return None
    return _finite(*(v for i in range(n) for v in (xs[i], ys[i])))


def ellipse_points(x: float, y: float, width: float, height: float, start: float = 0.0, extent: float = 360.0,
                   steps_per_turn: int = 64) -> list[tuple[float, float]]:
    """Points along an ellipse's arc, as Java2D places them: angle t at (cx + rx cos t, cy - ry sin t)."""
    cx, cy, rx, ry = x + width / 2, y + height / 2, width / 2, height / 2
    extent = max(-360.0, min(360.0, extent))
    steps = max(2, math.ceil(abs(extent) / 360.0 * steps_per_turn))
    return [(cx + rx * math.cos(math.radians(start + extent * i / steps)),
             cy - ry * math.sin(math.radians(start + extent * i / steps))) for i in range(steps + 1)]
