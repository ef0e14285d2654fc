"""Park: bring arms back to a posture (the scene's nominal ready posture by default)."""

from collections.abc import Sequence

import numpy as np

from skills.arm.arms import Arms
from skills.arm.ik import SIDES
from skills.arm.motion import MovePhase, holds, run_phases
from skills.arm.result import ArmResult
from skills.errors import SkillParameterError

PARK_BUDGET: float = 3.0
"""Simulated-time budget of parking, in seconds."""


def park(
    arms: Arms,
    sides: Sequence[str] = SIDES,
    posture: np.ndarray | None = None,
    budget_seconds: float = PARK_BUDGET,
) -> ArmResult:
    """Moves some arms to their joints in ``posture``; the others keep their reference.

    A hand that holds something when parking starts must keep holding it
    (``OBJECT_LOST`` otherwise).

    Args:
        arms: The arm controller.
        sides: The arms to move.
        posture: Joint positions (14,), in radians; defaults to ``arms.nominal_posture``.
        budget_seconds: Simulated-time budget, in seconds.

    Raises:
        SkillParameterError: If no posture is given and the arms have no nominal posture.
    """
    posture = arms.nominal_posture if posture is None else posture
    if posture is None:
        raise SkillParameterError("park needs a posture: the arms have no nominal posture")
    target = np.array(arms.reference)
    for side in sides:
        arm = slice(0, 7) if side == SIDES[0] else slice(7, 14)
        target[arm] = posture[arm]
    holding = [side for side in sides if holds(arms, side)]
    return run_phases(arms, [MovePhase(target, holding=holding)], budget_seconds)
