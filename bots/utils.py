"""Robocode's ``robocode.util.Utils``, and Java's arithmetic where Python's differs, for ports of Java robots.

Every function here answers as Java does, checked against values a Java program computed
(tests/fixtures/java_numbers/, made by JavaNumbers.java there): infinity and NaN in, NaN or infinity out, never a
Python exception.
``normal_relative_angle(inf)`` is NaN, as ``Utils.normalRelativeAngle`` gives it.

What a port would otherwise rewrite by hand:

| Java | here | Python's own would |
|---|---|---|
| `a / b` (doubles) | `java_div(a, b)` | raise ZeroDivisionError for `b == 0` |
| `a % b` (doubles) | `java_rem(a, b)` | `%` takes the divisor's sign; `math.fmod` raises for `inf % b`, `a % 0` |
| `Math.IEEEremainder(a, b)` | `ieee_remainder(a, b)` | `math.remainder` raises for `inf`, `b == 0` |
| `(int) x`, `(long) x` | `java_int(x)`, `java_long(x)` | `int()` raises for NaN and infinity, never saturates |
| `Math.round(x)` | `java_round(x)` | `round()` rounds half to even, raises for NaN and infinity |
| `Math.sqrt`, `asin`, `acos`, `log`, `exp`, `pow` | the same names | raise where Java gives NaN or inf |
"""

from __future__ import annotations

import math

from arena import rules
from arena.rules import is_near

__all__ = ["INT_MAX", "INT_MIN", "LONG_MAX", "LONG_MIN", "acos", "asin", "exp", "ieee_remainder", "is_near",
           "java_div", "java_int", "java_long", "java_rem", "java_round", "log", "normal_absolute_angle",
           "normal_absolute_angle_degrees", "normal_near_absolute_angle", "normal_relative_angle",
           "normal_relative_angle_degrees", "pow", "sqrt"]

INT_MAX, INT_MIN = 2**31 - 1, -(2**31)
"""Java's ``Integer.MAX_VALUE`` and ``MIN_VALUE``."""
LONG_MAX, LONG_MIN = 2**63 - 1, -(2**63)
"""Java's ``Long.MAX_VALUE`` and ``MIN_VALUE``."""
_NAN = math.nan


def _finite(angle: float) -> bool:
    """Whether a number (not an array) is finite; arrays go to the engine's functions, which give NaN for them."""
    return not isinstance(angle, (float, int)) or math.isfinite(angle)


# --- robocode.util.Utils --------------------------------------------------------------------------------------
def normal_absolute_angle(angle: float) -> float:
    """``Utils.normalAbsoluteAngle``: radians in [0, 2pi); NaN for infinity and NaN."""
    return rules.normal_absolute_angle(angle) if _finite(angle) else _NAN


def normal_relative_angle(angle: float) -> float:
    """``Utils.normalRelativeAngle``: radians in [-pi, pi); NaN for infinity and NaN."""
    return rules.normal_relative_angle(angle) if _finite(angle) else _NAN


def normal_absolute_angle_degrees(angle: float) -> float:
    """``Utils.normalAbsoluteAngleDegrees``: degrees in [0, 360); NaN for infinity and NaN."""
    return rules.normal_absolute_angle_degrees(angle) if _finite(angle) else _NAN


def normal_relative_angle_degrees(angle: float) -> float:
    """``Utils.normalRelativeAngleDegrees``: degrees in [-180, 180); NaN for infinity and NaN."""
    return rules.normal_relative_angle_degrees(angle) if _finite(angle) else _NAN


def normal_near_absolute_angle(angle: float) -> float:
    """``Utils.normalNearAbsoluteAngle``: [0, 2pi), snapped to a right angle within 1e-5; NaN for infinity."""
    return rules.normal_near_absolute_angle(angle) if _finite(angle) else _NAN


# --- Java's arithmetic on doubles -----------------------------------------------------------------------------
def java_div(a: float, b: float) -> float:
    """Java's ``a / b`` on doubles: ``x / 0.0`` is +-infinity, ``0.0 / 0.0`` and ``inf / inf`` NaN."""
    a, b = float(a), float(b)
    if b == 0.0:
        if a == 0.0 or a != a:
            return _NAN
        return math.copysign(math.inf, a) * math.copysign(1.0, b)
    return a / b


