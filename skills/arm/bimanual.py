"""Two-handed lift and put of a box held between the palms of both hands.

The hands point down on either side of the box, palms facing it, and squeeze it by moving
their references ``SQUEEZE_DEPTH`` past its sides: the position servos then press the palms on
the box and friction carries it. Contact and holding are sensed through the encoders: a palm
pressing the box lags its reference inward (``Arms.hand_lag``), a palm that lost the box does
not. Lift: approach from above beside the box, descend, squeeze, check both palms press, lift.
Put: rise with the box to the height above its target (if higher), carry it across, come down
above the target, descend until it touches down (the hands lag upward), open the hands
outward, retreat upward.
"""

import numpy as np

from skills.arm.arms import LINE_SPACING, Arms, HeldObject
from skills.arm.grasp import DESCENT_SPEED, FINGER_BELOW_HAND, SURFACE_CLEARANCE, rotation_z
from skills.arm.ik import SIDES, HandTarget, hand_rotation
from skills.arm.motion import CheckPhase, LagGuard, MovePhase, run_phases
from skills.arm.put import DESCENT_OVERSHOOT
from skills.arm.result import ArmFailure, ArmResult, refused
from skills.errors import SkillParameterError, UnreachableTargetError

PALM_HALF_THICKNESS: float = 0.025
"""Distance from the hand site to the palm face that presses the box, in metres."""

PALM_ABOVE_HAND: float = 0.06
"""Height of the palm's centre above the hand site, in metres."""

PALM_HALF_HEIGHT: float = 0.02
"""Half the palm's extent along the hand's z axis, in metres."""

TOP_MARGIN: float = 0.005
"""Distance kept between the palm's top edge and the box top, in metres."""

SIDE_CLEARANCE: float = 0.03
"""Gap between a palm and the box side before the squeeze, in metres."""

SQUEEZE_DEPTH: float = 0.02
"""How far past the box side each palm's reference goes, in metres."""

HOLD_LAG: float = 0.006
"""Inward lag of a palm behind its reference that means it presses the box, in metres."""

APPROACH_HEIGHT: float = 0.05
"""Least height above the squeeze pose from which the hands come down beside the box, m."""

APPROACH_CLEARANCE: float = 0.03
"""Height of the hand sites above the box top when they arrive beside it, in metres."""

LIFT_HEIGHT: float = 0.06
"""Height a box is lifted off its support, in metres."""

BOX_CONTACT_LAG: float = 0.008
"""Growth of the hands' upward lag that means the box touched down, in metres (larger than a
single hand's: the squeezed box makes the hands fight a little while they move)."""

CARRY_SPEED: float = 0.5
"""Fraction of the joint velocity limit used to carry a box to above its target."""

BIMANUAL_BUDGET: float = 5.0
"""Simulated-time budget of a two-handed lift or put, in seconds."""

_INWARD = {"left": np.array([0.0, -1.0, 0.0]), "right": np.array([0.0, 1.0, 0.0])}
_UP = np.array([0.0, 0.0, 1.0])


def _inward(side: str, yaw: float) -> np.ndarray:
    return rotation_z(yaw) @ _INWARD[side]


def _presses(arms: Arms, side: str, inward: np.ndarray) -> bool:
    return float(arms.hand_lag(side) @ inward) >= HOLD_LAG


def _line(targets: dict[str, HandTarget], offsets: dict[str, np.ndarray], steps: int) -> list:
    return [
        {side: target.shifted(offsets[side] * k / steps) for side, target in targets.items()}
        for k in range(1, steps + 1)
    ]


def lift_box(
    arms: Arms,
    position: np.ndarray,
    yaw: float,
    half_size: tuple[float, float, float],
    budget_seconds: float = BIMANUAL_BUDGET,
) -> ArmResult:
    """Lifts a box between both hands.

    Args:
        arms: The arm controller.
        position: Box centre in the base frame, shape (3,), in metres (from perception).
        yaw: Box heading about +z, in radians; the hands squeeze along the box's local y axis.
        half_size: Box half extents ``(x, y, z)`` in its own frame, in metres.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done with the box lifted ``LIFT_HEIGHT``; refused ``UNREACHABLE`` before moving;
        failed ``NOTHING_GRASPED`` if a palm found no box side.

    Raises:
        SkillParameterError: If a size is not positive.
    """
    if min(half_size) <= 0.0:
        raise SkillParameterError(f"box half sizes must be positive, got {half_size}")
    position = np.asarray(position, dtype=float)
    box_rotation = rotation_z(yaw)
    bottom = position[2] - half_size[2]
    palm_top_margin = PALM_HALF_HEIGHT + TOP_MARGIN
    height = max(
        position[2] + half_size[2] - palm_top_margin - PALM_ABOVE_HAND,
        bottom + FINGER_BELOW_HAND + SURFACE_CLEARANCE,
    )
    beside, inward = {}, {}
    for side in SIDES:
        inward[side] = _inward(side, yaw)
        reach = half_size[1] + PALM_HALF_THICKNESS + SIDE_CLEARANCE
        point = position - reach * inward[side]
        point[2] = height
        closing = box_rotation @ np.array([1.0 if side == "left" else -1.0, 0.0, 0.0])
        beside[side] = HandTarget(point, hand_rotation(-_UP, closing))
    squeeze = {side: (SIDE_CLEARANCE + SQUEEZE_DEPTH) * inward[side] for side in SIDES}
    lift = dict.fromkeys(SIDES, LIFT_HEIGHT * _UP)
    clear = max(position[2] + half_size[2] - height + APPROACH_CLEARANCE, APPROACH_HEIGHT)
    try:
        q_above = arms.solve({s: t.shifted(clear * _UP) for s, t in beside.items()})
        q_beside = arms.solve(beside, seed=q_above)
        q_squeeze = arms.solve_path(_line(beside, squeeze, 5), seed=q_beside)
        squeezed = {s: t.shifted(squeeze[s]) for s, t in beside.items()}
        q_lift = arms.solve_path(_line(squeezed, lift, 6), seed=q_squeeze[-1])
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))

    def both_press(arms: Arms) -> bool:
        return all(_presses(arms, side, inward[side]) for side in SIDES)

    phases = [
        MovePhase(q_above),
        MovePhase(q_beside, speed_scale=DESCENT_SPEED),
        MovePhase(q_squeeze, speed_scale=0.5 * DESCENT_SPEED),
        CheckPhase(both_press, ArmFailure.NOTHING_GRASPED),
        MovePhase(
            q_lift,
            holding=SIDES,
            speed_scale=0.5 * DESCENT_SPEED,
            hold_check=lambda arms, side: _presses(arms, side, inward[side]),
        ),
    ]
    result = run_phases(arms, phases, budget_seconds)
    if result.done:
        for side in SIDES:
            hand = squeezed[side].position - position
            arms.held[side] = HeldObject(
                (box_rotation.T @ hand, box_rotation.T @ squeezed[side].rotation)
            )
    return result


