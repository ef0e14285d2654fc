"""Tests of the drive-straight skill and its jerk-limited profile."""

import math

import mujoco
import numpy as np
import pytest

from robot_model.home import home_targets
from scenes.arena import ROBOT_PREFIX, ground_truth_base_pose, tile_centre
from skills.base.drive import DriveStraight
from skills.base.profile import JerkLimitedProfile
from skills.errors import SkillParameterError
from skills.result import SkillStatus
from tests.conftest import make_base


@pytest.mark.parametrize(("heading_deg", "distance"), [(0.0, 1.0), (135.0, -1.0), (45.0, 1.5)])
def test_drive_straight_ends_within_a_millimetre_of_the_distance(
    heading_deg: float, distance: float
) -> None:
    base = make_base(cols=5, rows=5, tile=(2, 2), heading_deg=heading_deg)
    result = base.runner.run(DriveStraight(base.base_io, base.odometry, distance))
    x, y, yaw = ground_truth_base_pose(base.model, base.data)
    heading = math.radians(heading_deg)
    start_x, start_y = tile_centre(2, 2)
    target = (start_x + distance * math.cos(heading), start_y + distance * math.sin(heading))
    assert result.status is SkillStatus.DONE
    assert math.dist((x, y), target) < 1e-3
    assert abs(math.remainder(yaw - heading, math.tau)) < math.radians(0.1)


def test_drive_is_bit_identical_when_run_twice_from_the_same_state() -> None:
    trajectories = []
    for _ in range(2):
        trajectory: list[np.ndarray] = []
        base = make_base(heading_deg=45.0, trajectory=trajectory)
        base.runner.run(DriveStraight(base.base_io, base.odometry, 0.8))
        trajectories.append(np.array(trajectory))
    assert len(trajectories[0]) > 50
    assert np.array_equal(trajectories[0], trajectories[1])


def test_drive_moves_the_base_only_through_the_wheel_actuators() -> None:
    base = make_base()
    base.runner.run(DriveStraight(base.base_io, base.odometry, 0.5))
    x, _, _ = ground_truth_base_pose(base.model, base.data)
    assert x == pytest.approx(tile_centre(1, 1)[0] + 0.5, abs=1e-3)
    assert np.count_nonzero(base.data.xfrc_applied) == 0
    assert np.count_nonzero(base.data.qfrc_applied) == 0


@pytest.mark.parametrize("obstacle_distance", [0.7, 0.75])
def test_a_bumper_contact_stops_the_drive_and_brings_the_robot_back(
    obstacle_distance: float,
) -> None:
    low_box = ((1.5 + obstacle_distance, 1.5, 0.06), (0.05, 0.4, 0.06))
    base = make_base(obstacles=(low_box,))
    assert base.base_io.range(0) < 0.0
    result = base.runner.run(DriveStraight(base.base_io, base.odometry, 1.0))
    x, y, yaw = ground_truth_base_pose(base.model, base.data)
    assert result.status is SkillStatus.FAILED
    assert "bumper" in result.reason
    assert math.dist((x, y), tile_centre(1, 1)) < 0.015
    assert abs(math.degrees(yaw)) < 1.0


def test_profile_rests_at_the_target_after_its_duration() -> None:
    profile = JerkLimitedProfile(0.0, 1.0, 1.5, 2.5, 15.0)
    assert profile.sample(profile.duration + 1.0) == (1.0, 0.0, 0.0)
    position, velocity, _ = profile.sample(0.5 * profile.duration)
    assert position == pytest.approx(0.5)
    assert 0.0 < velocity <= 1.5


def test_profile_rejects_a_non_positive_limit() -> None:
    with pytest.raises(SkillParameterError):
        JerkLimitedProfile(0.0, 1.0, 1.5, 0.0, 15.0)


def test_arms_lift_and_head_hold_their_home_pose_within_three_degrees_while_driving() -> None:
    base = make_base(cols=5, rows=5, tile=(2, 2), heading_deg=45.0)
    targets = home_targets(ROBOT_PREFIX)
    addresses = {name: base.model.joint(name).qposadr[0] for name in targets}
    deviation = dict.fromkeys(targets, 0.0)

    def record(data: mujoco.MjData) -> None:
        for name, address in addresses.items():
            deviation[name] = max(deviation[name], abs(data.qpos[address] - targets[name]))

    base.runner.observer = record
    base.runner.run(DriveStraight(base.base_io, base.odometry, math.sqrt(2.0)))
    assert len(deviation) == 21
    assert max(deviation.values()) < math.radians(3.0)
