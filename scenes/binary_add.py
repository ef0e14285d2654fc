"""The MuJoCo scene of a binary-addition instance (seed 5.5): a whiteboard and a marker.

The robot stands facing a whiteboard (:mod:`scenes.ink_board`) with the problem printed on
it, right-aligned: one cell column per digit of the sum plus one left of it, four cell rows
(top to bottom: carry marks, the upper addend, the lower addend, the result). The addends
are printed at the sum's length; the carry and result rows start blank. Two cyan fiducials
above the grid let the robot locate the board (:mod:`perception.board`).

The robot holds the marker in its right hand and the eraser in its left. Both tools are
put between the open fingers at every reset and gripped by really closing the fingers
(:meth:`scenes.workbench.Workbench.hold_tool`; the GraspAssist then holds them while both
fingertips touch): the seed's task begins with the marker in the hand, and fetching it is
not part of the task. A reset starts the scene afresh (``mj_resetData``) and prints a
fresh sheet: the ink state is written once, like every pose at a reset.

Between actions the right hand *points at* its column: the marker, level and aimed at the
board, rests ``REST_STANDOFF`` in front of the board and ``REST_DROP`` below the result
cell's centre, under every line of sight from the head camera to the cells, so it never
hides a cell.

Symbolic column ``c`` (``0`` the least significant digit, on the right) is board column
``width - c`` (board columns count from the left).
"""

from __future__ import annotations

import mujoco
import numpy as np

from robot_model.home import ROBOT_PREFIX
from scenes.ink_board import (
    ERASER_GRIP_DEPTH,
    ERASER_HALF_SIZE,
    ERASER_TOOL_LENGTH,
    MARKER_GRIP_DEPTH,
    MARKER_HALF_WIDTH,
    MARKER_TOOL_LENGTH,
    PIXEL_SIZE,
    BoardSpec,
    InkBoard,
)
from scenes.workbench import (
    ROBOT_POSITION,
    Workbench,
    add_video_camera,
    build_workbench_mjcf,
    ready_posture,
)
from skills.arm.ik import SIDES, ArmKinematics, HandTarget, hand_rotation
from worlds.binary_add import BinaryAddConfig

CELL_WIDTH = 0.04
"""Width of a board cell, metres."""
CELL_HEIGHT = 0.05
"""Height of a board cell, metres."""
RIGHT_COLUMN_Y = -0.12
"""Base-frame y of the least significant column's centre at reset, metres."""
LEFT_REACH_Y = 0.16
"""Base-frame y of the left-most column centre the marker hand reaches from its stance, m."""
REACH_DIGITS = round((LEFT_REACH_Y - RIGHT_COLUMN_Y) / CELL_WIDTH)
"""Widest sum the marker hand works on from one stance (7: it rests at every column from
the least significant one to the one left of the sum; addends of up to 6 bits)."""
STANCE_STEP = REACH_DIGITS - 1
"""Columns between neighbouring stances along the board (6): stance ``k`` stands where
stance 0 stood relative to column ``k * STANCE_STEP``, so neighbouring stances share a
column."""
STANCE_CELL = (BoardSpec.surface_x, RIGHT_COLUMN_Y)
"""Base-frame ``(x, y)`` of the result cell of column ``k * STANCE_STEP`` when the base
stands at stance ``k``, metres (at stance 0, the one it starts at, the least significant
column's)."""
MAX_SUM_DIGITS = 12
"""Most digits of a sum the board holds (13 columns, 0.52 m: the head camera sees every
cell and both fiducials from each stance; addends of up to 11 bits)."""
CARRY_ROW, ADDEND1_ROW, ADDEND2_ROW, RESULT_ROW = range(4)
"""The board's rows, top to bottom."""
REST_STANDOFF = 0.06
"""Distance of the resting marker tip in front of the board, metres."""
REST_DROP = 0.07
"""Height of the resting marker tip below the result cell's centre, metres."""
ERASER_UP_STANDOFF = 0.1
"""Distance of the raised eraser's pad in front of the board, metres."""
BOARD_NORMAL = np.array([1.0, 0.0, 0.0])
"""The board's normal (into it) in the base frame at reset."""
VIDEO_CAMERA = "board_view"
"""The scene camera of videos: behind the robot's left shoulder, looking past its head at
the board and the marker hand."""
MARKER_SIDE, ERASER_SIDE = SIDES[1], SIDES[0]
"""The marker is in the right hand, the eraser in the left."""

