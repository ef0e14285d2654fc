"""Shared helpers of the arm skill tests: small workbench scenes and trajectory recording."""

import numpy as np

from scenes.fixtures import LidBoxSpec
from scenes.ink_board import (
    ERASER_GRIP_DEPTH,
    ERASER_HALF_SIZE,
    MARKER_GRIP_DEPTH,
    MARKER_HALF_WIDTH,
    BoardSpec,
)
from scenes.workbench import (
    TABLE_HEIGHT,
    FreeObject,
    Workbench,
    block,
    make_workbench,
    tag,
)
from skills.arm.arms import Arms
from skills.arm.grasp import grasp
from skills.arm.result import ArmResult

BLOCK_AT: tuple[float, float] = (0.35, -0.18)
"""Where the test block starts on the table, base frame ``(x, y)``, metres."""

TAG_AT: tuple[float, float] = (0.35, 0.18)
"""Where the test name tag starts on the table, base frame ``(x, y)``, metres."""

BOX = FreeObject("box", (0.06, 0.1, 0.05), (0.37, 0.0, TABLE_HEIGHT + 0.05), 0.0, 0.3)
"""A box for the two-handed tests, resting on the table."""

LID_BOX = LidBoxSpec((0.40, -0.15, TABLE_HEIGHT))
"""The lidded box of the lid tests."""

BUTTON_TOP: tuple[float, float, float] = (0.36, 0.15, TABLE_HEIGHT + 0.03)
"""Top of the button's cap, base frame, metres."""


def table_scene() -> Workbench:
    """A table with one block (right hand side) and one tag (left hand side)."""
    return make_workbench((block("block", *BLOCK_AT), tag("tag", *TAG_AT)))


def board_scene(spec: BoardSpec | None = None) -> Workbench:
    """A whiteboard with the marker in the right hand and the eraser in the left."""
    workbench = make_workbench(table=False, board=spec or BoardSpec(columns=3, rows=2))
    hold_tools(workbench)
    return workbench


def hold_tools(workbench: Workbench) -> None:
    """Puts the marker in the right hand and the eraser in the left (after a reset)."""
    workbench.hold_tool("marker", "right", MARKER_GRIP_DEPTH, MARKER_HALF_WIDTH)
    workbench.hold_tool("eraser", "left", ERASER_GRIP_DEPTH, ERASER_HALF_SIZE[1])


def record_trajectory(workbench: Workbench) -> list[np.ndarray]:
    """Makes the runner record ``concatenate(qpos, qvel)`` every control period.

    Returns:
        The list the runner appends to.
    """
    trajectory: list[np.ndarray] = []
    workbench.arms.runner.observer = lambda data: trajectory.append(
        np.concatenate([data.qpos, data.qvel])
    )
    return trajectory


def grasp_block(arms: Arms) -> ArmResult:
    """Grasps the block of ``table_scene`` with the right hand."""
    return grasp(arms, "right", np.array([*BLOCK_AT, TABLE_HEIGHT + 0.02]), np.pi / 2, 0.02, 0.02)
