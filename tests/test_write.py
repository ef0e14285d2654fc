import numpy as np
import pytest

from scenes.ink_board import (
    ERASER_TOOL_LENGTH,
    MARKER_TOOL_LENGTH,
    TIP_RADIUS,
    BoardSpec,
    InkBoard,
)
from scenes.workbench import make_workbench
from skills.arm.park import park
from skills.arm.result import ArmFailure
from skills.arm.write import BoardCell, erase, write
from skills.errors import SkillParameterError
from tests.arm_helpers import board_scene


@pytest.fixture(scope="module")
def workbench():
    return board_scene()


def _cell(board, column, row):
    spec = board.spec
    return BoardCell(spec.cell_centre(column, row), spec.cell_width / 2, spec.cell_height / 2)


def test_writing_leaves_ink_only_in_the_written_cell(workbench):
    board = workbench.mechanism(InkBoard)
    result = write(workbench.arms, "right", _cell(board, 1, 0), "1", MARKER_TOOL_LENGTH)
    assert result.done, result.result.reason
    assert result.result.sim_seconds <= 4.0
    assert board.cell_ink(1, 0).sum() >= 6
    assert board.ink.sum() == board.cell_ink(1, 0).sum()


def test_a_zero_is_a_closed_loop_of_ink(workbench):
    board = workbench.mechanism(InkBoard)
    result = write(workbench.arms, "right", _cell(board, 0, 1), "0", MARKER_TOOL_LENGTH)
    assert result.done, result.result.reason
    ink = board.cell_ink(0, 1)
    rows = np.flatnonzero(ink.any(axis=1))
    middle = ink[(rows[0] + rows[-1]) // 2]
    assert (
        middle.sum() >= 2
        and not middle[np.flatnonzero(middle)[0] + 1 : np.flatnonzero(middle)[-1]].all()
    )


def test_the_ink_follows_the_tip_after_every_physics_step(workbench, monkeypatch):
    board = workbench.mechanism(InkBoard)
    inked = []
    ink_at = InkBoard._ink_at

    def record(self, position):
        inked.append(np.array(position))
        ink_at(self, position)

    monkeypatch.setattr(InkBoard, "_ink_at", record)
    assert write(workbench.arms, "right", _cell(board, 2, 0), "1", MARKER_TOOL_LENGTH).done
    steps = np.linalg.norm(np.diff(inked, axis=0), axis=1)
    # the bar is traced at up to 4 mm a control period: one contact a control period left
    # 4 mm between inked points, and a gap in the stroke wherever a bounce lost one
    assert len(inked) > 100 and steps.max() < TIP_RADIUS / 2


def test_erasing_a_cell_leaves_it_blank(workbench):
    board = workbench.mechanism(InkBoard)
    assert write(workbench.arms, "right", _cell(board, 2, 1), "carry", MARKER_TOOL_LENGTH).done
    assert park(workbench.arms, ["right"]).done
    result = erase(workbench.arms, "left", _cell(board, 2, 1), ERASER_TOOL_LENGTH)
    assert result.done, result.result.reason
    assert board.cell_ink(2, 1).sum() == 0


def test_an_unknown_symbol_is_a_parameter_error(workbench):
    board = workbench.mechanism(InkBoard)
    with pytest.raises(SkillParameterError):
        write(workbench.arms, "right", _cell(board, 0, 0), "2", MARKER_TOOL_LENGTH)


def test_writing_with_an_empty_hand_is_refused():
    workbench = make_workbench(table=False, board=BoardSpec(columns=1, rows=1))
    board = workbench.mechanism(InkBoard)
    result = write(workbench.arms, "right", _cell(board, 0, 0), "1", MARKER_TOOL_LENGTH)
    assert result.failure is ArmFailure.NOT_HOLDING
