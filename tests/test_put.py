import numpy as np
import pytest

from scenes.workbench import TABLE_HEIGHT
from skills.arm.put import put
from skills.arm.result import ArmFailure
from skills.result import SkillStatus
from tests.arm_helpers import grasp_block, table_scene


@pytest.fixture(scope="module")
def workbench():
    return table_scene()


def _grasp_block(workbench):
    arms = workbench.reset()
    result = grasp_block(arms)
    assert result.done, result.result.reason
    return arms


def test_a_put_places_the_block_within_five_millimetres_and_lets_go(workbench):
    arms = _grasp_block(workbench)
    target = np.array([0.37, -0.1, TABLE_HEIGHT + 0.02])
    result = put(arms, "right", target, 2.0)
    assert result.done, result.result.reason
    position, rotation = workbench.object_pose("block")
    assert np.linalg.norm(position[:2] - target[:2]) < 0.005
    assert rotation[2, 2] > 0.999
    assert arms.held["right"] is None
    assert arms.assist.active["right"] is None


def test_putting_with_an_empty_hand_is_refused(workbench):
    result = put(workbench.reset(), "right", np.array([0.37, -0.1, TABLE_HEIGHT + 0.02]), 0.0)
    assert result.status is SkillStatus.REFUSED
    assert result.failure is ArmFailure.NOT_HOLDING


def test_an_object_knocked_out_of_the_hand_during_a_carry_is_a_typed_failure(workbench):
    arms = _grasp_block(workbench)
    block = workbench.model.body("block").id
    periods = []

    def knock(data):
        periods.append(None)
        if 20 <= len(periods) < 35:
            data.xfrc_applied[block, :3] = (0.0, 0.0, 200.0)
        else:
            data.xfrc_applied[block, :3] = 0.0

    arms.runner.observer = knock
    result = put(arms, "right", np.array([0.37, -0.1, TABLE_HEIGHT + 0.02]), 2.0)
    arms.runner.observer = None
    assert result.status is SkillStatus.FAILED
    assert result.failure is ArmFailure.OBJECT_LOST
    assert arms.held["right"] is None


def test_a_put_out_of_reach_is_refused_before_moving(workbench):
    arms = _grasp_block(workbench)
    result = put(arms, "right", np.array([0.9, -0.1, TABLE_HEIGHT + 0.02]), 0.0)
    assert result.failure is ArmFailure.UNREACHABLE
    assert arms.held["right"] is not None