_ZERO = (
    "........",
    "..####..",
    ".##..##.",
    ".#....#.",
    ".#....#.",
    ".#....#.",
    ".#....#.",
    ".##..##.",
    "..####..",
    "........",
)
_ONE = tuple("...#...." if 0 < row < 9 else "........" for row in range(10))
PRINTED_GLYPHS: dict[str, np.ndarray] = {
    digit: np.array([[char == "#" for char in row] for row in glyph])
    for digit, glyph in (("0", _ZERO), ("1", _ONE))
}
"""Ink pixels of a printed digit, (10, 8) per 4 x 5 cm cell."""


def board_spec(width: int) -> BoardSpec:
    """Return the board of a sum of ``width`` digits (``width + 1`` columns, 4 rows)."""
    columns = width + 1
    return BoardSpec(
        left_y=RIGHT_COLUMN_Y + (columns - 0.5) * CELL_WIDTH,
        cell_width=CELL_WIDTH,
        cell_height=CELL_HEIGHT,
        columns=columns,
        rows=4,
    )


def printed_ink(spec: BoardSpec, config: BinaryAddConfig) -> np.ndarray:
    """Return the ink of a fresh sheet: ``config``'s addends printed, all else blank."""
    ink = np.zeros(spec.pixel_shape, dtype=bool)
    height, width = round(spec.cell_height / PIXEL_SIZE), round(spec.cell_width / PIXEL_SIZE)
    for row, addend in ((ADDEND1_ROW, config.addend1), (ADDEND2_ROW, config.addend2)):
        for index, digit in enumerate(addend):
            column = spec.columns - config.width + index  # right-aligned, column 0 left empty
            ink[row * height : (row + 1) * height, column * width : (column + 1) * width] = (
                PRINTED_GLYPHS[digit]
            )
    return ink


def stance_reaches(stance: int, column: int, width: int) -> bool:
    """Whether the marker hand works at symbolic ``column`` of a ``width``-digit sum from
    ``stance``: it writes at ``REACH_DIGITS`` columns (and the carry cell left of the last),
    and rests at the column left of the sum one further."""
    first = stance * STANCE_STEP
    last = first + REACH_DIGITS - 1 + (1 if column == width else 0)
    return first <= column <= last


