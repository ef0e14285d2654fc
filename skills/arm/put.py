"""Put: set a held object down on a surface or a stack top, release it and retreat.

Phases: transfer the object above its target (``Arms.transfer``: up first, across, then down,
so it clears a stack it is brought to), descend slowly until
contact (the hand lags its reference upward, seen through the encoders), open the gripper
(which also releases the GraspAssist), retreat straight up and check that both fingertips are
free (the object stayed).
While carrying, losing fingertip contact ends the skill with ``OBJECT_LOST``.
"""

import numpy as np

from skills.arm.arms import Arms
from skills.arm.grasp import APPROACH_HEIGHT, DESCENT_SPEED, closing_yaw, rotation_z
from skills.arm.grasp_assist import TOUCH_THRESHOLD
from skills.arm.ik import HandTarget, line_targets
from skills.arm.motion import CheckPhase, GripperPhase, LagGuard, MovePhase, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import UnreachableTargetError

DESCENT_OVERSHOOT: float = 0.015
"""How far below the expected contact height the guarded descent may go, in metres."""

CONTACT_LAG: float = 0.003
"""Upward lag of the hand behind its reference that means the object touched down, in m."""

RELEASE_OPENING: float = 0.015
"""How far the fingers open beyond the held object to release it, in metres."""

PUT_BUDGET: float = 3.5
"""Simulated-time budget of a put, in seconds."""

UP = np.array([0.0, 0.0, 1.0])


def object_to_hand(arms: Arms, side: str, position: np.ndarray, yaw: float) -> HandTarget:
    """Returns the hand pose that puts the held object's centre at ``position`` with ``yaw``."""
    held = arms.held[side]
    rotation = rotation_z(closing_yaw(yaw))
    offset, hand_rotation = held.hand_in_object
    return HandTarget(
        np.asarray(position, dtype=float) + rotation @ offset, rotation @ hand_rotation
    )


def put(
    arms: Arms,
    side: str,
    position: np.ndarray,
    yaw: float,
    budget_seconds: float = PUT_BUDGET,
    approach_height: float = APPROACH_HEIGHT,
) -> ArmResult:
    """Puts the object held in one hand down with its centre at ``position``.

    Args:
        arms: The arm controller (its ``held`` record comes from the grasp).
        side: ``"left"`` or ``"right"``.
        position: Target centre of the object in the base frame, shape (3,), in metres; its
            bottom is where the surface or stack top is expected.
        yaw: Target direction of the object's grasp axis, in radians about +z.
        budget_seconds: Simulated-time budget, in seconds.
        approach_height: Height above the target where the guarded descent starts, and of
            the retreat, in metres.

    Returns:
        Done with the object released on the surface; refused ``NOT_HOLDING`` or
        ``UNREACHABLE`` before moving; failed ``OBJECT_LOST``, ``NO_CONTACT`` or ``STUCK``.
    """
    if arms.held[side] is None:
        return refused(ArmFailure.NOT_HOLDING, f"the {side} hand holds nothing")
    target = object_to_hand(arms, side, position, yaw)
    try:
        above = target.shifted(approach_height * UP)
        transfer = arms.transfer(side, above)
        q_above = transfer[-1] if transfer[-1].ndim == 1 else transfer[-1][-1]
        bottom = target.shifted(-DESCENT_OVERSHOOT * UP)
        descent = arms.solve_path(
            [{side: t} for t in line_targets(above, bottom, arms.line_spacing)], seed=q_above
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    release = arms.io.gripper_opening(side) + RELEASE_OPENING
    holding = (side,)
    phases = [
        *(MovePhase(move, holding=holding) for move in transfer),
        MovePhase(
            descent,
            holding=holding,
            guard=LagGuard((side,), -UP, CONTACT_LAG),
            guard_required=True,
            speed_scale=0.3 * DESCENT_SPEED,
        ),
        GripperPhase(side, release),
        MovePhase(
            lambda arms: arms.line_path(side, approach_height * UP), speed_scale=DESCENT_SPEED
        ),
        CheckPhase(
            lambda arms: max(arms.io.fingertip_forces(side)) < TOUCH_THRESHOLD, ArmFailure.STUCK
        ),
    ]
    result = run_phases(arms, phases, budget_seconds)
    if result.done or result.failure is ArmFailure.OBJECT_LOST:
        arms.held[side] = None
    return result
