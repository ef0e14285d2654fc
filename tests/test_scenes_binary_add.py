"""The whiteboard scene of binary_add: the printed sheet, the board's geometry, the tools."""

import numpy as np
import pytest

from perception.board import BoardForm
from perception.camera import CameraRenderer
from perception.ink import InkReader, InkSymbol
from robot_model.home import ROBOT_PREFIX
from scenes import binary_add
from scenes.binary_add import (
    ADDEND1_ROW,
    ADDEND2_ROW,
    RESULT_ROW,
    RIGHT_COLUMN_Y,
    BinaryAddScene,
    board_spec,
)
from skills.arm.motion import holds
from worlds.binary_add import BinaryAdd


@pytest.fixture(scope="module")
def scene():
    return BinaryAddScene(3)


def test_the_board_has_a_column_per_digit_of_the_sum_and_one_left_of_it():
    spec = board_spec(3)
    assert (spec.columns, spec.rows) == (4, 4)
    assert spec.cell_centre(3, RESULT_ROW)[1] == pytest.approx(RIGHT_COLUMN_Y)
    assert spec.form() == BoardForm(spec.cell_width, spec.cell_height, 4, 4, 0.025)


def test_a_reset_prints_the_addends_right_aligned_and_grips_both_tools(scene):
    scene.reset(BinaryAdd("11", "01").start())  # 3 + 1 = 100: addends shown as 011, 001
    renderer = CameraRenderer(scene.render_model, 480, 360)
    reader = InkReader(renderer, ROBOT_PREFIX + "head_rgbd", scene.base_body, scene.spec.form())
    view = reader.look(scene.render_data())
    cells = [(column, row) for row in (ADDEND1_ROW, ADDEND2_ROW, RESULT_ROW) for column in range(4)]
    symbols = "".join(
        {InkSymbol.ZERO: "0", InkSymbol.ONE: "1", InkSymbol.BLANK: "."}[reading.symbol]
        for reading in view.read(cells)
    )
    renderer.close()
    assert symbols == ".011" + ".001" + "...."
    np.testing.assert_allclose(view.board.normal, [1.0, 0.0, 0.0], atol=0.01)
    assert holds(scene.workbench.arms, "right") and holds(scene.workbench.arms, "left")


def test_a_scene_refuses_a_sum_of_another_width(scene):
    with pytest.raises(ValueError, match="width 3"):
        scene.reset(BinaryAdd("1", "1").start())


def test_a_stance_reaches_seven_columns_and_the_one_left_of_the_sum():
    assert [binary_add.stance_reaches(0, column, 7) for column in range(9)] == [True] * 8 + [False]
    assert not binary_add.stance_reaches(0, 7, 12)  # its carry cell is out of reach
    assert [binary_add.stance_reaches(1, column, 12) for column in (5, 6, 12)] == [
        False,
        True,
        True,
    ]


def test_the_base_moves_only_when_its_stance_does_not_reach_the_column():
    assert binary_add.stance_for(6, 12, 1) == 1  # the stances share column 6
    assert binary_add.stance_for(5, 12, 1) == 0
    assert binary_add.stance_for(7, 12, 0) == 1
    assert binary_add.stance_for(7, 7, 0) == 0


def test_the_head_looks_at_the_middle_of_a_board_wider_than_one_stance():
    assert binary_add.head_pan(7, 0) == 0.0
    assert binary_add.head_pan(12, 0) > 0.0 > binary_add.head_pan(12, 1)
