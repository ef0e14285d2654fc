import pytest

from scenes.workbench import make_workbench
from skills.arm.lid import close_lid, open_lid
from skills.errors import SkillParameterError
from tests.arm_helpers import LID_BOX


@pytest.fixture(scope="module")
def workbench():
    return make_workbench(lid_box=LID_BOX)


def test_a_lid_is_opened_by_its_lip_and_closed_again(workbench):
    arms = workbench.reset()
    lid = workbench.data.joint("lid")
    result = open_lid(arms, "right", LID_BOX.hinge, LID_BOX.lip_edge, 1.2)
    assert result.done, result.result.reason
    angle = float(lid.qpos[0])
    assert angle > 1.0
    result = close_lid(arms, "right", LID_BOX.hinge, LID_BOX.lip_edge, angle)
    assert result.done, result.result.reason
    assert abs(float(lid.qpos[0])) < 0.05


def test_a_lid_angle_out_of_range_is_a_parameter_error(workbench):
    with pytest.raises(SkillParameterError):
        open_lid(workbench.reset(), "right", LID_BOX.hinge, LID_BOX.lip_edge, 2.0)
