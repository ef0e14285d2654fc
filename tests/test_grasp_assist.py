import pytest

from skills.arm.grasp_assist import TOUCH_THRESHOLD, WELD_PREFIX, fingertips_in_contact
from skills.arm.motion import GripperPhase, run_phases
from tests.arm_helpers import grasp_block, table_scene


@pytest.fixture(scope="module")
def workbench():
    return table_scene()


def test_the_assist_is_off_while_the_fingers_touch_nothing(workbench):
    arms = workbench.reset()
    run_phases(arms, [GripperPhase("right", 0.0)], 1.0)
    assert arms.assist.active["right"] is None
    model = workbench.model
    welds = [i for i in range(model.neq) if model.equality(i).name.startswith(WELD_PREFIX)]
    assert len(welds) == 4
    assert not workbench.data.eq_active[welds].any()


def test_the_assist_welds_only_while_both_fingertips_touch_and_lets_go_on_open(workbench):
    arms = workbench.reset()
    assert grasp_block(arms).done
    weld = arms.assist.active["right"]
    assert weld is not None and workbench.data.eq_active[weld]
    assert min(arms.io.fingertip_forces("right")) >= TOUCH_THRESHOLD
    assert workbench.model.equality(weld).name.endswith(":right:block")
    run_phases(arms, [GripperPhase("right", 0.04)], 1.0)
    assert arms.assist.active["right"] is None
    assert not workbench.data.eq_active[weld]


class _Touch:
    """Fingertip readings of one hand, newtons."""

    def __init__(self, forces: tuple[float, float]) -> None:
        self.forces = forces

    def fingertip_forces(self, side: str) -> tuple[float, float]:
        return self.forces


def test_a_grip_with_one_finger_firm_and_the_other_barely_touching_is_still_in_contact():
    assert fingertips_in_contact(_Touch((0.1, 4.6)), "left")
    assert not fingertips_in_contact(_Touch((0.0, 4.6)), "left")
    assert not fingertips_in_contact(_Touch((0.3, 0.4)), "left")
    assert fingertips_in_contact(_Touch((TOUCH_THRESHOLD, TOUCH_THRESHOLD)), "left")
