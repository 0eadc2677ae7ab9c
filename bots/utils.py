"""Robocode's ``robocode.util.Utils``: angle normalisation and near-equality."""

from arena.rules import (
    is_near,
    normal_absolute_angle,
    normal_absolute_angle_degrees,
    normal_near_absolute_angle,
    normal_relative_angle,
    normal_relative_angle_degrees,
)

__all__ = ["is_near", "normal_absolute_angle", "normal_absolute_angle_degrees", "normal_near_absolute_angle",
           "normal_relative_angle", "normal_relative_angle_degrees"]
