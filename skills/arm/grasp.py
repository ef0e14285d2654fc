"""Grasp: pick an object up from above with one hand, closing the fingers until they touch.

Phases: move above the object (``Arms.transfer``: up first, across, then down), open the
gripper wider than the object, descend (stopping early if a fingertip touches something), close
until both fingertip touch sensors report contact and squeeze, lift, then check from the
sensors that the object is held (both fingertips touch and the gripper stopped before closing
fully). Closing on nothing really closes the hand, lifts it
and ends in the typed failure ``NOTHING_GRASPED``.
"""

import numpy as np

from skills.arm.arms import Arms, HeldObject
from skills.arm.ik import HandTarget, line_targets, top_down_rotation
from skills.arm.motion import CheckPhase, GripperPhase, MovePhase, TouchGuard, holds, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import SkillParameterError, UnreachableTargetError

APPROACH_HEIGHT: float = 0.07
"""Height of the pre-grasp (and lift) pose above the grasp pose, in metres."""

FINGER_BELOW_HAND: float = 0.010
"""How far the fingertips reach below the hand site, in metres."""

SURFACE_CLEARANCE: float = 0.006
"""Gap kept between the fingertips and the surface under the object, in metres."""

FINGER_INNER_OFFSET: float = 0.006
"""Half the gap between the closed fingers' inner faces, in metres."""

OPEN_MARGIN: float = 0.018
"""Clearance of each open finger from the object's side, in metres."""

DESCENT_SPEED: float = 0.5
"""Fraction of the joint velocity limit used to descend onto or lift off an object."""

GRASP_BUDGET: float = 3.5
"""Simulated-time budget of a grasp, in seconds."""


def rotation_z(yaw: float) -> np.ndarray:
    """Returns the rotation matrix (3, 3) of a rotation by ``yaw`` radians about +z."""
    cos_yaw, sin_yaw = np.cos(yaw), np.sin(yaw)
    return np.array([[cos_yaw, -sin_yaw, 0.0], [sin_yaw, cos_yaw, 0.0], [0.0, 0.0, 1.0]])


def closing_yaw(yaw: float) -> float:
    """Returns the equivalent closing direction in ``(0, pi]`` radians.

    The fingers are symmetric, so a half turn is the same grasp; this range keeps the wrist
    within a quarter turn of its natural closing direction (+y, ``pi / 2``).
    """
    return float(yaw - np.pi * np.ceil(yaw / np.pi - 1.0))


def grasp(
    arms: Arms,
    side: str,
    position: np.ndarray,
    yaw: float,
    half_width: float,
    half_height: float,
    budget_seconds: float = GRASP_BUDGET,
    approach_height: float = APPROACH_HEIGHT,
) -> ArmResult:
    """Grasps an upright object from above with one hand.

    Args:
        arms: The arm controller.
        side: ``"left"`` or ``"right"``.
        position: Object centre in the base frame, shape (3,), in metres (from perception).
        yaw: Direction the fingers close along, in radians about +z in the base frame (the
            object's narrow horizontal axis).
        half_width: Half the object's width along that direction, in metres.
        half_height: Half the object's height, in metres.
        budget_seconds: Simulated-time budget, in seconds.
        approach_height: Height of the pre-grasp (and lift) pose above the grasp pose, in
            metres.

    Returns:
        Done with the object held; refused ``UNREACHABLE`` before moving if a pose is out of
        reach; failed ``NOTHING_GRASPED`` if the hand closed on nothing.

    Raises:
        SkillParameterError: If the sizes are not positive or the object is too wide.
    """
    if half_width <= 0.0 or half_height <= 0.0:
        raise SkillParameterError("object sizes must be positive")
    opening = half_width - FINGER_INNER_OFFSET + OPEN_MARGIN
    if opening > arms.io.gripper_limit:
        raise SkillParameterError(f"an object {2 * half_width} m wide does not fit in the hand")
    position = np.asarray(position, dtype=float)
    yaw = closing_yaw(yaw)
    bottom = position[2] - half_height
    hand = np.array(
        [position[0], position[1], max(position[2], bottom + FINGER_BELOW_HAND + SURFACE_CLEARANCE)]
    )
    target = HandTarget(hand, top_down_rotation(yaw))
    above = target.shifted([0.0, 0.0, approach_height])
    try:
        transfer = arms.transfer(side, above)
        q_above = transfer[-1] if transfer[-1].ndim == 1 else transfer[-1][-1]
        descent = arms.solve_path(
            [{side: t} for t in line_targets(above, target, arms.line_spacing)], seed=q_above
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    phases = [
        *(MovePhase(move) for move in transfer),
        GripperPhase(side, opening),
        MovePhase(descent, guard=TouchGuard(side), speed_scale=DESCENT_SPEED),
        GripperPhase(side, 0.0, until_contact=True),
        MovePhase(np.vstack([descent[-2::-1], q_above]), speed_scale=DESCENT_SPEED),
        CheckPhase(lambda arms: holds(arms, side), ArmFailure.NOTHING_GRASPED),
    ]
    result = run_phases(arms, phases, budget_seconds)
    if result.done:
        object_rotation = rotation_z(yaw)
        arms.held[side] = HeldObject(
            (object_rotation.T @ (hand - position), object_rotation.T @ target.rotation)
        )
    return result


def held_as_measured(centre: np.ndarray, yaw: float) -> HeldObject:
    """Returns the record of an object held as measured in the hand after a grasp.

    Args:
        centre: The object's centre in the hand frame, shape (3,), in metres.
        yaw: The object's turn about the hand's z axis from where a square grasp holds it
            (its faces square to the fingers), in radians.

    Returns:
        The hand pose in the object's frame, in the convention of ``grasp``'s record.
    """
    turn = rotation_z(yaw)
    square = top_down_rotation(0.0)  # the hand in the object's frame of a square grasp
    return HeldObject((-(square @ turn.T @ np.asarray(centre, dtype=float)), square @ turn.T))


def grip(arms: Arms, side: str, budget_seconds: float = 1.0) -> ArmResult:
    """Closes a hand until both fingertips touch what is between them, and checks the hold.

    Args:
        arms: The arm controller.
        side: The hand.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done if the hand holds something; failed ``NOTHING_GRASPED`` otherwise.
    """
    phases = [
        GripperPhase(side, 0.0, until_contact=True),
        CheckPhase(lambda arms: holds(arms, side), ArmFailure.NOTHING_GRASPED),
    ]
    return run_phases(arms, phases, budget_seconds)
