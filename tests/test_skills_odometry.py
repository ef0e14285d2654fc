"""Tests of the encoder + IMU odometry."""

import math

import mujoco
import pytest

from scenes.arena import ground_truth_base_pose, tile_centre
from skills.base.drive import DriveStraight
from skills.base.odometry import wrap_angle
from tests.conftest import make_base


@pytest.mark.parametrize(
    ("angle", "wrapped"), [(0.0, 0.0), (math.pi, -math.pi), (3 * math.pi / 2, -math.pi / 2)]
)
def test_wrap_angle_maps_into_minus_pi_to_pi(angle: float, wrapped: float) -> None:
    assert wrap_angle(angle) == pytest.approx(wrapped)


def test_odometry_of_a_robot_at_rest_stays_at_its_start_pose() -> None:
    base = make_base(heading_deg=45.0)
    mujoco.mj_step(base.model, base.data, nstep=500)
    base.odometry.update()
    assert (base.odometry.x, base.odometry.y) == pytest.approx(tile_centre(1, 1), abs=1e-5)
    assert base.odometry.heading == pytest.approx(math.radians(45.0), abs=1e-5)


def test_odometry_follows_a_diagonal_drive_within_half_a_millimetre() -> None:
    base = make_base(cols=4, rows=4, tile=(1, 1), heading_deg=45.0)
    base.runner.run(DriveStraight(base.base_io, base.odometry, math.sqrt(2.0)))
    x, y, yaw = ground_truth_base_pose(base.model, base.data)
    assert math.dist((x, y), (base.odometry.x, base.odometry.y)) < 5e-4
    assert base.odometry.heading == pytest.approx(yaw, abs=1e-6)
