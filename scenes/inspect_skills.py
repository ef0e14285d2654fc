"""The robot's skills at the inspection cell, on top of the arm skills.

:func:`approach_lid` brings a hand in front of and above a lid before a lid skill
(:mod:`skills.arm.lid`).
"""

from __future__ import annotations

import numpy as np

from skills.arm.arms import Arms
from skills.arm.ik import HandTarget, hand_rotation
from skills.arm.lid import HAND_PITCH
from skills.arm.motion import MovePhase, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import UnreachableTargetError

LID_APPROACH = (-0.08, 0.12)
"""Offset ``(x, z)`` from the lip of the hand's pose before a lid skill, metres: in
front of and above the box, so the lid skill's approach comes down in front of it
instead of sweeping through it."""
APPROACH_BUDGET = 3.0
"""Simulated-time budget of the move before a lid skill, seconds."""


def approach_lid(arms: Arms, lip: np.ndarray, side: str) -> ArmResult:
    """Bring ``side``'s hand in front of and above a lid's lip, pointing as the lid
    skills (:mod:`skills.arm.lid`) point it; refused ``UNREACHABLE`` before moving.

    Args:
        arms: The arm controller.
        lip: ``(3,)`` the lid's lip midpoint (underside, closed), base frame, metres.
        side: The hand.
    """
    approach = np.array([np.cos(HAND_PITCH), 0.0, -np.sin(HAND_PITCH)])
    rotation = hand_rotation(approach, np.array([0.0, 1.0, 0.0]))
    offset = np.array([LID_APPROACH[0], 0.0, LID_APPROACH[1]])
    try:
        target = arms.solve({side: HandTarget(np.asarray(lip, dtype=float) + offset, rotation)})
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    return run_phases(arms, [MovePhase(target)], APPROACH_BUDGET)
