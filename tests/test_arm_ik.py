from collections import OrderedDict

import numpy as np
import pytest

import skills.arm.ik as ik
from scenes.workbench import TORSO_LIFT, ready_posture
from skills.arm.ik import (
    ArmKinematics,
    HandTarget,
    hand_rotation,
    line_targets,
    top_down_rotation,
)
from skills.errors import SkillParameterError, UnreachableTargetError


@pytest.fixture(scope="module")
def kinematics() -> ArmKinematics:
    return ArmKinematics(TORSO_LIFT)


def test_the_ik_model_has_only_the_fourteen_arm_joints(kinematics):
    assert kinematics.model.nq == 14
    assert kinematics.model.nv == 14


def test_a_reachable_hand_target_is_solved_within_a_millimetre(kinematics):
    seed = ready_posture(kinematics)
    target = HandTarget(np.array([0.36, -0.2, 0.45]), top_down_rotation(np.pi / 2))
    q = kinematics.solve({"right": target}, seed)
    position, rotation = kinematics.hand_pose("right", q)
    assert np.linalg.norm(position - target.position) < 1e-3
    assert np.allclose(rotation, target.rotation, atol=0.02)
    assert np.all(q >= kinematics.lower) and np.all(q <= kinematics.upper)


def test_the_arm_without_a_target_keeps_its_seed(kinematics):
    seed = ready_posture(kinematics)
    target = HandTarget(np.array([0.36, -0.2, 0.45]), top_down_rotation(np.pi / 2))
    q = kinematics.solve({"right": target}, seed)
    assert np.allclose(q[:7], seed[:7], atol=1e-3)


def test_an_out_of_reach_target_raises_unreachable(kinematics):
    target = HandTarget(np.array([1.5, 0.0, 0.5]), top_down_rotation(0.0))
    with pytest.raises(UnreachableTargetError):
        kinematics.solve({"right": target}, ready_posture(kinematics))


def _iterations(monkeypatch) -> list[int]:
    """Counts the differential-IK steps of the solves made from now on."""
    steps, velocity = [], ik.ik_velocity

    def counted(*args, **kwargs):
        steps.append(1)
        return velocity(*args, **kwargs)

    monkeypatch.setattr(ik, "ik_velocity", counted)
    return steps


def test_a_solve_with_the_same_inputs_is_remembered_on_any_arm_model(kinematics, monkeypatch):
    seed = ready_posture(kinematics)
    target = HandTarget(np.array([0.37, -0.21, 0.44]), top_down_rotation(1.4))
    monkeypatch.setattr(ik, "_SOLVED", OrderedDict())
    steps = _iterations(monkeypatch)
    first = kinematics.solve({"right": target}, seed)
    assert steps
    solved = first.copy()
    first[:] = 0.0  # the caller's copy
    steps.clear()
    again = ArmKinematics(TORSO_LIFT).solve({"right": target}, seed.copy())
    assert not steps
    assert np.array_equal(again, solved)


def test_the_least_recently_used_solve_is_forgotten(kinematics, monkeypatch):
    seed = ready_posture(kinematics)
    first, second = (
        HandTarget(np.array([0.37, y, 0.44]), top_down_rotation(1.4)) for y in (-0.22, -0.23)
    )
    monkeypatch.setattr(ik, "_SOLVED", OrderedDict())
    monkeypatch.setattr(ik, "SOLVE_CACHE_SIZE", 1)
    kinematics.solve({"right": first}, seed)
    kinematics.solve({"right": second}, seed)
    steps = _iterations(monkeypatch)
    kinematics.solve({"right": first}, seed)
    assert steps


def test_another_torso_lift_seed_or_target_solves_again(kinematics, monkeypatch):
    seed = ready_posture(kinematics)
    target = HandTarget(np.array([0.37, -0.19, 0.44]), top_down_rotation(1.4))
    kinematics.solve({"right": target}, seed)
    steps = _iterations(monkeypatch)
    other = ArmKinematics(TORSO_LIFT + 0.01)
    other.solve({"right": target}, seed)
    assert steps
    steps.clear()
    kinematics.solve({"right": target.shifted([0.0, 0.0, 1e-9])}, seed)
    assert steps
    steps.clear()
    nudged = seed.copy()
    nudged[8] += 1e-9
    kinematics.solve({"right": target}, nudged)
    assert steps


def test_an_unreachable_target_is_remembered_with_its_message(kinematics, monkeypatch):
    target = HandTarget(np.array([1.4, 0.1, 0.5]), top_down_rotation(0.0))
    with pytest.raises(UnreachableTargetError) as first:
        kinematics.solve({"right": target}, ready_posture(kinematics))
    steps = _iterations(monkeypatch)
    with pytest.raises(UnreachableTargetError) as again:
        kinematics.solve({"right": target}, ready_posture(kinematics))
    assert not steps
    assert str(again.value) == str(first.value)


def test_a_hand_target_needs_an_orthonormal_rotation():
    with pytest.raises(SkillParameterError):
        HandTarget(np.zeros(3), 2.0 * np.eye(3))


def test_hand_rotation_points_the_fingers_along_the_approach():
    rotation = hand_rotation(np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    assert np.allclose(-rotation[:, 2], [1.0, 0.0, 0.0])
    assert np.allclose(rotation[:, 1], [0.0, 1.0, 0.0])


def test_line_targets_end_at_the_end_and_are_evenly_spaced():
    start = HandTarget(np.zeros(3), np.eye(3))
    end = HandTarget(np.array([0.0, 0.0, 0.05]), np.eye(3))
    targets = line_targets(start, end, 0.01)
    assert len(targets) == 5
    assert np.allclose(targets[-1].position, end.position)


def test_feedforward_torques_hold_the_arms_against_gravity(kinematics):
    q = ready_posture(kinematics)
    torque = kinematics.feedforward_torques(q, np.zeros(14), np.zeros(14))
    assert np.abs(torque).max() > 0.1


def test_a_remembered_top_down_rotation_is_a_fresh_copy_of_the_computed_one():
    first = top_down_rotation(0.3)
    first[:] = 0.0
    for yaw in (0.3, -0.0, 0.0, np.float64(2.5)):
        computed = hand_rotation(
            np.array([0.0, 0.0, -1.0]), np.array([np.cos(yaw), np.sin(yaw), 0.0])
        )
        assert top_down_rotation(yaw).tobytes() == computed.tobytes()
