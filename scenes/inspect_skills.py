"""The robot's skills at the inspection cell, on top of the arm skills.

:func:`approach_lid` brings a hand in front of and above a lid before a lid skill
(:mod:`skills.arm.lid`); :func:`carry_box` carries a closed box between both palms from
one belt place to another (:mod:`skills.arm.bimanual`), the base standing still: the
outgoing belts' positions 0 lie nearer the robot than the inspection position, where
both hands reach them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from scenes.inspect_layout import BOX_HALF, look_posture
from skills.arm.arms import Arms
from skills.arm.bimanual import lift_box, put_box
from skills.arm.ik import HandTarget, hand_rotation
from skills.arm.lid import HAND_PITCH
from skills.arm.motion import MovePhase, run_phases
from skills.arm.park import park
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

    The arms park in the ready posture, lift the box between the palms
    (:func:`skills.arm.bimanual.lift_box`, squares to the belts), put it down
    (:func:`skills.arm.bimanual.put_box`) and spread to the looking posture.

    Args:
        arms: The arm controller.
        start: ``(3,)`` the box's centre as seen, base frame, metres.
        target: ``(3,)`` where its centre is put, base frame, metres.

    Returns:
        The first step that did not succeed (refused ``UNREACHABLE`` before moving, a
        failed lift or put), or the last one, with the simulated time of all of them.
    """
    steps = [park(arms)]
    if steps[-1].done:
        steps.append(lift_box(arms, np.asarray(start, dtype=float), 0.0, BOX_HALF))
    if steps[-1].done:
        steps.append(put_box(arms, np.asarray(target, dtype=float), 0.0))
    if steps[-1].done:
        steps.append(park(arms, posture=look_posture()))
    last = steps[-1]
    seconds = sum(step.result.sim_seconds for step in steps)
    count = sum(step.result.steps for step in steps)
    return ArmResult(replace(last.result, sim_seconds=seconds, steps=count), last.failure)
