"""The ink recogniser, on synthetic patches and on the rendered board seen by the head camera.

The board test draws the symbols into the ink mechanism's pixels directly (the scene's state,
not the robot's writing, is under test here); the robot's writing is read back in
``benchmarks/arm_skills_acceptance.py``.
"""

import cv2
import numpy as np
import pytest

from perception.camera import CameraRenderer, Intrinsics
from perception.ink import CELL_PIXELS, InkReader, InkSymbol, classify_patch, project_points
from scenes.ink_board import PIXEL_SIZE, BoardSpec, InkBoard
from scenes.workbench import ROBOT_PREFIX, make_workbench

SHAPES = {
    "0": np.array(
        [
            [0, 0, 0, 0, 0, 0, 0, 0],
            [0, 0, 1, 1, 1, 1, 0, 0],
            [0, 1, 1, 0, 0, 1, 1, 0],
            [0, 1, 0, 0, 0, 0, 1, 0],
            [0, 1, 0, 0, 0, 0, 1, 0],
            [0, 1, 0, 0, 0, 0, 1, 0],
            [0, 1, 0, 0, 0, 0, 1, 0],
            [0, 1, 1, 0, 0, 1, 1, 0],
            [0, 0, 1, 1, 1, 1, 0, 0],
            [0, 0, 0, 0, 0, 0, 0, 0],
        ],
        bool,
    ),
    "1": np.zeros((10, 8), bool),
    "carry": np.zeros((10, 8), bool),
    "blank": np.zeros((10, 8), bool),
}
SHAPES["1"][1:9, 3] = True
SHAPES["carry"][5, 1:7] = True


def _patch(shape: np.ndarray) -> np.ndarray:
    grey = np.where(shape, 20, 245).astype(np.uint8)
    grey = cv2.resize(grey, CELL_PIXELS, interpolation=cv2.INTER_NEAREST)
    return np.repeat(grey[:, :, None], 3, axis=2)


@pytest.mark.parametrize("symbol", ["0", "1", "carry", "blank"])
def test_a_synthetic_patch_is_classified(symbol):
    assert classify_patch(_patch(SHAPES[symbol])) is InkSymbol(symbol)


def test_projecting_a_point_on_the_optical_axis_lands_on_the_image_centre():
    intrinsics = Intrinsics(100.0, 79.5, 59.5)
    pixels = project_points(np.array([[0.0, 0.0, -2.0]]), np.zeros(3), np.eye(3), intrinsics)
    assert np.allclose(pixels, [[79.5, 59.5]])


def test_the_head_camera_reads_every_cell_of_the_board():
    spec = BoardSpec(columns=4, rows=2)
    workbench = make_workbench(table=False, board=spec)
    board = workbench.mechanism(InkBoard)
    expected = {}
    height = round(spec.cell_height / PIXEL_SIZE)
    width = round(spec.cell_width / PIXEL_SIZE)
    ink = np.zeros(spec.pixel_shape, bool)
    for index, symbol in enumerate(["0", "1", "carry", "blank", "1", "0", "blank", "carry"]):
        column, row = index % spec.columns, index // spec.columns
        ink[row * height : (row + 1) * height, column * width : (column + 1) * width] = SHAPES[
            symbol
        ]
        expected[(column, row)] = symbol
    board.set_ink(ink)
    renderer = CameraRenderer(workbench.render_model, 640, 480)
    reader = InkReader(renderer, f"{ROBOT_PREFIX}head_rgbd", f"{ROBOT_PREFIX}base", spec.form())
    view = reader.look(workbench.render_data())
    readings = view.read(list(expected))
    renderer.close()
    assert [reading.symbol.value for reading in readings] == list(expected.values())
    assert min(reading.margin for reading in readings) > 0.2
    np.testing.assert_allclose(
        view.board.cell_centre(0, 0), spec.cell_centre(0, 0), atol=0.002
    )  # the board located from its fiducials, in the base frame