def java_rem(a: float, b: float) -> float:
    """Java's ``a % b`` on doubles: the sign of ``a`` (C's fmod); NaN for ``inf % b`` and ``a % 0``."""
    a, b = float(a), float(b)
    if b == 0.0 or math.isinf(a) or a != a or b != b:
        return _NAN
    return math.fmod(a, b)


def ieee_remainder(a: float, b: float) -> float:
    """``Math.IEEEremainder(a, b)``: ``a - b * n`` with ``n`` the integer nearest ``a / b``; NaN where Java's is."""
    a, b = float(a), float(b)
    if b == 0.0 or math.isinf(a) or a != a or b != b:
        return _NAN
    return math.remainder(a, b)


def _saturating(x: float, low: int, high: int) -> int:
    if x != x:
        return 0
    if x >= high:
        return high
    if x <= low:
        return low
    return int(x)


def java_int(x: float) -> int:
    """Java's ``(int) x``: toward zero, NaN is 0, beyond the int range it saturates at ``INT_MIN``/``INT_MAX``."""
    return _saturating(float(x), INT_MIN, INT_MAX)


def java_long(x: float) -> int:
    """Java's ``(long) x``: toward zero, NaN is 0, saturating at ``LONG_MIN``/``LONG_MAX``."""
    return _saturating(float(x), LONG_MIN, LONG_MAX)


def java_round(x: float) -> int:
    """Java's ``Math.round(double)``: the nearest long, halves up (toward +infinity); NaN is 0; saturating."""
    x = float(x)
    if x != x:
        return 0
    if math.isinf(x) or abs(x) >= 2.0**52:  # infinite, or already an integer
        return _saturating(x, LONG_MIN, LONG_MAX)
    floor = math.floor(x)
    return _saturating(floor + 1 if x - floor >= 0.5 else floor, LONG_MIN, LONG_MAX)


# --- java.lang.Math where Python's math raises ----------------------------------------------------------------
def sqrt(x: float) -> float:
    """``Math.sqrt``: NaN for negative numbers."""
    x = float(x)
    return math.sqrt(x) if x >= 0.0 else _NAN


def asin(x: float) -> float:
    """``Math.asin``: NaN outside [-1, 1]."""
    x = float(x)
    return math.asin(x) if -1.0 <= x <= 1.0 else _NAN


def acos(x: float) -> float:
    """``Math.acos``: NaN outside [-1, 1]."""
    x = float(x)
    return math.acos(x) if -1.0 <= x <= 1.0 else _NAN


def log(x: float) -> float:
    """``Math.log``: -infinity for 0, NaN for negative numbers."""
    x = float(x)
    if x > 0.0:
        return math.log(x)
    return -math.inf if x == 0.0 else _NAN


def exp(x: float) -> float:
    """``Math.exp``: +infinity on overflow."""
    try:
        return math.exp(float(x))
    except OverflowError:
        return math.inf


def pow(x: float, y: float) -> float:  # noqa: A001 - Java's name, as math.pow's
    """``Math.pow``: infinity for ``0 ** -y`` and overflow; NaN for a negative base and a fractional power, for a NaN
    power and for ``(+-1) ** inf``. Within an ulp of Java's (whose ``Math.pow`` is not correctly rounded either)."""
    x, y = float(x), float(y)
    if y != y or (math.isinf(y) and abs(x) == 1.0):  # Java: NaN, where C's pow says 1
        return _NAN if y != 0.0 else 1.0
    try:
        return math.pow(x, y)
    except OverflowError:
        return -math.inf if x < 0 and y.is_integer() and y % 2 == 1 else math.inf
    except ValueError:  # 0 to a negative power (a negative base with a fractional power is NaN in both)
        if x == 0.0:
            odd = y.is_integer() and y % 2 == 1
            return math.copysign(math.inf, x) if odd else math.inf
        return _NAN
