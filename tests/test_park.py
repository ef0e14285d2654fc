import numpy as np
import pytest

from skills.arm.park import park
from skills.errors import SkillParameterError
from tests.arm_helpers import grasp_block, table_scene


def test_park_brings_one_arm_back_to_the_nominal_posture_and_leaves_the_other():
    workbench = table_scene()
    arms = workbench.arms
    assert grasp_block(arms).done
    left_before = arms.reference[:7].copy()
    result = park(arms, ["right"])
    assert result.done, result.result.reason
    assert np.allclose(arms.io.joint_positions()[7:], arms.nominal_posture[7:], atol=0.01)
    assert np.array_equal(arms.reference[:7], left_before)
    assert arms.held["right"] is not None


def test_park_without_a_posture_is_a_parameter_error():
    arms = table_scene().arms
    arms.nominal_posture = None
    with pytest.raises(SkillParameterError):
        park(arms)
