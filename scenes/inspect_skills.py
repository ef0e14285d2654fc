"""The robot's skills at the inspection cell, on top of the arm skills.

:func:`approach_lid` brings a hand in front of and above a lid before a lid skill
(:mod:`skills.arm.lid`); :func:`carry_box` carries a closed box between both palms from
one belt place to another (:mod:`skills.arm.bimanual`), the base standing still: the
outgoing belts' positions 0 lie nearer the robot than the inspection position, where
both hands reach them. :func:`work_lid` opens or closes the inspection box's lid as the
camera sees it; :func:`press_button` presses a panel button and waits for the belts.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from functools import partial

import numpy as np

from perception.box_inspection import CellView
from scenes.fixtures import BUTTON_TRAVEL
from scenes.inspect_layout import (
    BOX_HALF,
    BUTTON_TOP,
    BUTTONS,
    box_centre,
    hinge_and_lip,
    lid_angle,
    look_posture,
)
from skills.arm.arms import Arms
from skills.arm.bimanual import lift_box, put_box
from skills.arm.ik import HandTarget, hand_rotation
from skills.arm.lid import HAND_PITCH, close_lid, open_lid
from skills.arm.motion import MovePhase, run_phases
from skills.arm.park import park
from skills.arm.press import press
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


def carry_box(arms: Arms, start: np.ndarray, target: np.ndarray) -> ArmResult:
    """Carry the closed box standing at ``start`` to ``target`` with both hands, then
    return the arms to the looking posture.

    Straight from the looking posture the hands lift the box between the palms
    (:func:`skills.arm.bimanual.lift_box`, squares to the belts), put it down
    (:func:`skills.arm.bimanual.put_box`) and the arms spread to the looking posture.

    Args:
        arms: The arm controller.
        start: ``(3,)`` the box's centre as seen, base frame, metres.
        target: ``(3,)`` where its centre is put, base frame, metres.

    Returns:
        The first step that did not succeed (refused ``UNREACHABLE`` before moving, a
        failed lift or put), or the last one, with the simulated time of all of them.
    """
    start, target = np.asarray(start, dtype=float), np.asarray(target, dtype=float)
    return _in_turn(
        [
            lambda: lift_box(arms, start, 0.0, BOX_HALF),
            lambda: put_box(arms, target, 0.0),
            lambda: park(arms, posture=look_posture()),
        ]
    )


OPEN_ANGLE = 0.9
"""Angle the lid skill opens a lid by, radians: the hinge holds the lid where the hand
leaves it (0.67-0.89 rad measured), where the camera sees the contents and the hand
reaches the lid's edge from above to close it (at 1.2 rad the lid stood out of reach)."""
CLOSE_REACH = 0.95
"""Lid angle the hand reaches the edge of from the front, radians (a lid opened to about
1.1 rad is out of its reach from above)."""
LID_SIDE = "right"
"""The hand that works the lids."""
BELT_WAIT = 4.0
"""Longest wait for the belts to stop after a press, seconds."""


def work_lid(arms: Arms, view: CellView, opening: bool) -> ArmResult:
    """Open (``opening``) or close the lid of the inspection box the camera sees.

    The hinge and lip come from the box as seen (:func:`scenes.inspect_layout.box_centre`),
    the closing angle from the lid's seen top; the hand approaches straight from the
    looking posture (:func:`approach_lid`), the lid skill swings the lid and the arms
    spread to the looking posture again.

    Args:
        arms: The arm controller.
        view: The cell as seen, a box at the inspection position.
        opening: Open the lid (else close it).

    Raises:
        perception.errors.FeatureNotSeenError: If no box is seen there.
    """
    hinge, lip = hinge_and_lip(box_centre(view))
    if opening:
        swing = partial(open_lid, arms, LID_SIDE, hinge, lip, OPEN_ANGLE)
    else:
        seen = CLOSE_REACH if view.lid_top is None else lid_angle(view.lid_top)
        angle = min(seen, np.pi / 2)
        swing = partial(_close, arms, hinge, lip, angle)
    return _in_turn(
        [
            lambda: approach_lid(arms, lip, LID_SIDE),
            swing,
            lambda: park(arms, posture=look_posture()),
        ]
    )


def _close(arms: Arms, hinge: np.ndarray, lip: np.ndarray, angle: float) -> ArmResult:
    """Close a lid open by ``angle``; where the hand does not reach its edge that high,
    come down on it at :data:`CLOSE_REACH` instead (the hand meets the lid above that and
    pushes it down from there)."""
    result = close_lid(arms, LID_SIDE, hinge, lip, angle)
    if result.failure is ArmFailure.UNREACHABLE and angle > CLOSE_REACH:
        result = close_lid(arms, LID_SIDE, hinge, lip, CLOSE_REACH)
    return result


class _WaitPhase:
    """Holds the arms until ``until()`` holds (the belts' running lamp goes out)."""

    def __init__(self, until: Callable[[], bool]) -> None:
        self.until = until

    def begin(self, arms: Arms) -> None:
        """Nothing to prepare."""

    def step(self, arms: Arms, elapsed: float) -> bool:
        """Hold still; done once the condition holds."""
        arms.hold()
        return self.until()


def press_button(arms: Arms, button: str, belts_stopped: Callable[[], bool]) -> ArmResult:
    """Press a panel button with the hand on its side and wait for the belts to stop.

    The hand goes to the button straight from the looking posture (arms spread): through
    the ready posture it swept an open lid of the inspection box over its contents.

    Args:
        arms: The arm controller.
        button: One of :data:`scenes.inspect_layout.BUTTONS`.
        belts_stopped: The panel's signal that no belt runs (the conveyor
            controller's output, read over the robot's I/O line).
    """
    x, y = BUTTONS[button]
    side = "left" if y > 0 else "right"
    cap = np.array([x, y, BUTTON_TOP])
    return _in_turn(
        [
            lambda: press(arms, side, cap, BUTTON_TRAVEL),
            lambda: run_phases(arms, [_WaitPhase(belts_stopped)], BELT_WAIT),
            lambda: park(arms, posture=look_posture()),
        ]
    )


def _in_turn(steps: list[Callable[[], ArmResult]]) -> ArmResult:
    """Run ``steps`` in turn until one does not succeed; its result (or the last one's)
    with the simulated time and physics steps of all that ran."""
    results = []
    for step in steps:
        results.append(step())
        if not results[-1].done:
            break
    last = results[-1]
    seconds = sum(result.result.sim_seconds for result in results)
    count = sum(result.result.steps for result in results)
    return ArmResult(replace(last.result, sim_seconds=seconds, steps=count), last.failure)
