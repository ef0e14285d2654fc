"""Moving the base along a row of work (a table's places, a board's columns) to a stance.

A *stance* is where the base stands to work on part of a row: a position and a heading in
the odometry frame, computed from what the robot perceives of the row (a point on it and
the direction into it, in the base frame) and the current odometry pose. The base gets
there by differential drive only: it backs off the row, turns to drive parallel to it,
drives along, turns back to face it, and approaches (:func:`drive_to_stance`), each leg a
``skills.base`` skill tracking a line in the odometry frame.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np

from skills.base.drive import DriveStraight
from skills.base.mobile_base import MobileBase
from skills.base.odometry import Odometry, wrap_angle
from skills.base.turn import TurnInPlace
from skills.result import SkillResult, SkillStatus

BACK_OFF = 0.12
"""Distance the base backs away from the row before it turns along it, metres: the hands
held in front of it then sweep clear of the row while the base turns."""
SKILL_BUDGET = 10.0
"""Simulated-time budget of each leg of the move, seconds."""


@dataclasses.dataclass(frozen=True)
class Stance:
    """A base pose in the odometry frame.

    Attributes:
        x: Position along the odometry frame's x, metres.
        y: Position along its y, metres.
        heading: Heading, radians (counter-clockwise from the frame's x).
    """

    x: float
    y: float
    heading: float

    def ahead(self, distance: float) -> tuple[float, float]:
        """The point ``distance`` metres ahead of the stance (behind if negative)."""
        return (
            self.x + distance * math.cos(self.heading),
            self.y + distance * math.sin(self.heading),
        )


def stance_in_odometry(odometry: Odometry, position: np.ndarray, heading: float) -> Stance:
    """Return the stance at base-frame ``position`` (shape (2,), metres) and ``heading``
    (radians, relative to the base's heading now) in the odometry frame."""
    cos, sin = math.cos(odometry.heading), math.sin(odometry.heading)
    x, y = float(position[0]), float(position[1])
    return Stance(
        odometry.x + cos * x - sin * y, odometry.y + sin * x + cos * y, odometry.heading + heading
    )


def drive_to_stance(base: MobileBase, target: Stance, back_off: float = BACK_OFF) -> SkillResult:
    """Back off the row, drive along it and approach ``target`` (a stance facing the row).

    The back-off leg runs along the base's heading now, the approach along the target's;
    the leg along the row joins the two backed-off points.

    Returns:
        The sum of the legs' results; failed at the first leg that is not done.
    """
    odometry = base.odometry
    start = Stance(odometry.x, odometry.y, odometry.heading)
    backed, before = start.ahead(-back_off), target.ahead(-back_off)
    along = math.atan2(before[1] - backed[1], before[0] - backed[0])
    length = math.hypot(before[0] - backed[0], before[1] - backed[1])
    io = base.base_io
    legs: list[Callable[[], object]] = [
        lambda: DriveStraight(io, odometry, -back_off, (start.x, start.y), start.heading),
        lambda: TurnInPlace(io, odometry, wrap_angle(along - odometry.heading), backed),
        lambda: DriveStraight(io, odometry, length, backed, along),
        lambda: TurnInPlace(io, odometry, wrap_angle(target.heading - odometry.heading), before),
        lambda: DriveStraight(io, odometry, back_off, before, target.heading),
    ]
    seconds, steps = 0.0, 0
    for leg in legs:
        result = base.runner.run(leg(), SKILL_BUDGET)
        seconds += result.sim_seconds
        steps += result.steps
        if not result.done:
            return SkillResult(SkillStatus.FAILED, result.reason, seconds, steps)
    return SkillResult(SkillStatus.DONE, "", seconds, steps)
