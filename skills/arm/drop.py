"""Drop: carry the object held in one hand above a container and let it fall in."""

import numpy as np

from skills.arm.arms import Arms
from skills.arm.ik import HandTarget, top_down_rotation
from skills.arm.motion import GripperPhase, MovePhase, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import UnreachableTargetError

DROP_BUDGET: float = 3.0
"""Simulated-time budget of a drop, in seconds."""

DROP_OPENING: float = 0.03
"""Finger opening that lets the object go, in metres."""


def drop_into(
    arms: Arms, side: str, position: np.ndarray, budget_seconds: float = DROP_BUDGET
) -> ArmResult:
    """Moves the hand, pointing down, to ``position`` and opens it.

    Args:
        arms: The arm controller (its ``held`` record comes from the grasp).
        side: ``"left"`` or ``"right"``.
        position: Hand position above the container, base frame, shape (3,), metres.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done with the hand open; refused ``NOT_HOLDING`` or ``UNREACHABLE`` before moving;
        failed ``OBJECT_LOST`` if the object left the hand on the way.
    """
    if arms.held[side] is None:
        return refused(ArmFailure.NOT_HOLDING, f"the {side} hand holds nothing")
    try:
        moves = arms.transfer(
            side, HandTarget(np.asarray(position, float), top_down_rotation(np.pi / 2))
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    phases = [
        *(MovePhase(move, holding=(side,)) for move in moves),
        GripperPhase(side, DROP_OPENING),
    ]
    result = run_phases(arms, phases, budget_seconds)
    if result.done or result.failure is ArmFailure.OBJECT_LOST:
        arms.held[side] = None
    return result
