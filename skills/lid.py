"""Open and close a hinged lid by its grip tab, moving the hand along the lid's arc.

The caller gives the hinge (a point on its axis, horizontal, along base y), the grip tab's
centre and the lid angle (both as perceived). The hand grasps the tab from above as in
``skills.grasp`` (closing across the tab), then its target rotates about the hinge axis with
the lid, through IK waypoints every ``ARC_STEP``, releases and retreats along the hand's own
axis. Opening swings the lid up and away from the robot by ``angle``; closing swings it back.
"""

import numpy as np

from skills.arm_ik import HandTarget, line_targets, top_down_rotation
from skills.arm_motion import CheckPhase, GripperPhase, MovePhase, holds, run_phases, touch_guard
from skills.arm_result import ArmFailure, ArmResult, refused
from skills.arms import Arms
from skills.errors import UnreachableTargetError
from skills.grasp import (
    APPROACH_HEIGHT,
    DESCENT_SPEED,
    FINGER_INNER_OFFSET,
    OPEN_MARGIN,
    PATH_SPACING,
)

ARC_STEP: float = np.radians(5.0)
"""Angle between the IK waypoints along the lid's arc, in radians."""

TAB_HALF_WIDTH: float = 0.012
"""Half the grip tab's thickness across the fingers, in metres."""

LID_BUDGET: float = 6.0
"""Simulated-time budget of opening or closing, in seconds."""

RETREAT: float = 0.06
"""How far the hand backs off along its own axis after letting go, in metres."""


def _rotation_y(angle: float) -> np.ndarray:
    cos_angle, sin_angle = np.cos(angle), np.sin(angle)
    return np.array([[cos_angle, 0.0, sin_angle], [0.0, 1.0, 0.0], [-sin_angle, 0.0, cos_angle]])


def _swing(
    arms: Arms,
    side: str,
    hinge: np.ndarray,
    tab: np.ndarray,
    start_angle: float,
    end_angle: float,
    budget_seconds: float,
) -> ArmResult:
    hinge = np.asarray(hinge, dtype=float)
    closed_tab = _rotation_y(-start_angle) @ (np.asarray(tab, dtype=float) - hinge)

    def hand_at(angle: float) -> HandTarget:
        rotation = _rotation_y(angle)
        return HandTarget(hinge + rotation @ closed_tab, rotation @ top_down_rotation(0.0))

    grip = hand_at(start_angle)
    approach = grip.shifted(APPROACH_HEIGHT * grip.rotation[:, 2])
    steps = max(1, int(np.ceil(abs(end_angle - start_angle) / ARC_STEP)))
    arc = [
        hand_at(start_angle + (end_angle - start_angle) * k / steps) for k in range(1, steps + 1)
    ]
    last = arc[-1]
    backed_off = last.shifted(RETREAT * last.rotation[:, 2])
    lifted = backed_off.shifted([0.0, 0.0, APPROACH_HEIGHT])
    try:
        q_approach = arms.solve({side: approach})
        descent = arms.solve_path(
            [{side: t} for t in line_targets(approach, grip, PATH_SPACING)], seed=q_approach
        )
        q_arc = arms.solve_path([{side: t} for t in arc], seed=descent[-1])
        q_retreat = arms.solve_path(
            [{side: t} for t in line_targets(last, backed_off, PATH_SPACING)]
            + [{side: t} for t in line_targets(backed_off, lifted, PATH_SPACING)],
            seed=q_arc[-1],
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    opening = TAB_HALF_WIDTH - FINGER_INNER_OFFSET + OPEN_MARGIN
    holding = (side,)
    phases = [
        GripperPhase(side, opening),
        MovePhase(q_approach),
        MovePhase(descent, guard=touch_guard(side), speed_scale=DESCENT_SPEED),
        GripperPhase(side, 0.0, until_contact=True),
        CheckPhase(lambda arms: holds(arms, side), ArmFailure.NOTHING_GRASPED),
        MovePhase(q_arc, holding=holding, speed_scale=DESCENT_SPEED),
        GripperPhase(side, opening),
        MovePhase(q_retreat, speed_scale=DESCENT_SPEED),
    ]
    return run_phases(arms, phases, budget_seconds)


def open_lid(
    arms: Arms,
    side: str,
    hinge: np.ndarray,
    tab: np.ndarray,
    angle: float,
    budget_seconds: float = LID_BUDGET,
) -> ArmResult:
    """Opens a closed lid by ``angle`` radians.

    Args:
        arms: The arm controller.
        side: The hand.
        hinge: A point on the hinge axis (along base y), base frame, shape (3,), metres.
        tab: Centre of the grip tab with the lid closed, base frame, shape (3,), metres.
        angle: Opening angle, in radians, positive.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done with the lid open; refused ``UNREACHABLE``; failed ``NOTHING_GRASPED`` (no tab
        between the fingers) or ``OBJECT_LOST`` (the tab slipped out on the way).
    """
    return _swing(arms, side, hinge, tab, 0.0, angle, budget_seconds)


def close_lid(
    arms: Arms,
    side: str,
    hinge: np.ndarray,
    tab: np.ndarray,
    angle: float,
    budget_seconds: float = LID_BUDGET,
) -> ArmResult:
    """Closes a lid that stands open at ``angle`` radians.

    Args:
        arms: The arm controller.
        side: The hand.
        hinge: A point on the hinge axis (along base y), base frame, shape (3,), metres.
        tab: Centre of the grip tab *with the lid closed*, base frame, shape (3,), metres.
        angle: Current opening angle, in radians, positive.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        As ``open_lid``, with the lid closed when done.
    """
    hinge = np.asarray(hinge, dtype=float)
    open_tab = hinge + _rotation_y(angle) @ (np.asarray(tab, dtype=float) - hinge)
    return _swing(arms, side, hinge, open_tab, angle, 0.0, budget_seconds)
