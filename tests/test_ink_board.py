"""scenes.ink_board.InkBoard: a tip contact inks the pixels within the tip's reach."""

import mujoco
import numpy as np

from scenes.ink_board import PIXEL_SIZE, TIP_RADIUS, BoardSpec, InkBoard
from tests.arm_helpers import board_scene


def test_a_tip_contact_inks_exactly_the_pixels_within_reach_over_the_whole_grid() -> None:
    workbench = board_scene(BoardSpec(columns=4, rows=2))
    model, data = workbench.model, workbench.data
    mujoco.mj_step(model, data, nstep=5)
    assert data.ncon > 0
    board = workbench.mechanism(InkBoard)
    centres = board._pixel_centres
    reach = max(TIP_RADIUS, PIXEL_SIZE / 2)
    contact = data.contact
    contact.geom1[0], contact.geom2[0] = board._board, board._tip
    contact.geom1[1:], contact.geom2[1:] = -1, -1
    rng = np.random.default_rng(0)
    low, high = centres.min(axis=(0, 1)) - 0.01, centres.max(axis=(0, 1)) + 0.01
    for index in range(300):
        position = rng.uniform(low, high)
        if index % 3 == 0:  # at the reach of a pixel centre
            row, column = rng.integers(centres.shape[0]), rng.integers(centres.shape[1])
            position = centres[row, column] + (0.0, reach, 0.0)
        contact.pos[0] = position
        expected = board.ink | (np.linalg.norm(centres - position, axis=-1) <= reach)
        board.update(data)
        assert np.array_equal(board.ink, expected)
        if index % 20 == 0:
            board.reset()
    assert board.ink.any()
