"""bots.utils answers as Java and Robocode's Utils do, for every awkward double a Java program was asked about.

The values were computed by tests/fixtures/java_numbers/JavaNumbers.java (OpenJDK 17, Robocode 1.9.3.9's
robocode.jar): ``javac -cp robocode.jar JavaNumbers.java && java -cp .:robocode.jar JavaNumbers > values.json``.
"""

from __future__ import annotations

import json
import math
import struct
from pathlib import Path

import numpy as np
import pytest

from bots import utils

VALUES = json.loads((Path(__file__).parents[1] / "fixtures" / "java_numbers" / "values.json").read_text())
FLOAT_RESULTS = ("normal_absolute_angle", "normal_relative_angle", "normal_absolute_angle_degrees",
                 "normal_relative_angle_degrees", "normal_near_absolute_angle", "sqrt", "asin", "acos", "log", "exp")


def double(bits: str) -> float:
    return struct.unpack(">d", bytes.fromhex(bits.zfill(16)))[0]


def same(ours: float, java: float, ulps: int = 0) -> bool:
    """Bit for bit, -0.0 included, or within ``ulps``; any NaN is NaN."""
    if math.isnan(ours) or math.isnan(java):
        return math.isnan(ours) and math.isnan(java)
    if struct.pack(">d", ours) == struct.pack(">d", java):
        return True
    return ulps > 0 and math.isfinite(java) and abs(ours - java) <= ulps * math.ulp(java)


@pytest.mark.parametrize("name", FLOAT_RESULTS)
def test_each_function_of_one_double_answers_as_java(name):
    wrong = [(double(row["x"]), getattr(utils, name)(double(row["x"])), double(row[name]))
             for row in VALUES["unary"] if not same(getattr(utils, name)(double(row["x"])), double(row[name]))]
    assert wrong == []


@pytest.mark.parametrize("name", ["java_int", "java_long", "java_round"])
def test_casts_and_rounding_answer_as_java(name):
    wrong = [(double(row["x"]), getattr(utils, name)(double(row["x"])), row[name])
             for row in VALUES["unary"] if getattr(utils, name)(double(row["x"])) != row[name]]
    assert wrong == []


@pytest.mark.parametrize("name", ["java_div", "java_rem", "ieee_remainder", "pow"])
def test_each_function_of_two_doubles_answers_as_java(name):
    wrong = []
    for row in VALUES["binary"]:
        a, b = double(row["a"]), double(row["b"])
        # Java's Math.pow (an intrinsic) and C's differ in the last bit for some values
        if not same(getattr(utils, name)(a, b), double(row[name]), ulps=2 if name == "pow" else 0):
            wrong.append((a, b, getattr(utils, name)(a, b), double(row[name])))
    assert wrong == []


def test_is_near_answers_as_java():
    assert [utils.is_near(double(r["a"]), double(r["b"])) for r in VALUES["binary"]] == [
        r["is_near"] for r in VALUES["binary"]]


def test_the_issues_example_is_nan_not_a_math_domain_error():
    assert math.isnan(utils.normal_relative_angle(math.inf))
    assert utils.java_div(1.0, 0.0) == math.inf and utils.java_int(math.nan) == 0 and utils.java_round(2.5) == 3


def test_the_angle_helpers_still_take_numpy_arrays():
    angles = np.array([0.0, 4.0, -4.0])
    assert np.allclose(utils.normal_relative_angle(angles), [0.0, 4.0 - 2 * math.pi, 2 * math.pi - 4.0])
