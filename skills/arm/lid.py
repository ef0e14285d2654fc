"""Open and close a hinged lid by pushing on its overhanging lip, along the lid's arc.

The caller gives the hinge (a point on its axis, horizontal, along base y), the midpoint of
the lid's near edge on its underside with the lid closed, and the lid angle (as perceived).
The hand points forward and ``HAND_PITCH`` down, fingers closed, so the edges of its
fingertips face up and down. Opening: slide the fingertips under the lip, then move the hand
along the arc about the hinge axis, the fingertips' top edge pressing ``PUSH_DEPTH`` into the
lid's underside (the lid is lifted by contact alone, no grasp), back off and withdraw.
Closing: come down on the lid's top near its edge and push it along the arc back to zero. The
stiff hinge holds the lid wherever it is left. All IK waypoints are solved before the arm moves.
"""

import numpy as np

from skills.arm.arms import LINE_SPACING, Arms
from skills.arm.grasp import DESCENT_SPEED
from skills.arm.ik import HandTarget, hand_rotation, line_targets
from skills.arm.motion import GripperPhase, MovePhase, run_phases
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import SkillParameterError, UnreachableTargetError

ARC_STEP: float = np.radians(4.0)
"""Angle between the IK waypoints along the lid's arc, in radians."""

HAND_PITCH: float = 0.5
"""How far the hand points down from horizontal while working the lid, in radians."""

FINGER_HALF_THICKNESS: float = 0.008
"""Distance from the hand site to a finger's flat outer face, in metres."""

INSET: float = 0.012
"""How far behind the lid's near edge the fingertips work, in metres."""

GAP: float = 0.004
"""Clearance of the finger face from the lid while getting into position, in metres."""

PUSH_DEPTH: float = 0.003
"""How far into the lid the finger face's reference goes while pushing, in metres."""

LID_THICKNESS: float = 0.008
"""Thickness of the lid, in metres."""

STANDOFF: float = 0.06
"""Distance the hand withdraws along its own axis before and after, in metres."""

LID_BUDGET: float = 6.0
"""Simulated-time budget of opening or closing, in seconds."""

_FORWARD = np.array([1.0, 0.0, 0.0])


def _rotation_y(angle: float) -> np.ndarray:
    cos_angle, sin_angle = np.cos(angle), np.sin(angle)
    return np.array([[cos_angle, 0.0, sin_angle], [0.0, 1.0, 0.0], [-sin_angle, 0.0, cos_angle]])


def _line(arms: Arms, side: str, start: HandTarget, end: HandTarget, seed: np.ndarray):
    return arms.solve_path([{side: t} for t in line_targets(start, end, LINE_SPACING)], seed=seed)


def _swing(
    arms: Arms,
    side: str,
    hinge: np.ndarray,
    lip: np.ndarray,
    start_angle: float,
    end_angle: float,
    budget_seconds: float,
) -> ArmResult:
    hinge = np.asarray(hinge, dtype=float)
    opening = end_angle > start_angle
    approach = np.array([np.cos(HAND_PITCH), 0.0, -np.sin(HAND_PITCH)])
    rest = hand_rotation(approach, np.array([0.0, 1.0, 0.0]))
    # The fingertip edge that touches the lid, in the hand frame: the top edge lifts the
    # underside, the bottom edge pushes the top.
    edge = np.array([FINGER_HALF_THICKNESS if opening else -FINGER_HALF_THICKNESS, 0.0, -0.01])
    surface = 0.0 if opening else LID_THICKNESS
    toward_lid = 1.0 if opening else -1.0
    contact = np.asarray(lip, dtype=float) + INSET * _FORWARD - hinge

    def hand_at(angle: float, clearance: float) -> HandTarget:
        rotation = _rotation_y(angle)
        local = contact + np.array([0.0, 0.0, surface - toward_lid * clearance])
        hand_rotation_now = rotation @ rest
        return HandTarget(hinge + rotation @ local - hand_rotation_now @ edge, hand_rotation_now)

    ready = hand_at(start_angle, GAP)
    standoff = ready.shifted(STANDOFF * ready.rotation[:, 2])
    steps = max(1, int(np.ceil(abs(end_angle - start_angle) / ARC_STEP)))
    angles = [start_angle + (end_angle - start_angle) * k / steps for k in range(steps + 1)]
    arc = [hand_at(angle, -PUSH_DEPTH) for angle in angles]
    backed_off = hand_at(end_angle, 2 * GAP)
    withdrawn = backed_off.shifted(STANDOFF * backed_off.rotation[:, 2])
    try:
        q_standoff = arms.solve({side: standoff})
        q_in = _line(arms, side, standoff, ready, q_standoff)
        q_arc = arms.solve_path([{side: t} for t in arc], seed=q_in[-1])
        q_out = np.vstack(
            [
                _line(arms, side, arc[-1], backed_off, q_arc[-1]),
                _line(arms, side, backed_off, withdrawn, q_arc[-1]),
            ]
        )
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))
    phases = [
        GripperPhase(side, 0.0),
        MovePhase(q_standoff),
        MovePhase(q_in, speed_scale=DESCENT_SPEED),
        MovePhase(q_arc, speed_scale=DESCENT_SPEED),
        MovePhase(q_out, speed_scale=DESCENT_SPEED),
    ]
    return run_phases(arms, phases, budget_seconds)


def open_lid(
    arms: Arms,
    side: str,
    hinge: np.ndarray,
    lip: np.ndarray,
    angle: float,
    budget_seconds: float = LID_BUDGET,
) -> ArmResult:
    """Opens a closed lid by ``angle`` radians, lifting its lip.

    Args:
        arms: The arm controller.
        side: The hand.
        hinge: A point on the hinge axis (along base y), base frame, shape (3,), metres.
        lip: Midpoint of the lid's near edge on its underside, lid closed, base frame (3,).
        angle: Opening angle, in radians, in (0, pi/2].
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done once the lid has been swung open; refused ``UNREACHABLE`` before moving.

    Raises:
        SkillParameterError: If the angle is out of range.
    """
    if not 0.0 < angle <= np.pi / 2:
        raise SkillParameterError(f"angle must be in (0, pi/2], got {angle}")
    return _swing(arms, side, hinge, lip, 0.0, angle, budget_seconds)


def close_lid(
    arms: Arms,
    side: str,
    hinge: np.ndarray,
    lip: np.ndarray,
    angle: float,
    budget_seconds: float = LID_BUDGET,
) -> ArmResult:
    """Closes a lid that stands open at ``angle`` radians, pushing it down by its edge.

    Args:
        arms: The arm controller.
        side: The hand.
        hinge: A point on the hinge axis (along base y), base frame, shape (3,), metres.
        lip: Midpoint of the lid's near edge on its underside *with the lid closed*, (3,).
        angle: Current opening angle, in radians, in (0, pi/2].
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        As ``open_lid``, with the lid pushed closed when done.

    Raises:
        SkillParameterError: If the angle is out of range.
    """
    if not 0.0 < angle <= np.pi / 2:
        raise SkillParameterError(f"angle must be in (0, pi/2], got {angle}")
    return _swing(arms, side, hinge, lip, angle, 0.0, budget_seconds)
