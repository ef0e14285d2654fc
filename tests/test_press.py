import numpy as np
import pytest

from scenes.fixtures import ButtonMechanism
from scenes.workbench import make_workbench
from skills.arm.press import press
from skills.arm.result import ArmFailure
from skills.errors import SkillParameterError
from tests.arm_helpers import BUTTON_TOP


@pytest.fixture(scope="module")
def workbench():
    return make_workbench(button=BUTTON_TOP)


def test_pressing_the_button_counts_one_press(workbench):
    arms = workbench.reset()
    result = press(arms, "left", np.array(BUTTON_TOP), 0.007)
    assert result.done, result.result.reason
    assert workbench.mechanism(ButtonMechanism).presses == 1


def test_pressing_where_no_button_is_finds_no_contact(workbench):
    arms = workbench.reset()
    result = press(arms, "left", np.array([0.34, 0.25, BUTTON_TOP[2]]), 0.007)
    assert result.failure is ArmFailure.NO_CONTACT
    assert workbench.mechanism(ButtonMechanism).presses == 0


def test_a_press_needs_a_positive_travel(workbench):
    with pytest.raises(SkillParameterError):
        press(workbench.reset(), "left", np.array(BUTTON_TOP), 0.0)
