"""Turn in place by an angle, tracking a jerk-limited heading profile."""

import math

from robot_model.specs import (
    ROLLING_RADIUS,
    TURN_MAX_ACCELERATION,
    TURN_MAX_JERK,
    TURN_MAX_RATE,
    WHEEL_TRACK,
)
from skills.base.io import BaseIO
from skills.base.odometry import Odometry
from skills.base.tracking import ProfileTrackingSkill

HEADING_GAIN: float = 10.0
"""Yaw rate command per radian of heading error, in 1/s."""

HOLD_GAIN: float = 6.0
"""Speed command per metre of position error along the heading, in 1/s."""

HEADING_TOLERANCE: float = math.radians(0.05)
"""Heading error under which the turn counts as settled, in radians."""


class TurnInPlace(ProfileTrackingSkill):
    """Turns the base in place by a signed angle (counter-clockwise positive).

    The commanded yaw rate is the profile rate plus feedback on the IMU heading error; a small
    speed command along the heading holds the base centre on the point where the turn started
    (or a given point). Both become wheel velocity commands through the differential-drive
    kinematics.

    Args:
        base_io: Sensor and actuator access of the base.
        odometry: Pose estimate, shared with the other skills of the same robot.
        angle: Signed angle to turn by, in radians.
        hold_point: ``(x, y)`` to hold in the odometry frame, in metres; the current estimate
            by default.
    """

    def __init__(
        self,
        base_io: BaseIO,
        odometry: Odometry,
        angle: float,
        hold_point: tuple[float, float] | None = None,
    ) -> None:
        super().__init__(base_io, odometry, TURN_MAX_RATE, TURN_MAX_ACCELERATION, TURN_MAX_JERK)
        self.angle = angle
        self._hold_point = hold_point
        self._hold = (0.0, 0.0)
        self._target_heading = 0.0

    def _prepare(self) -> None:
        self._hold = (
            self._hold_point if self._hold_point is not None else (self.odometry.x, self.odometry.y)
        )
        self._target_heading = self.odometry.heading + self.angle

    def _measure(self) -> float:
        return self.odometry.heading

    def _target(self) -> float:
        return self._target_heading

    def _command(self, reference: float, reference_velocity: float) -> None:
        heading = self.odometry.heading
        yaw_rate = reference_velocity + HEADING_GAIN * (reference - heading)
        along = (self._hold[0] - self.odometry.x) * math.cos(heading) + (
            self._hold[1] - self.odometry.y
        ) * math.sin(heading)
        speed = HOLD_GAIN * along
        half_track = 0.5 * WHEEL_TRACK * yaw_rate
        self.base_io.command_wheels(
            (speed - half_track) / ROLLING_RADIUS, (speed + half_track) / ROLLING_RADIUS
        )

    def _settled(self, reference: float) -> bool:
        return abs(reference - self.odometry.heading) < HEADING_TOLERANCE
