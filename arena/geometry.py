"""The arena's geometry: a pymunk space holding the walls, the tank boxes and (later) obstacles.

pymunk holds the shapes and answers the ray and segment queries (bullets, lasers). It never integrates anything:
Robocode's rule-based position fixes decide where robots end up, and the engine moves the kinematic tank bodies
to those positions. Cheap axis-aligned tests that Robocode defines exactly (box overlap, the radar's pie sector)
are plain arithmetic here, so they match the real engine to the last bit.
"""

from __future__ import annotations

import math
from math import hypot  # Python's own algorithm, not C's (they can differ in the last bit)

import pymunk

from arena import rules

_HALF_DIAGONAL = rules.ROBOT_HALF_SIZE * math.sqrt(2.0)
_SIZE = rules.ROBOT_SIZE
_HALF = rules.ROBOT_HALF_SIZE
_TWO_PI = 2 * math.pi
_EXACT_BAND = 1e-6
"""Pixels either side of a tank box's edges within which pymunk alone decides whether a bullet's flight touches it:
farther from them the box arithmetic gives pymunk's answer (both err by some 1e-11 px), at a fraction of its cost."""

TANK_CATEGORY = 0b001
"""pymunk collision category of tank boxes."""
WALL_CATEGORY = 0b010
"""pymunk collision category of the battlefield's walls."""
OBSTACLE_CATEGORY = 0b100
"""pymunk collision category of obstacles."""


class ArenaSpace:
    """The pymunk space of one battle: four wall segments, one kinematic box per tank, optional obstacles."""

    def __init__(self, width: float, height: float) -> None:
        self.width = width
        self.height = height
        self.space = pymunk.Space()
        corners = [(0.0, 0.0), (width, 0.0), (width, height), (0.0, height)]
        self.walls = [pymunk.Segment(self.space.static_body, corners[i], corners[(i + 1) % 4], 0.0)
                      for i in range(4)]
        for wall in self.walls:
            wall.filter = pymunk.ShapeFilter(categories=WALL_CATEGORY)
        self.space.add(*self.walls)
        self.tank_bodies: list[pymunk.Body] = []
        self.tank_shapes: list[pymunk.Poly] = []
        self.obstacles: list[pymunk.Shape] = []
        self._pending: dict[int, tuple[float, float]] = {}
        """Tank positions not yet pushed to pymunk: moving a body is deferred until a query needs it."""

    def add_tank(self, x: float, y: float) -> int:
        """Add a tank box centred on (x, y); returns its index."""
        body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        body.position = (x, y)
        shape = pymunk.Poly.create_box(body, (rules.ROBOT_SIZE, rules.ROBOT_SIZE))
        shape.filter = pymunk.ShapeFilter(categories=TANK_CATEGORY)
        self.space.add(body, shape)
        self.tank_bodies.append(body)
        self.tank_shapes.append(shape)
        return len(self.tank_bodies) - 1

    def add_obstacle(self, vertices: list[tuple[float, float]]) -> pymunk.Shape:
        """Add a static convex polygon (or a segment, for two vertices) that bullets, scans and lasers respect."""
        body = self.space.static_body
        shape: pymunk.Shape
        shape = pymunk.Segment(body, vertices[0], vertices[1], 0.0) if len(vertices) == 2 else pymunk.Poly(
            body, vertices)
        shape.filter = pymunk.ShapeFilter(categories=OBSTACLE_CATEGORY)
        self.space.add(shape)
        self.obstacles.append(shape)
        return shape

    def move_tank(self, index: int, x: float, y: float) -> None:
        """Put tank ``index``'s box at (x, y) (pushed to pymunk when a query next needs it)."""
        self._pending[index] = (x, y)

    def sync(self, index: int | None = None) -> None:
        """Push pending tank positions (one tank, or all) into the pymunk space."""
        pending = self._pending
        if not pending:
            return
        for i in ([index] if index is not None else list(pending)):
            position = pending.pop(i, None)
            if position is not None:
                body = self.tank_bodies[i]
                body.position = position
                self.space.reindex_shapes_for_body(body)

    def segment_hits_tank(self, index: int, x0: float, y0: float, x1: float, y1: float, cx: float,
                          cy: float) -> bool:
        """True if the segment (x0, y0)-(x1, y1) touches tank ``index``'s box (centred on (cx, cy), where the tank
        was last moved), including a segment inside it. pymunk's test, asked only near the box's edges."""
        half, band = _HALF, _EXACT_BAND
        if segment_intersects_box(x0, y0, x1, y1, cx - half + band, cy - half + band, cx + half - band,
                                  cy + half - band):
            return True
        if not segment_intersects_box(x0, y0, x1, y1, cx - half - band, cy - half - band, cx + half + band,
                                      cy + half + band):
            return False
        self.sync(index)
        shape = self.tank_shapes[index]
        if shape.segment_query((x0, y0), (x1, y1), 0.0) is not None:
            return True
        return shape.point_query((x0, y0)).distance <= 0.0

    def box_hits_obstacle(self, x: float, y: float) -> pymunk.Shape | None:
        """The first obstacle a robot box centred on (x, y) overlaps, if any (pymunk broad phase, exact test)."""
        if not self.obstacles:
            return None
        half = rules.ROBOT_HALF_SIZE
        box = pymunk.BB(x - half, y - half, x + half, y + half)
        for shape in self.space.bb_query(box, pymunk.ShapeFilter(mask=OBSTACLE_CATEGORY)):
            vertices = ([shape.a, shape.b] if isinstance(shape, pymunk.Segment)
                        else shape.get_vertices())  # type: ignore[attr-defined]
            if box_overlaps_polygon(box.left, box.bottom, box.right, box.top, vertices):
                return shape
        return None

    def segment_hits_obstacle(self, x0: float, y0: float, x1: float, y1: float) -> float | None:
        """Fraction (0..1) along the segment where it first meets an obstacle, or None."""
        if not self.obstacles:
            return None
        info = self.space.segment_query_first((x0, y0), (x1, y1), 0.0,
                                              pymunk.ShapeFilter(mask=OBSTACLE_CATEGORY))
        return None if info is None else info.alpha

    def ray_cast(self, x: float, y: float, heading: float, max_range: float, mask: int,
                 ignore_tank: int | None = None) -> float:
        """Distance along ``heading`` to the first shape of the categories in ``mask`` (``max_range`` if none)."""
        self.sync()
        end = (x + max_range * math.sin(heading), y + max_range * math.cos(heading))
        shape_filter = pymunk.ShapeFilter(mask=mask)
        best = max_range
        for info in self.space.segment_query((x, y), end, 0.0, shape_filter):
            if ignore_tank is not None and info.shape is self.tank_shapes[ignore_tank]:
                continue
            best = min(best, info.alpha * max_range)
        return best


