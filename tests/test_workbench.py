import numpy as np
import pytest

from scenes.fixtures import ButtonMechanism
from scenes.ink_board import InkBoard
from scenes.workbench import (
    READY_HAND,
    ROBOT_PREFIX,
    TABLE_HEIGHT,
    block,
    make_workbench,
)


def test_the_workbench_resets_the_robot_ready_and_objects_where_specified():
    workbench = make_workbench((block("b", 0.35, -0.2),))
    position, rotation = workbench.object_pose("b")
    assert np.allclose(position, [0.35, -0.2, TABLE_HEIGHT + 0.02])
    assert np.allclose(rotation, np.eye(3))
    hand, _ = workbench.arms.kinematics.hand_pose("left", workbench.arms.io.joint_positions())
    assert np.allclose(hand, READY_HAND, atol=2e-3)


def test_the_robot_holds_its_ready_posture_when_left_alone():
    import mujoco

    workbench = make_workbench()
    before = workbench.arms.io.joint_positions()
    mujoco.mj_step(workbench.model, workbench.data, nstep=500)
    assert np.abs(workbench.arms.io.joint_positions() - before).max() < 0.01


def test_mechanisms_are_found_by_type():
    workbench = make_workbench(button=(0.36, 0.15, TABLE_HEIGHT + 0.03))
    assert isinstance(workbench.mechanism(ButtonMechanism), ButtonMechanism)
    with pytest.raises(KeyError):
        workbench.mechanism(InkBoard)


def test_every_graspable_body_has_a_weld_per_hand():
    workbench = make_workbench((block("b", 0.35, -0.2),))
    names = {workbench.model.equality(i).name for i in range(workbench.model.neq)}
    assert {"grasp_assist:left:b", "grasp_assist:right:b"} <= names
    assert workbench.model.body(f"{ROBOT_PREFIX}left_wrist").id >= 0
