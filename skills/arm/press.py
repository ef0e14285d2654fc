"""Press: push a button down with the closed fingertips of one hand, then let go.

Phases: close the gripper, move above the button, descend until a fingertip touch sensor
reports contact (``NO_CONTACT`` if the descent ends without it), push ``travel`` (plus
``OVERTRAVEL``) further along a straight line and retreat straight up.
"""

import numpy as np

from skills.arm.arms import LINE_SPACING, Arms
from skills.arm.grasp import APPROACH_HEIGHT, DESCENT_SPEED, FINGER_BELOW_HAND
from skills.arm.ik import HandTarget, line_targets, top_down_rotation
from skills.arm.motion import GripperPhase, MovePhase, TouchGuard, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import SkillParameterError, UnreachableTargetError

OVERTRAVEL: float = 0.006
"""Extra push beyond ``travel``, in metres, taken up by the compliance of arm and button."""

SEARCH_DEPTH: float = 0.01
"""How far below the expected button top the guarded descent may go, in metres."""

PRESS_BUDGET: float = 4.0
"""Simulated-time budget of a press, in seconds."""

_UP = np.array([0.0, 0.0, 1.0])


def press(
    arms: Arms,
    side: str,
    position: np.ndarray,
    travel: float,
    budget_seconds: float = PRESS_BUDGET,
) -> ArmResult:
    """Presses a button from above.

    Args:
        arms: The arm controller.
        side: ``"left"`` or ``"right"``.
        position: Centre of the button's top face, base frame, shape (3,), metres.
        travel: How far to push past the first contact, in metres, positive.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done once pressed and retreated; refused ``UNREACHABLE``; failed ``NO_CONTACT``.

    Raises:
        SkillParameterError: If ``travel`` is not positive.
    """
    if travel <= 0.0:
        raise SkillParameterError(f"travel must be positive, got {travel}")
    touch = HandTarget(
        np.asarray(position, dtype=float) + FINGER_BELOW_HAND * _UP, top_down_rotation(np.pi / 2)
    )
    above = touch.shifted(APPROACH_HEIGHT * _UP)
    try:
        q_above = arms.solve({side: above})
        descent = arms.solve_path(
            [
                {side: t}
                for t in line_targets(above, touch.shifted(-SEARCH_DEPTH * _UP), LINE_SPACING)
            ],
            seed=q_above,
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    phases = [
        GripperPhase(side, 0.0),
        MovePhase(q_above),
        MovePhase(
            descent, guard=TouchGuard(side), guard_required=True, speed_scale=0.5 * DESCENT_SPEED
        ),
        MovePhase(
            lambda arms: arms.line_path(side, -(travel + OVERTRAVEL) * _UP, 0.002),
            speed_scale=0.5 * DESCENT_SPEED,
        ),
        MovePhase(
            lambda arms: arms.line_path(side, (APPROACH_HEIGHT + travel + OVERTRAVEL) * _UP),
            speed_scale=DESCENT_SPEED,
        ),
    ]
    return run_phases(arms, phases, budget_seconds)
