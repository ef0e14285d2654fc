"""The binary-addition world acted out by the robot with a marker on a whiteboard (5.5).

A :class:`BinaryAddStage` keeps one compiled :class:`~scenes.binary_add.BinaryAddScene`
per sum width and maps the world's actions onto arm and base skills:

* ``L`` / ``R``: the marker hand moves to rest at the next column to the left / right; if
  the base's stance does not reach that column (sums wider than
  :data:`~scenes.binary_add.REACH_DIGITS`), the base first drives along the board to one
  that does (:mod:`scenes.row_stance`), its target computed from the board seen;
* ``W0``, ``W1`` (and ``W0.s``, ``W1.q``, ... of the compound variant): the digit is written
  into the result cell under the hand (a different digit there is wiped first with the
  eraser in the left hand); ``W0C`` / ``W1C`` then also make a carry mark above the next
  column to the left unless one is there.

Every action first looks at the board (:meth:`BinaryAddStage.perceive`), and an action the
world calls illegal is refused from what was seen, with a :class:`Refusal` reason: ``L``
or a write where no addend digits are printed under the hand (left of the sum), ``R`` at
the board's right-most column, a write whose digit and carry mark are already there.

Perception uses only the head camera (cells read by :mod:`perception.ink`, the board
located by its fiducials, :mod:`perception.board`), the head encoders (the camera's pose)
and the arm encoders (where the marker tip points, by the robot's forward kinematics).
"""

from __future__ import annotations

import enum
from collections.abc import Callable

import mujoco
import numpy as np

from perception.camera import CameraRenderer
from perception.errors import FeatureNotSeenError
from perception.ink import BoardView, InkReader, InkSymbol
from robot_model.home import ROBOT_PREFIX
from scenes.binary_add import (
    ADDEND1_ROW,
    ADDEND2_ROW,
    CARRY_ROW,
    CELL_WIDTH,
    ERASER_SIDE,
    MARKER_SIDE,
    MAX_SUM_DIGITS,
    RESULT_ROW,
    STANCE_CELL,
    STANCE_STEP,
    VIDEO_CAMERA,
    BinaryAddScene,
    head_pan,
    resting_target,
    stance_for,
)
from scenes.errors import BeyondSceneError, NoFocusActionsError
from scenes.ink_board import ERASER_TOOL_LENGTH, MARKER_TOOL_LENGTH
from scenes.row_stance import drive_to_stance, stance_in_odometry
from scenes.stage import Percept
from skills.arm.ik import SIDES
from skills.arm.motion import MovePhase, run_phases
from skills.arm.park import park
from skills.arm.result import ArmFailure, ArmResult
from skills.arm.write import BoardCell, erase, write
from skills.base.mobile_base import MobileBase, make_mobile_base
from skills.errors import UnreachableTargetError
from skills.result import SkillResult, SkillStatus, refused_as
from worlds.binary_add import BinaryAdd, BinaryAddConfig, add_info

PERCEPTION_IMAGE_SIZE = (480, 360)
"""Width and height of the head camera's perception image, pixels."""
MOVE_BUDGET = 3.0
"""Simulated-time budget of moving the marker hand to a column, seconds."""
COLUMN_TOLERANCE = 0.3
"""Largest distance of the marker tip from a column's centre line, in cell widths."""
STANCE_TOLERANCE = 0.25
"""Largest distance of the base from a stance along the board, in stance steps."""

_DIGITS = {InkSymbol.ZERO: "0", InkSymbol.ONE: "1"}


class Refusal(enum.Enum):
    """Why the robot refused an action, from what it saw."""

    LEFT_OF_SUM = "left of the sum"
    """No addend digits are printed under the hand: no column further left, no result cell."""
    RIGHT_END = "right end"
    """The hand is at the board's right-most column."""
    ALREADY_WRITTEN = "already written"
    """The digit (and carry mark) the action would write are on the board already."""


