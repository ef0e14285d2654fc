import numpy as np
import pytest

from scenes.workbench import TABLE_HEIGHT
from skills.arm.grasp import closing_yaw, grasp, held_as_measured, rotation_z
from skills.arm.ik import top_down_rotation
from skills.arm.result import ArmFailure
from skills.errors import SkillParameterError
from skills.result import SkillStatus
from tests.arm_helpers import BLOCK_AT, TAG_AT, table_scene


@pytest.fixture(scope="module")
def workbench():
    return table_scene()


def test_grasping_a_block_lifts_it_and_reports_it_held(workbench):
    arms = workbench.reset()
    position = np.array([*BLOCK_AT, TABLE_HEIGHT + 0.02])
    result = grasp(arms, "right", position, np.pi / 2, 0.02, 0.02)
    assert result.done, result.result.reason
    assert workbench.object_pose("block")[0][2] > TABLE_HEIGHT + 0.06
    assert arms.held["right"] is not None
    assert arms.assist.active["right"] is not None


def test_a_tag_is_grasped_by_the_left_hand(workbench):
    arms = workbench.reset()
    position = np.array([*TAG_AT, TABLE_HEIGHT + 0.01])
    result = grasp(arms, "left", position, 0.0, 0.015, 0.01)
    assert result.done, result.result.reason
    assert workbench.object_pose("tag")[0][2] > TABLE_HEIGHT + 0.05


def test_closing_on_nothing_is_a_typed_failure(workbench):
    arms = workbench.reset()
    result = grasp(
        arms, "right", np.array([0.33, -0.28, TABLE_HEIGHT + 0.02]), np.pi / 2, 0.02, 0.02
    )
    assert result.status is SkillStatus.FAILED
    assert result.failure is ArmFailure.NOTHING_GRASPED
    assert result.result.sim_seconds > 1.0
    assert arms.io.gripper_opening("right") < 0.002


def test_an_unreachable_object_is_refused_before_the_arm_moves(workbench):
    arms = workbench.reset()
    before = workbench.data.qpos.copy()
    result = grasp(arms, "right", np.array([0.9, -0.2, TABLE_HEIGHT + 0.02]), 0.0, 0.02, 0.02)
    assert result.status is SkillStatus.REFUSED
    assert result.failure is ArmFailure.UNREACHABLE
    assert result.result.steps == 0
    assert np.array_equal(workbench.data.qpos, before)


def test_an_object_wider_than_the_hand_is_a_parameter_error(workbench):
    with pytest.raises(SkillParameterError):
        grasp(workbench.reset(), "right", np.array([0.35, -0.2, 0.45]), 0.0, 0.1, 0.02)


def test_closing_yaw_keeps_the_wrist_within_a_quarter_turn():
    for yaw in np.linspace(-7.0, 7.0, 57):
        folded = closing_yaw(yaw)
        assert 0.0 < folded <= np.pi + 1e-12
        assert np.isclose(np.sin(2 * folded), np.sin(2 * yaw), atol=1e-9)


def test_a_block_measured_centred_and_square_in_the_hand_has_the_record_of_a_square_grasp():
    held = held_as_measured(np.zeros(3), 0.0)
    offset, rotation = held.hand_in_object
    np.testing.assert_allclose(offset, 0.0, atol=1e-12)
    np.testing.assert_allclose(rotation, top_down_rotation(0.0), atol=1e-12)


def test_a_block_measured_off_centre_and_turned_puts_the_hand_where_it_really_is():
    centre, turn = np.array([0.002, -0.001, 0.004]), 0.05
    offset, rotation = held_as_measured(centre, turn).hand_in_object
    # the object's frame seen from the hand: rotation.T; the hand's origin seen from the object
    np.testing.assert_allclose(rotation.T @ -offset, centre, atol=1e-12)
    np.testing.assert_allclose(rotation.T @ top_down_rotation(0.0), rotation_z(turn), atol=1e-12)
