"""skills.base.landmarks: walls on tile edges measured by the range finders correct the pose."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robot_model.noise import SensorNoise, sensing
from robot_model.specs import RANGEFINDER_RADIUS
from scenes.arena import WALL_THICKNESS
from skills.base.landmarks import WALL_FACE_OFFSET, relocalise, wall_fix

#: A 1 m tile at the origin with walls on its four edges, their faces 0.05 m in.
BOX = (0.05, 0.95, 0.05, 0.95)


def ray_hits(x: float, y: float, heading: float, box=BOX) -> list[float]:
    """Readings of the eight range finders from a true pose inside an axis-aligned box."""
    readings = []
    for i in range(8):
        angle = heading + i * math.pi / 4
        cos, sin = math.cos(angle), math.sin(angle)
        along_x = ((box[1] if cos > 0 else box[0]) - x) / cos if abs(cos) > 1e-12 else math.inf
        along_y = ((box[3] if sin > 0 else box[2]) - y) / sin if abs(sin) > 1e-12 else math.inf
        readings.append(min(along_x, along_y) - RANGEFINDER_RADIUS)
    return readings


def test_the_face_offset_is_half_the_arena_walls() -> None:
    assert math.isclose(WALL_FACE_OFFSET, WALL_THICKNESS / 2)


def test_an_exact_pose_measures_no_error() -> None:
    fix = wall_fix(ray_hits(0.5, 0.5, 0.0), 0.5, 0.5, 0.0)
    assert fix.heading_error == pytest.approx(0.0, abs=1e-9)
    assert fix.x_error == pytest.approx(0.0, abs=1e-9)
    assert fix.y_error == pytest.approx(0.0, abs=1e-9)


def test_a_heading_error_is_measured_with_its_sign_in_a_corridor() -> None:
    corridor = (-0.95, 1.95, 0.05, 0.95)
    fix = wall_fix(ray_hits(0.52, 0.47, 0.0, corridor), 0.5, 0.5, math.radians(2.0))
    assert fix.heading_error == pytest.approx(math.radians(2.0), abs=1e-6)
    assert fix.y_error == pytest.approx(0.5 - 0.47, abs=0.001)
    assert fix.x_error is None  # the corridor's ends are out of square


def test_a_position_error_is_measured_across_both_walls_of_a_tile() -> None:
    fix = wall_fix(ray_hits(0.52, 0.47, 0.0), 0.5, 0.5, 0.0)
    assert fix.x_error == pytest.approx(0.5 - 0.52, abs=0.001)
    assert fix.y_error == pytest.approx(0.5 - 0.47, abs=0.001)


def test_rays_that_meet_no_wall_correct_nothing() -> None:
    fix = wall_fix([-1.0] * 8, 0.5, 0.5, 0.0)
    assert (fix.heading_error, fix.x_error, fix.y_error) == (None, None, None)


class FakeIO:
    """Range finders of a robot truly at (0.5, 0.5) facing +x, with noise in force."""

    def range(self, index: int) -> float:
        from robot_model.noise import active

        reading = ray_hits(0.5, 0.5, 0.0)[index]
        return active().range(reading)

    def correct_heading(self, error: float) -> bool:
        from robot_model.noise import active

        active().correct_heading(error)
        return True


class FakeOdometry:
    def __init__(self) -> None:
        self.x, self.y, self.heading = 0.53, 0.5, math.radians(1.0)


def test_repeated_fixes_bring_a_noisy_estimate_back_to_the_truth() -> None:
    odometry = FakeOdometry()
    noise = SensorNoise(np.random.default_rng(0))
    with sensing(noise):
        for _ in range(40):
            relocalise(FakeIO(), odometry)
    assert abs(odometry.x - 0.5) < 0.005 and abs(odometry.y - 0.5) < 0.005
    assert abs(math.degrees(odometry.heading)) < 0.3
