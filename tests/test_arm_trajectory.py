import numpy as np
import pytest

from skills.arm.trajectory import JointPath, JointTrajectory
from skills.errors import SkillParameterError


def test_a_joint_trajectory_ends_at_rest_on_its_target():
    trajectory = JointTrajectory(np.zeros(3), np.array([1.0, -0.5, 0.2]), 2.0, 8.0, 60.0)
    position, velocity, acceleration = trajectory.sample(trajectory.duration + 0.1)
    assert np.allclose(position, [1.0, -0.5, 0.2])
    assert not velocity.any() and not acceleration.any()


def test_joints_of_a_trajectory_move_in_sync_along_a_straight_line():
    target = np.array([1.0, -0.5, 0.2])
    trajectory = JointTrajectory(np.zeros(3), target, 2.0, 8.0, 60.0)
    position, _, _ = trajectory.sample(0.4 * trajectory.duration)
    fraction = position / target
    assert np.allclose(fraction, fraction[0], atol=1e-6)


def test_a_trajectory_respects_its_velocity_limit():
    trajectory = JointTrajectory(np.zeros(2), np.array([2.0, 1.0]), 1.5, 8.0, 60.0)
    speeds = [
        np.abs(trajectory.sample(t)[1]).max() for t in np.linspace(0, trajectory.duration, 50)
    ]
    assert max(speeds) <= 1.5 + 1e-9


def test_a_path_passes_through_its_waypoints_and_stops_at_the_last():
    waypoints = np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.1]])
    path = JointPath(waypoints, 1.0, 4.0, 40.0)
    assert np.allclose(path.sample(path.duration)[0], [0.1, 0.1])
    samples = np.array([path.sample(t)[0] for t in np.linspace(0, path.duration, 200)])
    assert np.min(np.linalg.norm(samples - waypoints[1], axis=1)) < 2e-3


def test_mismatched_start_and_target_are_rejected():
    with pytest.raises(SkillParameterError):
        JointTrajectory(np.zeros(2), np.zeros(3), 1.0, 1.0, 1.0)


def test_a_path_needs_two_waypoints():
    with pytest.raises(SkillParameterError):
        JointPath(np.zeros((1, 3)), 1.0, 1.0, 1.0)