def stance_for(column: int, width: int, current: int) -> int:
    """The stance from which the hand works at ``column``: ``current`` if it reaches it,
    else the nearest one that does."""
    stances = [k for k in range(width // STANCE_STEP + 1) if stance_reaches(k, column, width)]
    return min(stances, key=lambda k: abs(k - current))


def head_pan(width: int, stance: int) -> float:
    """The head pan (radians, + to the left) at ``stance`` before a ``width``-digit sum:
    straight ahead while the sum is within one stance's reach, else towards the board's
    middle, so the head camera sees every cell and both fiducials."""
    if width <= REACH_DIGITS:
        return 0.0
    spec = board_spec(width)
    middle = (spec.left_y + RIGHT_COLUMN_Y) / 2 - stance * STANCE_STEP * CELL_WIDTH
    return float(np.arctan2(middle, spec.surface_x))


def resting_target(cell_centre: np.ndarray, normal: np.ndarray) -> HandTarget:
    """Return the marker hand's resting pose for the column of a result cell (base frame).

    Args:
        cell_centre: Centre of the column's result cell on the board, shape (3,), metres.
        normal: Unit horizontal vector into the board, shape (3,).
    """
    right = np.cross(normal, np.array([0.0, 0.0, 1.0]))
    tip = cell_centre - REST_STANDOFF * normal - np.array([0.0, 0.0, REST_DROP])
    return HandTarget(tip - MARKER_TOOL_LENGTH * normal, hand_rotation(normal, right))


class BinaryAddScene:
    """The compiled whiteboard scene of sums of one width, with the robot and its tools.

    Args:
        width: Digits of the sum (result cells).
    """

    def __init__(self, width: int) -> None:
        if width < 1:
            raise ValueError(f"a sum has at least one digit, got width {width}")
        self.width = width
        self.spec = board_spec(width)
        spec = self.spec
        arena = build_workbench_mjcf(table=False, board=spec)
        add_video_camera(
            arena.worldbody,
            VIDEO_CAMERA,
            (-0.1, spec.left_y + 0.75, 1.3),
            (spec.surface_x, (spec.left_y + RIGHT_COLUMN_Y) / 2 - 0.05, spec.top_z - 0.17),
            fovy=34.0,
        )
        self.workbench = Workbench(
            arena,
            (lambda model, render: InkBoard(model, spec, ROBOT_POSITION, render),),
            self._posture,
        )
        self.board: InkBoard = self.workbench.mechanism(InkBoard)
        reach = board_spec(min(width, REACH_DIGITS))  # the part of the board one stance works on
        middle = 0.5 * (reach.cell_centre(0, RESULT_ROW) + reach.cell_centre(reach.columns - 1, 0))
        up = middle - (ERASER_UP_STANDOFF + ERASER_TOOL_LENGTH) * BOARD_NORMAL
        right = np.cross(BOARD_NORMAL, np.array([0.0, 0.0, 1.0]))
        arms = self.workbench.arms
        self.eraser_up = arms.solve(
            {ERASER_SIDE: HandTarget(up, hand_rotation(BOARD_NORMAL, right))},
            seed=arms.nominal_posture,
        )
        """Joint positions (14,) with the eraser raised to face the middle of the board's part
        a stance works on (the wipes' inverse kinematics starts from there; from the low
        ready posture it misses the board's right end)."""

    @property
    def model(self):
        """The compiled model."""
        return self.workbench.model

    @property
    def data(self):
        """The simulation state."""
        return self.workbench.data

    @property
    def render_model(self) -> mujoco.MjModel:
        """The model cameras and videos draw (the physics model with the ink pixels)."""
        return self.workbench.render_model

    def render_data(self, data: mujoco.MjData | None = None) -> mujoco.MjData:
        """Return the data of :attr:`render_model` showing ``data`` (the scene's own unless
        given)."""
        return self.workbench.render_data(data)

    def _posture(self, kinematics: ArmKinematics) -> np.ndarray:
        """The nominal posture: the workbench's ready posture (the eraser hand's), with the
        marker resting at column 0."""
        ready = ready_posture(kinematics)
        column = self.spec.columns - 1
        rest = resting_target(self.spec.cell_centre(column, RESULT_ROW), BOARD_NORMAL)
        posture = kinematics.solve({MARKER_SIDE: rest}, ready)
        eraser_arm = slice(0, 7) if SIDES[0] == ERASER_SIDE else slice(7, 14)
        posture[eraser_arm] = ready[eraser_arm]
        return posture

    def reset(self, config: BinaryAddConfig) -> None:
        """Start afresh: robot at its nominal posture, tools gripped, a fresh sheet printed.

        Raises:
            ValueError: If ``config`` is not a start of this width.
        """
        if config.width != self.width:
            raise ValueError(f"a scene of width {self.width} cannot hold a sum of {config.width}")
        workbench = self.workbench
        workbench.reset()
        pan = head_pan(self.width, 0)
        if pan:  # a wide board: the head looks at its middle
            model, data = self.model, workbench.data
            data.qpos[model.joint(f"{ROBOT_PREFIX}head_pan").qposadr[0]] = pan
            data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_pan").id] = pan
        self.board.set_ink(printed_ink(self.spec, config))
        workbench.hold_tool("marker", MARKER_SIDE, MARKER_GRIP_DEPTH, MARKER_HALF_WIDTH)
        workbench.hold_tool("eraser", ERASER_SIDE, ERASER_GRIP_DEPTH, ERASER_HALF_SIZE[1])

    @property
    def base_body(self) -> str:
        """Name of the robot's base body."""
        return ROBOT_PREFIX + "base"
