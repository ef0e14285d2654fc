import numpy as np
import pytest

from scenes.inspect_layout import (
    BELT_TOP,
    BOX_HALF,
    LID_HALF_THICKNESS,
    LID_LIP,
    PITCH,
    hinge_and_lip,
    lid_angle,
    look_posture,
    slot,
)


def test_slots_lie_a_pitch_apart_along_a_belt_with_the_box_on_the_rollers():
    step = slot("ok", 1) - slot("ok", 0)
    assert np.allclose(step, [PITCH, 0.0, 0.0])
    assert slot("in", 0)[2] == pytest.approx(BELT_TOP + BOX_HALF[2])


def test_the_lip_lies_the_lid_length_in_front_of_the_hinge():
    hinge, lip = hinge_and_lip(slot("in", 0))
    assert hinge[0] - lip[0] == pytest.approx(2 * BOX_HALF[0] + LID_LIP)
    assert hinge[2] == pytest.approx(lip[2])


@pytest.mark.parametrize("angle", [0.0, 0.5, 1.2])
def test_lid_angle_inverts_the_height_of_a_turned_lid(angle):
    length = 2 * BOX_HALF[0] + LID_LIP
    top = BELT_TOP + 2 * BOX_HALF[2] + length * np.sin(angle)
    top += 2 * LID_HALF_THICKNESS * np.cos(angle)
    assert lid_angle(top) == pytest.approx(angle, abs=1e-3)


def test_the_looking_posture_mirrors_the_left_arm_onto_the_right():
    posture = look_posture()
    assert posture.shape == (14,)
    assert posture[8] == -posture[1] and posture[10] == posture[3]
