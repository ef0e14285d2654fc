"""Write a symbol into a cell of a vertical whiteboard with a held marker; erase a cell.

The tool (marker or eraser) is held along the fingers, its working end ``tool_length`` metres
beyond the hand site. A stroke is traced by: hovering ``HOVER`` in front of its start,
approaching along the board normal to ``PRESS_DEPTH`` behind the surface (the servos' compliance
keeps the tip pressed on the board), checking through the encoders that the hand is held back
by the board (it lags its reference along the normal), tracing the stroke's polyline, and
retracting. All IK is solved before the arm moves. Strokes are in cell coordinates ``(u, v)``
in [-1, 1]: u to the right and v up, as seen from the robot.
"""

import dataclasses

import numpy as np

from skills.arm.arms import Arms
from skills.arm.ik import HandTarget, hand_rotation, line_targets
from skills.arm.motion import CheckPhase, MovePhase, holds, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import SkillParameterError, UnreachableTargetError

HOVER: float = 0.02
"""Stand-off of the tool from the board between strokes, in metres."""

STANDOFF: float = 0.08
"""Distance of the tool from the board where it arrives and leaves, in metres."""

PRESS_DEPTH: float = 0.006
"""How far behind the board surface the tool's reference goes while tracing, in metres."""

CONTACT_LAG: float = 0.0003
"""Lag along the board normal that shows the tool touches the board, in metres."""

STROKE_SPACING: float = 0.005
"""Distance between IK waypoints along a stroke, in metres."""

TRACE_SPEED: float = 0.8
"""Fraction of the joint velocity limit used while tracing and approaching."""

WRITE_BUDGET: float = 4.0
"""Simulated-time budget of writing one symbol, in seconds."""

ERASE_BUDGET: float = 6.0
"""Simulated-time budget of erasing one cell, in seconds."""

SYMBOL_STROKES: dict[str, tuple[tuple[tuple[float, float], ...], ...]] = {
    "0": (
        tuple(
            (round(0.55 * np.sin(angle), 6), round(0.6 * np.cos(angle), 6))
            for angle in np.linspace(0.0, 2.0 * np.pi, 21)
        ),
    ),
    "1": (((0.0, 0.75), (0.0, -0.75)),),
    "carry": (((-0.6, 0.0), (0.6, 0.0)),),
}
"""Strokes of each writable symbol, polylines in cell coordinates: an oval, a vertical bar, a
horizontal dash. Each stroke is traced as one jerk-limited path."""

ERASE_STROKES: tuple[tuple[tuple[float, float], ...], ...] = (
    ((-0.4, 0.2), (-0.4, -0.2), (0.4, -0.2), (0.4, 0.2)),
)
"""The eraser's wipe over a cell of 4 x 5 cm: with its 2.4 x 4 cm pad it covers the cell to its
borders and no further."""


@dataclasses.dataclass(frozen=True)
class BoardCell:
    """A cell of a vertical board, as perceived, in the base frame.

    Attributes:
        centre: Centre of the cell on the board surface, shape (3,), in metres.
        half_width: Half the cell's width, in metres.
        half_height: Half the cell's height, in metres.
        normal: Unit direction into the board, shape (3,) (horizontal).
    """

    centre: np.ndarray
    half_width: float
    half_height: float
    normal: np.ndarray = dataclasses.field(default_factory=lambda: np.array([1.0, 0.0, 0.0]))

    def __post_init__(self) -> None:
        if self.half_width <= 0.0 or self.half_height <= 0.0:
            raise SkillParameterError("cell sizes must be positive")
        normal = np.asarray(self.normal, dtype=float)
        object.__setattr__(self, "normal", normal / np.linalg.norm(normal))
        object.__setattr__(self, "centre", np.asarray(self.centre, dtype=float))

    @property
    def right(self) -> np.ndarray:
        """Unit direction of +u (to the right as seen from the robot), shape (3,)."""
        return np.cross(self.normal, np.array([0.0, 0.0, 1.0]))

    def point(self, u: float, v: float, depth: float) -> np.ndarray:
        """Returns the point at cell coordinates ``(u, v)``, ``depth`` metres into the board."""
        return (
            self.centre
            + u * self.half_width * self.right
            + v * self.half_height * np.array([0.0, 0.0, 1.0])
            + depth * self.normal
        )