def put_box(
    arms: Arms,
    position: np.ndarray,
    yaw: float,
    budget_seconds: float = BIMANUAL_BUDGET,
) -> ArmResult:
    """Puts the box held between both hands down with its centre at ``position``.

    Args:
        arms: The arm controller (its ``held`` records come from ``lift_box``).
        position: Target box centre in the base frame, shape (3,), in metres.
        yaw: Target box heading about +z, in radians.
        budget_seconds: Simulated-time budget, in seconds.

    Returns:
        Done with the box released; refused ``NOT_HOLDING`` or ``UNREACHABLE`` before moving;
        failed ``OBJECT_LOST`` or ``NO_CONTACT``.
    """
    if any(arms.held[side] is None for side in SIDES):
        return refused(ArmFailure.NOT_HOLDING, "the hands hold no box")
    position = np.asarray(position, dtype=float)
    box_rotation = rotation_z(yaw)
    targets, inward = {}, {}
    for side in SIDES:
        offset, rotation = arms.held[side].hand_in_object
        targets[side] = HandTarget(position + box_rotation @ offset, box_rotation @ rotation)
        inward[side] = _inward(side, yaw)
    down = dict.fromkeys(SIDES, -(LIFT_HEIGHT + DESCENT_OVERSHOOT + BOX_CONTACT_LAG) * _UP)
    above = {s: t.shifted(LIFT_HEIGHT * _UP) for s, t in targets.items()}
    release = {s: -(SIDE_CLEARANCE + SQUEEZE_DEPTH) * inward[s] for s in SIDES}
    now = {s: HandTarget(*arms.kinematics.hand_pose(s, arms.reference)) for s in SIDES}
    rise = max(
        0.0, max(t.position[2] for t in above.values()) - min(t.position[2] for t in now.values())
    )
    carried = {s: t.shifted(rise * _UP) for s, t in now.items()}
    try:
        q_rise = (
            arms.solve_path(_line(now, dict.fromkeys(SIDES, rise * _UP), 6))
            if rise > LINE_SPACING
            else arms.reference[None]
        )
        high = {
            s: t.shifted((carried[s].position[2] - t.position[2]) * _UP) for s, t in above.items()
        }
        q_high = arms.solve(high, seed=q_rise[-1])
        drop = {s: above[s].position - high[s].position for s in SIDES}
        q_above = arms.solve_path(_line(high, drop, 6), seed=q_high)[-1]
        q_down = arms.solve_path(_line(above, down, 8), seed=q_above)
    except UnreachableTargetError as error:
        return refused(ArmFailure.UNREACHABLE, str(error))

    def open_hands(arms: Arms) -> np.ndarray:
        start = {s: HandTarget(*arms.kinematics.hand_pose(s, arms.reference)) for s in SIDES}
        opened = {s: t.shifted(release[s]) for s, t in start.items()}
        return arms.solve_path(
            _line(start, release, 5) + _line(opened, dict.fromkeys(SIDES, LIFT_HEIGHT * _UP), 5)
        )

    def pressing(arms: Arms, side: str) -> bool:
        return _presses(arms, side, inward[side])

    phases = [
        MovePhase(q_rise, holding=SIDES, hold_check=pressing, speed_scale=CARRY_SPEED),
        MovePhase(q_high, holding=SIDES, hold_check=pressing, speed_scale=CARRY_SPEED),
        MovePhase(q_above, holding=SIDES, hold_check=pressing, speed_scale=CARRY_SPEED),
        MovePhase(
            q_down,
            holding=SIDES,
            hold_check=pressing,
            guard=LagGuard(SIDES, -_UP, BOX_CONTACT_LAG),
            guard_required=True,
            speed_scale=0.3 * DESCENT_SPEED,
        ),
        MovePhase(open_hands, speed_scale=0.5 * DESCENT_SPEED),
        CheckPhase(lambda arms: not any(pressing(arms, side) for side in SIDES), ArmFailure.STUCK),
    ]
    result = run_phases(arms, phases, budget_seconds)
    if result.done or result.failure is ArmFailure.OBJECT_LOST:
        arms.held = dict.fromkeys(SIDES)
    return result