def boxes_overlap(x0: float, y0: float, x1: float, y1: float) -> bool:
    """True if two robot boxes centred on (x0, y0) and (x1, y1) overlap strictly (touching is not a collision)."""
    return abs(x0 - x1) < _SIZE and abs(y0 - y1) < _SIZE


def box_overlaps_polygon(left: float, bottom: float, right: float, top: float,
                         vertices: list) -> bool:
    """Separating-axis test of an axis-aligned box against a convex polygon or a segment (strict overlap)."""
    xs = [v[0] for v in vertices]
    ys = [v[1] for v in vertices]
    if max(xs) <= left or min(xs) >= right or max(ys) <= bottom or min(ys) >= top:
        return False
    corners = ((left, bottom), (right, bottom), (right, top), (left, top))
    count = len(vertices)
    for i in range(count if count > 2 else 1):
        ax, ay = vertices[i]
        bx, by = vertices[(i + 1) % count]
        nx, ny = by - ay, ax - bx
        box_proj = [nx * cx + ny * cy for cx, cy in corners]
        poly_proj = [nx * vx + ny * vy for vx, vy in vertices]
        if max(box_proj) <= min(poly_proj) or max(poly_proj) <= min(box_proj):
            return False
    return True


def segment_box_bounds_overlap(x0: float, y0: float, x1: float, y1: float, cx: float, cy: float) -> bool:
    """Broad phase: True if the segment's bounding box touches the robot box centred on (cx, cy)."""
    half = _HALF
    return (min(x0, x1) <= cx + half and max(x0, x1) >= cx - half
            and min(y0, y1) <= cy + half and max(y0, y1) >= cy - half)


def segment_intersects_box(x0: float, y0: float, x1: float, y1: float,
                           left: float, bottom: float, right: float, top: float) -> bool:
    """True if the segment touches the closed box (Liang-Barsky clipping; a segment inside counts)."""
    t0, t1 = 0.0, 1.0
    dx, dy = x1 - x0, y1 - y0
    for edge in range(4):  # left, right, bottom, top: p is the direction across the edge, q the distance to it
        if edge == 0:
            p, q = -dx, x0 - left
        elif edge == 1:
            p, q = dx, right - x0
        elif edge == 2:
            p, q = -dy, y0 - bottom
        else:
            p, q = dy, top - y0
        if p == 0.0:
            if q < 0.0:
                return False
        else:
            t = q / p
            if p < 0.0:
                if t > t1:
                    return False
                if t > t0:
                    t0 = t
            else:
                if t < t0:
                    return False
                if t < t1:
                    t1 = t
    return True


