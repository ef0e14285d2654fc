"""Every arm skill, run twice from the same state, gives a bit-identical qpos/qvel trajectory."""

from collections.abc import Callable

import numpy as np
import pytest

from scenes.ink_board import ERASER_TOOL_LENGTH, MARKER_TOOL_LENGTH, InkBoard
from scenes.workbench import TABLE_HEIGHT, Workbench, make_workbench
from skills.arm.bimanual import lift_box, put_box
from skills.arm.lid import close_lid, open_lid
from skills.arm.park import park
from skills.arm.press import press
from skills.arm.put import put
from skills.arm.write import BoardCell, erase, write
from tests.arm_helpers import (
    BOX,
    BUTTON_TOP,
    LID_BOX,
    board_scene,
    grasp_block,
    hold_tools,
    record_trajectory,
    table_scene,
)


def _put_block(arms):
    return put(arms, "right", np.array([0.37, -0.1, TABLE_HEIGHT + 0.02]), 2.0)


def _lift(arms):
    return lift_box(arms, np.array(BOX.position), 0.0, BOX.half_size)


def _put_box(arms):
    return put_box(arms, np.array(BOX.position) + np.array([0.0, 0.02, 0.0]), 0.0)


def _cell(arms):
    spec = next(m for m in arms.mechanisms if isinstance(m, InkBoard)).spec
    return BoardCell(spec.cell_centre(1, 0), spec.cell_width / 2, spec.cell_height / 2)


def _write(arms):
    return write(arms, "right", _cell(arms), "0", MARKER_TOOL_LENGTH)


def _erase(arms):
    return erase(arms, "left", _cell(arms), ERASER_TOOL_LENGTH)


def _park_right(arms):
    return park(arms, ["right"])


def _press(arms):
    return press(arms, "left", np.array(BUTTON_TOP), 0.007)


def _open(arms):
    return open_lid(arms, "right", LID_BOX.hinge, LID_BOX.lip_edge, 1.2)


def _close(arms):
    return close_lid(arms, "right", LID_BOX.hinge, LID_BOX.lip_edge, 1.2)


CASES: dict[str, tuple[Callable[[], Workbench], tuple, Callable]] = {
    "grasp": (table_scene, (), grasp_block),
    "put": (table_scene, (grasp_block,), _put_block),
    "lift": (lambda: make_workbench((BOX,)), (), _lift),
    "put_box": (lambda: make_workbench((BOX,)), (_lift,), _put_box),
    "write": (board_scene, (), _write),
    "erase": (board_scene, (_write, _park_right), _erase),
    "press": (lambda: make_workbench(button=BUTTON_TOP), (), _press),
    "open": (lambda: make_workbench(lid_box=LID_BOX), (), _open),
    "close": (lambda: make_workbench(lid_box=LID_BOX), (_open,), _close),
}


@pytest.mark.parametrize("skill", list(CASES))
def test_a_skill_run_twice_from_the_same_state_gives_a_bit_identical_trajectory(skill):
    build, before, run = CASES[skill]
    workbench = build()
    trajectories = []
    for run_index in range(2):
        if run_index:
            workbench.reset()
            if skill in ("write", "erase"):
                hold_tools(workbench)
        for step in before:
            assert step(workbench.arms).done
        trajectory = record_trajectory(workbench)
        result = run(workbench.arms)
        assert result.done, result.result.reason
        trajectories.append(np.array(trajectory))
    first, second = trajectories
    assert first.shape == second.shape and first.shape[0] > 50
    assert np.array_equal(first, second)
