"""Drop: a held block let go over the table lands below the hand; an empty hand is refused."""

import mujoco
import numpy as np

from scenes.workbench import TABLE_HEIGHT
from skills.arm.drop import drop_into
from skills.arm.result import ArmFailure
from skills.result import SkillStatus
from tests.arm_helpers import grasp_block, table_scene


def test_dropping_with_an_empty_hand_is_refused_before_the_arm_moves() -> None:
    workbench = table_scene()
    before = np.array(workbench.data.qpos)
    result = drop_into(workbench.arms, "left", np.array([0.3, 0.1, 0.4]))
    assert result.status is SkillStatus.REFUSED
    assert result.failure is ArmFailure.NOT_HOLDING
    assert result.result.steps == 0
    assert np.array_equal(workbench.data.qpos, before)


def test_a_grasped_block_dropped_over_the_table_lands_below_the_hand() -> None:
    workbench = table_scene()
    assert grasp_block(workbench.arms).done
    target = np.array([0.35, 0.0, TABLE_HEIGHT + 0.12])
    result = drop_into(workbench.arms, "right", target)
    assert result.done
    assert workbench.arms.held["right"] is None
    for _ in range(300):  # let it fall and settle
        mujoco.mj_step(workbench.model, workbench.data)
    position, _ = workbench.object_pose("block")
    assert np.linalg.norm(position[:2] - target[:2]) < 0.03
    assert abs(position[2] - (TABLE_HEIGHT + 0.02)) < 0.005