def segments_intersect(ax0: float, ay0: float, ax1: float, ay1: float,
                       bx0: float, by0: float, bx1: float, by1: float) -> bool:
    """True if two segments cross, with Robocode's parametric test (``BulletPeer.intersect``)."""
    dx13, dx21, dx43 = ax0 - bx0, ax1 - ax0, bx1 - bx0
    dy13, dy21, dy43 = ay0 - by0, ay1 - ay0, by1 - by0
    dn = dy43 * dx21 - dx43 * dy21
    if dn == 0.0:
        return False
    ua = (dx43 * dy13 - dy43 * dx13) / dn
    ub = (dx21 * dy13 - dy21 * dx13) / dn
    return 0.0 <= ua <= 1.0 and 0.0 <= ub <= 1.0


def _angle_in_sweep(angle: float, start: float, sweep: float) -> bool:
    """True if heading ``angle`` lies in the sweep from ``start`` by the signed ``sweep``."""
    if sweep >= 0.0:
        return rules.normal_absolute_angle_float(angle - start) <= sweep
    return rules.normal_absolute_angle_float(start - angle) <= -sweep


def sector_intersects_box(cx: float, cy: float, radius: float, start: float, sweep: float,
                          tx: float, ty: float) -> bool:
    """True if the radar's pie sector meets the robot box centred on (tx, ty).

    The sector is centred on (cx, cy) with the given radius, from heading ``start`` turning by ``sweep``
    (|sweep| <= pi). The segment from the centre to the start of the arc counts too, so a radar that did not
    move still sees what lies on its line, as in Robocode. Cheap angular tests decide most cases; the exact
    edge tests run only for a box near the sector's boundary.
    """
    half = _HALF
    dx, dy = tx - cx, ty - cy
    distance = hypot(dx, dy)
    if distance - _HALF_DIAGONAL > radius:
        return False
    if abs(dx) <= half and abs(dy) <= half:
        return True  # the box covers the centre of the sector
    bearing = math.atan2(dx, dy)
    if distance > _HALF_DIAGONAL:  # farther than the box's corners: it spans less than 180 degrees
        spread = math.asin(_HALF_DIAGONAL / distance)
        lo = (sweep if sweep < 0.0 else 0.0) - spread
        hi = (sweep if sweep > 0.0 else 0.0) + spread
        offset = rules.normal_relative_angle_float(bearing - start)
        if not (lo <= offset <= hi or lo <= offset + _TWO_PI <= hi or lo <= offset - _TWO_PI <= hi):
            return False  # the box lies wholly outside the swept angle
    if sweep != 0.0 and distance <= radius and _angle_in_sweep(bearing, start, sweep):
        return True  # the box's centre is inside the sector
    left, bottom, right, top = tx - half, ty - half, tx + half, ty + half
    start_x, start_y = cx + radius * math.sin(start), cy + radius * math.cos(start)
    if segment_intersects_box(cx, cy, start_x, start_y, left, bottom, right, top):
        return True
    if sweep == 0.0:
        return False
    end_x, end_y = cx + radius * math.sin(start + sweep), cy + radius * math.cos(start + sweep)
    if segment_intersects_box(cx, cy, end_x, end_y, left, bottom, right, top):
        return True
    for corner in range(4):  # left-bottom, left-top, right-bottom, right-top
        px = left if corner < 2 else right
        py = bottom if corner % 2 == 0 else top
        ddx, ddy = px - cx, py - cy
        if hypot(ddx, ddy) <= radius and _angle_in_sweep(math.atan2(ddx, ddy), start, sweep):
            return True
    return _arc_crosses_box(cx, cy, radius, start, sweep, left, bottom, right, top)


def _arc_crosses_box(cx: float, cy: float, radius: float, start: float, sweep: float,
                     left: float, bottom: float, right: float, top: float) -> bool:
    """True if the sector's arc crosses one of the box's edges."""
    for x0, y0, x1, y1 in ((left, bottom, right, bottom), (right, bottom, right, top),
                           (right, top, left, top), (left, top, left, bottom)):
        dx, dy = x1 - x0, y1 - y0
        fx, fy = x0 - cx, y0 - cy
        a = dx * dx + dy * dy
        b = 2 * (fx * dx + fy * dy)
        c = fx * fx + fy * fy - radius * radius
        disc = b * b - 4 * a * c
        if disc < 0:
            continue
        root = math.sqrt(disc)
        for t in ((-b - root) / (2 * a), (-b + root) / (2 * a)):
            if 0.0 <= t <= 1.0:
                px, py = x0 + t * dx - cx, y0 + t * dy - cy
                if _angle_in_sweep(math.atan2(px, py), start, sweep):
                    return True
    return False