class BinaryAddStage:
    """The robot at the whiteboard of a binary-addition instance.

    Scenes are built once per sum width and reset for every episode (see
    :mod:`scenes.binary_add`: a reset prints a fresh sheet).
    """

    see_through: tuple[str, ...] = ()
    """Nothing is drawn translucent in videos."""
    video_cameras: tuple[str, ...] = (VIDEO_CAMERA,)
    """The camera behind the robot's left shoulder, looking at the board."""

    def __init__(self) -> None:
        self._scenes: dict[int, tuple[BinaryAddScene, InkReader]] = {}
        self._scene: BinaryAddScene | None = None
        self._reader: InkReader | None = None
        self.world: BinaryAdd | None = None
        self.observer: Callable[[mujoco.MjData], None] | None = None
        """Called after every control period of a skill (videos record through it)."""
        self.margins: dict[str, float] = {}
        """The recogniser's smallest margin per symbol read (``"0"``, ``"carry"``, ...)."""
        self._last_look: tuple[tuple[int, float], tuple[BoardView, dict[str, object]]] | None
        self._last_look = None
        self._base: MobileBase | None = None
        self.base_moves = 0
        """Drives of the base along the board to another stance since the stage was made."""

    @property
    def scene(self) -> BinaryAddScene:
        """The scene of the current instance."""
        return self._scene

    def close(self) -> None:
        """Free the renderers."""
        for _, reader in self._scenes.values():
            reader.renderer.close()
        self._scenes.clear()

    def check(self, world: BinaryAdd) -> None:
        """Check that the board holds ``world``'s sum (the head camera sees it whole).

        Raises:
            BeyondSceneError: If the sum has more than :data:`MAX_SUM_DIGITS` digits.
        """
        digits = len(world.sum_digits)
        if digits > MAX_SUM_DIGITS:
            raise BeyondSceneError(
                f"binary_add sums of {digits} digits ({world.bits}-bit addends) are beyond "
                f"the MuJoCo whiteboard (the head camera sees {MAX_SUM_DIGITS + 1} columns "
                f"whole from each stance); valid: sums of 1 to {MAX_SUM_DIGITS} digits"
            )

    def reset(self, world: BinaryAdd) -> None:
        """Set the board of ``world`` up with a fresh sheet and the robot ready.

        Raises:
            BeyondSceneError: If the sum is wider than the board holds.
        """
        self.check(world)
        start = world.start()
        if start.width not in self._scenes:
            scene = BinaryAddScene(start.width)
            renderer = CameraRenderer(scene.render_model, *PERCEPTION_IMAGE_SIZE)
            reader = InkReader(
                renderer, ROBOT_PREFIX + "head_rgbd", scene.base_body, scene.spec.form()
            )
            self._scenes[start.width] = (scene, reader)
        self._scene, self._reader = self._scenes[start.width]
        self._scene.reset(start)
        self._scene.workbench.arms.runner.observer = self._observe
        model, data = self._scene.model, self._scene.data
        self._base = make_mobile_base(model, data, (0, 0), 0.0, 90.0, observer=self._observe)
        self.world = world
        self._last_look = None

    def _observe(self, data: mujoco.MjData) -> None:
        if self.observer is not None:
            self.observer(data)

    # ------------------------------------------------------------- perception
    def _look(self) -> tuple[BoardView, dict[str, object]]:
        """Look at the board: every cell read, the hand's column from the arm encoders.

        A look is kept until the simulation moves on (the check after an action and the
        next action's look see the same moment).
        """
        data = self.scene.data
        if self._last_look is not None and self._last_look[0] == (id(data), data.time):
            return self._last_look[1]
        look = self._look_now()
        self._last_look = ((id(data), data.time), look)
        return look

    def _look_now(self) -> tuple[BoardView, dict[str, object]]:
        view = self._reader.look(self.scene.render_data())
        form = view.board.form
        cells = [(column, row) for column in range(form.columns) for row in range(4)]
        readings = dict(zip(cells, view.read(cells), strict=True))
        for reading in readings.values():
            symbol = reading.symbol.value
            self.margins[symbol] = min(self.margins.get(symbol, 1.0), reading.margin)
        symbols = {cell: reading.symbol for cell, reading in readings.items()}
        arms = self.scene.workbench.arms
        position, rotation = arms.kinematics.hand_pose(MARKER_SIDE, arms.io.joint_positions())
        tip = position + MARKER_TOOL_LENGTH * rotation[:, 2]
        board_column = view.board.column_at(tip)
        if abs(board_column - round(board_column)) > COLUMN_TOLERANCE or not (
            0 <= round(board_column) < form.columns
        ):
            raise FeatureNotSeenError(f"the marker points between columns ({board_column:.2f})")
        hand = form.columns - 1 - round(board_column)
        return view, {"symbols": symbols, "hand": hand, "columns": form.columns}

    def _board(self) -> tuple[BoardView, BinaryAddConfig]:
        view, seen = self._look()
        symbols, columns = seen["symbols"], seen["columns"]

        def cell(column: int, row: int) -> InkSymbol:  # symbolic column -> board cell
            return symbols[(columns - 1 - column, row)]

        printed = [
            (cell(column, ADDEND1_ROW), cell(column, ADDEND2_ROW)) for column in range(columns)
        ]
        width = sum(upper is not InkSymbol.BLANK for upper, _ in printed)
        if any(
            (upper in _DIGITS) != (column < width) or (lower in _DIGITS) != (column < width)
            for column, (upper, lower) in enumerate(printed)
        ):
            raise FeatureNotSeenError(f"the printed addends do not read as digits: {printed}")
        result = []
        for column in range(width):
            symbol = cell(column, RESULT_ROW)
            if symbol not in (*_DIGITS, InkSymbol.BLANK):
                raise FeatureNotSeenError(f"a {symbol.value} in the result cell of {column}")
            result.append(_DIGITS.get(symbol))
        carries = tuple(cell(column, CARRY_ROW) is InkSymbol.CARRY for column in range(width + 1))
        config = BinaryAddConfig(
            addend1="".join(_DIGITS[upper] for upper, _ in reversed(printed[:width])),
            addend2="".join(_DIGITS[lower] for _, lower in reversed(printed[:width])),
            result=tuple(result),
            hand=seen["hand"],
            carries=carries,
        )
        return view, config

    def perceive(self) -> Percept[BinaryAddConfig]:
        """Return the perceived configuration, quantities and features."""
        _, config = self._board()
        return self._percept(config)

    def expected(self, config: BinaryAddConfig) -> Percept[BinaryAddConfig]:
        """Return what the robot should perceive in ``config``, shaped as :meth:`perceive`."""
        return self._percept(config)

    def _percept(self, config: BinaryAddConfig) -> Percept[BinaryAddConfig]:
        """The quantities and features of a configuration, by the world's feature function."""
        hand = config.hand
        written = hand < config.width and config.result[hand] is not None
        digits = config.digits(hand)
        carry = config.carries[hand]
        info = add_info(written, digits)
        quantities = {
            "hand column": hand,
            "result cell written": written,
            "column digits": digits,
            "carry mark": carry,
            "result line": "".join(digit or " " for digit in reversed(config.result)),
            "carry marks": "".join("c" if mark else " " for mark in reversed(config.carries)),
        }
        features = (info,) if self.world.variant == "compound" else (info, carry)
        return Percept(config, quantities, features)

    # ---------------------------------------------------------------- actions
    def focus(self, action: str) -> SkillResult:
        """binary_add has no focus actions (the focus pointer is the hand).

        Raises:
            NoFocusActionsError: Always.
        """
        raise NoFocusActionsError(f"binary_add has no focus action {action!r}")

    def act(self, action: str) -> SkillResult:
        """Look at the board, then move, write, erase, or refuse (see the module doc).

        Besides the world's actions it does the reversal actions of the reversing learner:
        ``E`` wipes the result cell under the hand, ``EC`` the carry mark above the next
        column to the left, and ``MC`` makes that mark.
        """
        view, config = self._board()
        hand = config.hand
        if action in ("L", "R"):
            if action == "L" and hand >= config.width:
                return refused_as(Refusal.LEFT_OF_SUM, "no addend digits under the hand")
            if action == "R" and hand == 0:
                return refused_as(Refusal.RIGHT_END, "no board column right of the hand")
            column = hand + (1 if action == "L" else -1)
            current = self._stance(view)
            stance = stance_for(column, config.width, current)
            if stance == current:
                return self._rest(view, column).result
            return _in_sequence(  # the base moves along the board first, then looks again
                [
                    lambda: ArmResult(self._move_base(view, stance, config.width)),
                    lambda: self._rest(self._reader.look(self.scene.render_data()), column),
                ]
            )
        if hand >= config.width:
            return refused_as(Refusal.LEFT_OF_SUM, "no result cell under the hand")
        result_cell = self._cell(view, hand, RESULT_ROW)
        carry_cell = self._cell(view, hand + 1, CARRY_ROW)
        digit = action[1] if action.startswith("W") else None
        wanted = {  # what the result cell and the carry cell should hold afterwards
            "E": (None, config.carries[hand + 1]),
            "EC": (config.result[hand], False),
            "MC": (config.result[hand], True),
        }.get(action, (digit, config.carries[hand + 1] or action in ("W0C", "W1C")))
        steps: list[Callable[[], ArmResult]] = []
        if config.result[hand] not in (None, wanted[0]):
            steps += self._wipe(view, hand, result_cell)
        if config.carries[hand + 1] and not wanted[1]:
            steps += self._wipe(view, hand, carry_cell)
        if wanted[0] is not None and config.result[hand] != wanted[0]:
            steps.append(lambda: self._write(result_cell, wanted[0]))
        if wanted[1] and not config.carries[hand + 1]:
            steps.append(lambda: self._write(carry_cell, "carry"))
        if not steps:
            return refused_as(Refusal.ALREADY_WRITTEN, f"{action}: the board shows it already")
        steps.append(lambda: self._rest(view, hand))
        return _in_sequence(steps)

    def _write(self, cell: BoardCell, symbol: str) -> ArmResult:
        return write(self._arms, MARKER_SIDE, cell, symbol, MARKER_TOOL_LENGTH)

    def _wipe(self, view: BoardView, hand: int, cell: BoardCell) -> list[Callable[[], ArmResult]]:
        """The steps that wipe ``cell`` with the eraser, the marker hand kept out of its
        way (resting at column 0, the nominal posture) and back at ``hand`` after."""
        return [
            lambda: park(self._arms, [MARKER_SIDE]),
            lambda: self._raise_eraser(),
            lambda: erase(self._arms, ERASER_SIDE, cell, ERASER_TOOL_LENGTH),
            lambda: park(self._arms, [ERASER_SIDE]),
            lambda: self._rest(view, hand),
        ]

    def _raise_eraser(self) -> ArmResult:
        """Raise the eraser to face the middle of the board (``BinaryAddScene.eraser_up``)."""
        target = np.array(self._arms.reference)
        arm = slice(0, 7) if SIDES[0] == ERASER_SIDE else slice(7, 14)
        target[arm] = self.scene.eraser_up[arm]
        return run_phases(self._arms, [MovePhase(target, holding=(ERASER_SIDE,))], MOVE_BUDGET)

    @property
    def _arms(self):
        return self.scene.workbench.arms

    def _cell(self, view: BoardView, column: int, row: int) -> BoardCell:
        """The board cell of symbolic ``column``, located in the base frame."""
        board = view.board
        centre = board.cell_centre(board.form.columns - 1 - column, row)
        form = board.form
        return BoardCell(centre, form.cell_width / 2, form.cell_height / 2, board.normal)

    @staticmethod
    def _stance(view: BoardView) -> int:
        """The stance the base stands at, from where the board's least significant column
        is seen (``STANCE_CELL`` at stance 0, one ``STANCE_STEP`` of columns further right
        per stance).

        Raises:
            FeatureNotSeenError: If the base stands between stances.
        """
        board = view.board
        seen = board.cell_centre(board.form.columns - 1, RESULT_ROW)
        stance = (STANCE_CELL[1] - float(seen[1])) / (STANCE_STEP * CELL_WIDTH)
        if abs(stance - round(stance)) > STANCE_TOLERANCE:
            raise FeatureNotSeenError(f"the base stands between stances ({stance:.2f})")
        return round(stance)

    def _move_base(self, view: BoardView, stance: int, width: int) -> SkillResult:
        """Drive the base along the board to ``stance``, computed from the board seen in
        ``view`` (its column ``stance * STANCE_STEP`` comes to ``STANCE_CELL``, the base
        facing the board's normal); the head turns to the board's middle meanwhile."""
        board = view.board
        cell = board.cell_centre(board.form.columns - 1 - stance * STANCE_STEP, RESULT_ROW)
        heading = float(np.arctan2(board.normal[1], board.normal[0]))
        rotation = np.array(
            [[np.cos(heading), -np.sin(heading)], [np.sin(heading), np.cos(heading)]]
        )
        odometry = self._base.odometry
        odometry.update()  # the arms' motions since the last drive
        target = stance_in_odometry(odometry, cell[:2] - rotation @ STANCE_CELL, heading)
        model = self.scene.model
        self.scene.data.ctrl[model.actuator(f"{ROBOT_PREFIX}head_pan").id] = head_pan(width, stance)
        self.base_moves += 1
        return drive_to_stance(self._base, target)

    def _rest(self, view: BoardView, column: int) -> ArmResult:
        """Move the marker hand to rest at ``column`` (a joint move, the marker held)."""
        cell = self._cell(view, column, RESULT_ROW)
        target = resting_target(cell.centre, cell.normal)
        try:
            q = self._arms.solve({MARKER_SIDE: target})
        except UnreachableTargetError as error:
            return ArmResult(
                SkillResult(SkillStatus.FAILED, str(error), 0.0, 0), ArmFailure.UNREACHABLE
            )
        return run_phases(self._arms, [MovePhase(q, holding=(MARKER_SIDE,))], MOVE_BUDGET)


def _in_sequence(steps: list[Callable[[], ArmResult]]) -> SkillResult:
    """Run arm skills one after the other; the first that is not done fails the action
    (the robot decided to act on what it saw, so a refusal here is a broken skill)."""
    seconds, count = 0.0, 0
    for index, step in enumerate(steps):
        result = step().result
        seconds += result.sim_seconds
        count += result.steps
        if not result.done:
            reason = f"step {index + 1} of {len(steps)} {result.status.value}: {result.reason}"
            return SkillResult(SkillStatus.FAILED, reason, seconds, count)
    return SkillResult(SkillStatus.DONE, "", seconds, count)
