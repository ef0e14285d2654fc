import numpy as np
import pytest

from scenes.workbench import TABLE_HEIGHT, make_workbench
from skills.arm.bimanual import lift_box, put_box
from skills.arm.result import ArmFailure
from skills.result import SkillStatus
from tests.arm_helpers import BOX

PALLET_TOP = TABLE_HEIGHT + 0.02


@pytest.fixture(scope="module")
def workbench():
    pallet = ("pallet", (0.37, 0.0, PALLET_TOP), (0.08, 0.12, 0.01))
    box = BOX.__class__(BOX.name, BOX.half_size, (0.37, 0.0, PALLET_TOP + 0.05), 0.0, BOX.mass)
    return make_workbench((box,), pallets=(pallet,))


def test_a_box_is_lifted_level_between_both_hands_and_put_back_down(workbench):
    arms = workbench.reset()
    start, _ = workbench.object_pose("box")
    result = lift_box(arms, start, 0.0, BOX.half_size)
    assert result.done, result.result.reason
    lifted, rotation = workbench.object_pose("box")
    assert lifted[2] > start[2] + 0.04
    assert rotation[2, 2] > np.cos(np.radians(5.0))
    target = start + np.array([0.0, 0.02, 0.0])
    result = put_box(arms, target, 0.0)
    assert result.done, result.result.reason
    position, rotation = workbench.object_pose("box")
    assert np.linalg.norm(position[:2] - target[:2]) < 0.01
    assert rotation[2, 2] > np.cos(np.radians(1.0))


def test_squeezing_where_no_box_is_is_a_typed_failure(workbench):
    arms = workbench.reset()
    result = lift_box(arms, np.array([0.37, 0.0, 0.6]), 0.0, (0.06, 0.05, 0.05))
    assert result.status is SkillStatus.FAILED
    assert result.failure is ArmFailure.NOTHING_GRASPED


def test_putting_a_box_down_without_one_is_refused(workbench):
    result = put_box(workbench.reset(), np.array([0.37, 0.0, 0.5]), 0.0)
    assert result.failure is ArmFailure.NOT_HOLDING