def trace_strokes(
    arms: Arms,
    side: str,
    cell: BoardCell,
    strokes: tuple[tuple[tuple[float, float], ...], ...],
    tool_length: float,
    budget_seconds: float,
) -> ArmResult:
    """Traces polylines on a cell with the tool held in one hand (see module doc).

    The tool first comes to ``STANDOFF`` in front of the first stroke by a joint move, and
    from there moves only along straight lines (to the hover point of each stroke, onto the
    board, along the stroke, off the board), so it never swings through the board.

    Args:
        arms: The arm controller.
        side: The hand holding the tool.
        cell: The cell.
        strokes: Polylines in cell coordinates.
        tool_length: Distance from the hand site to the tool's working end, in metres.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done once every stroke is traced; refused ``UNREACHABLE`` or ``NOT_HOLDING`` before
        moving; failed ``NO_CONTACT`` if the board was not felt, ``OBJECT_LOST`` if the tool
        left the hand.
    """
    if not holds(arms, side):
        return refused(ArmFailure.NOT_HOLDING, f"the {side} hand holds no tool")
    rotation = hand_rotation(cell.normal, cell.right)

    def hand(u: float, v: float, depth: float) -> HandTarget:
        return HandTarget(cell.point(u, v, depth) - tool_length * cell.normal, rotation)

    def pressed_on_board(arms: Arms) -> bool:
        return float(arms.hand_lag(side) @ cell.normal) >= CONTACT_LAG

    holding = (side,)
    try:
        current = hand(*strokes[0][0], -STANDOFF)
        q_current = arms.solve({side: current})
        phases = [MovePhase(q_current, holding=holding)]

        def line_to(target: HandTarget, spacing: float = STROKE_SPACING) -> np.ndarray:
            nonlocal current, q_current
            path = arms.solve_path(
                [{side: t} for t in line_targets(current, target, spacing)], seed=q_current
            )
            current, q_current = target, path[-1]
            return path

        for stroke in strokes:
            phases += [
                MovePhase(line_to(hand(*stroke[0], -HOVER), 0.02), holding=holding),
                MovePhase(
                    line_to(hand(*stroke[0], PRESS_DEPTH)), holding=holding, speed_scale=TRACE_SPEED
                ),
                CheckPhase(pressed_on_board, ArmFailure.NO_CONTACT),
            ]
            trace = np.vstack([line_to(hand(*point, PRESS_DEPTH)) for point in stroke[1:]])
            phases.append(MovePhase(trace, holding=holding, speed_scale=TRACE_SPEED))
            phases.append(
                MovePhase(
                    line_to(hand(*stroke[-1], -HOVER)), holding=holding, speed_scale=TRACE_SPEED
                )
            )
        phases.append(MovePhase(line_to(hand(*strokes[-1][-1], -STANDOFF), 0.02), holding=holding))
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    return run_phases(arms, phases, budget_seconds)


def write(
    arms: Arms,
    side: str,
    cell: BoardCell,
    symbol: str,
    tool_length: float,
    budget_seconds: float = WRITE_BUDGET,
) -> ArmResult:
    """Writes ``"0"``, ``"1"`` or ``"carry"`` into a cell with the marker held in one hand.

    Args:
        arms: The arm controller.
        side: The hand holding the marker.
        cell: The cell.
        symbol: One of ``SYMBOL_STROKES``.
        tool_length: Distance from the hand site to the marker tip, in metres.
        budget_seconds: Simulated-time budget, in seconds.

    Raises:
        SkillParameterError: If the symbol is unknown.
    """
    if symbol not in SYMBOL_STROKES:
        raise SkillParameterError(
            f"unknown symbol {symbol!r}, expected one of {list(SYMBOL_STROKES)}"
        )
    return trace_strokes(arms, side, cell, SYMBOL_STROKES[symbol], tool_length, budget_seconds)


def erase(
    arms: Arms,
    side: str,
    cell: BoardCell,
    tool_length: float,
    budget_seconds: float = ERASE_BUDGET,
) -> ArmResult:
    """Wipes a cell with the eraser held in one hand (``ERASE_STROKES``).

    Args:
        arms: The arm controller.
        side: The hand holding the eraser.
        cell: The cell.
        tool_length: Distance from the hand site to the eraser pad, in metres.
        budget_seconds: Simulated-time budget, in seconds.
    """
    return trace_strokes(arms, side, cell, ERASE_STROKES, tool_length, budget_seconds)
