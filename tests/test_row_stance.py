"""row_stance: stances from what the robot sees of a row, and the drive to one."""

import math

import pytest

from scenes.row_stance import Stance, stance_in_odometry


class _Pose:
    """An odometry pose (the attributes ``stance_in_odometry`` reads)."""

    def __init__(self, x: float, y: float, heading: float) -> None:
        self.x, self.y, self.heading = x, y, heading


def test_a_point_ahead_of_a_stance_lies_along_its_heading():
    assert Stance(1.0, 2.0, math.pi / 2).ahead(0.5) == pytest.approx((1.0, 2.5))
    assert Stance(1.0, 2.0, 0.0).ahead(-0.12) == pytest.approx((0.88, 2.0))


def test_a_base_frame_stance_is_turned_and_shifted_by_the_odometry_pose():
    pose = _Pose(1.0, 2.0, math.pi / 2)  # facing the odometry frame's +y
    stance = stance_in_odometry(pose, (0.0, 0.24), -0.1)  # 0.24 m to the base's left
    assert (stance.x, stance.y) == pytest.approx((0.76, 2.0))
    assert stance.heading == pytest.approx(math.pi / 2 - 0.1)


def test_the_base_frame_itself_is_the_stance_of_the_odometry_pose():
    pose = _Pose(0.3, -0.2, 1.0)
    assert stance_in_odometry(pose, (0.0, 0.0), 0.0) == Stance(0.3, -0.2, 1.0)
