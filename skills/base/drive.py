"""Drive straight by a distance along a line, tracking a jerk-limited distance profile."""

import math

from robot_model.specs import (
    DRIVE_MAX_ACCELERATION,
    DRIVE_MAX_JERK,
    DRIVE_MAX_SPEED,
    ROLLING_RADIUS,
    WHEEL_TRACK,
)
from skills.base.io import BaseIO
from skills.base.odometry import Odometry, wrap_angle
from skills.base.tracking import ProfileTrackingSkill

ALONG_TRACK_GAIN: float = 12.0
"""Speed command per metre of along-track error, in 1/s."""

HEADING_GAIN: float = 8.0
"""Yaw rate command per radian of heading error, in 1/s."""

CROSS_TRACK_GAIN: float = 12.0
"""Yaw rate command per metre of cross-track error, in rad/(m s)."""

POSITION_TOLERANCE: float = 0.0005
"""Along-track error under which the drive counts as settled, in metres."""

HEADING_TOLERANCE: float = math.radians(0.1)
"""Heading error under which the drive counts as settled, in radians."""


class DriveStraight(ProfileTrackingSkill):
    """Drives the base by a signed distance along a straight line, then stops on it.

    The line passes through ``origin`` with direction ``heading``; by default it is the current
    odometry pose, so the skill drives ``distance`` straight ahead (backwards if negative). The
    commanded speed is the profile speed plus feedback on the along-track error; the commanded
    yaw rate steers onto the line from the heading and cross-track errors. Both become wheel
    velocity commands through the differential-drive kinematics.

    Args:
        base_io: Sensor and actuator access of the base.
        odometry: Pose estimate, shared with the other skills of the same robot.
        distance: Signed distance to drive along the line from the line origin, in metres.
        origin: ``(x, y)`` of the line origin in the odometry frame, in metres.
        heading: Direction of the line in the odometry frame, in radians.
    """

    def __init__(
        self,
        base_io: BaseIO,
        odometry: Odometry,
        distance: float,
        origin: tuple[float, float] | None = None,
        heading: float | None = None,
    ) -> None:
        super().__init__(base_io, odometry, DRIVE_MAX_SPEED, DRIVE_MAX_ACCELERATION, DRIVE_MAX_JERK)
        self.distance = distance
        self._origin = origin
        self._heading = heading
        self._line = (0.0, 0.0, 0.0, 1.0, 0.0)

    def _prepare(self) -> None:
        x, y = self._origin if self._origin is not None else (self.odometry.x, self.odometry.y)
        heading = self._heading if self._heading is not None else self.odometry.heading
        heading = self.odometry.heading + wrap_angle(heading - self.odometry.heading)
        self._line = (x, y, heading, math.cos(heading), math.sin(heading))

    def _errors(self, reference: float) -> tuple[float, float, float]:
        x0, y0, heading, cos_heading, sin_heading = self._line
        dx, dy = self.odometry.x - x0, self.odometry.y - y0
        along = reference - (dx * cos_heading + dy * sin_heading)
        cross = dy * cos_heading - dx * sin_heading
        return along, cross, heading - self.odometry.heading

    def _measure(self) -> float:
        x0, y0, _, cos_heading, sin_heading = self._line
        return (self.odometry.x - x0) * cos_heading + (self.odometry.y - y0) * sin_heading

    def _target(self) -> float:
        return self.distance

    def _command(self, reference: float, reference_velocity: float) -> None:
        along, cross, heading_error = self._errors(reference)
        speed = reference_velocity + ALONG_TRACK_GAIN * along
        direction = 1.0 if speed >= 0.0 else -1.0
        yaw_rate = HEADING_GAIN * heading_error - direction * CROSS_TRACK_GAIN * cross
        half_track = 0.5 * WHEEL_TRACK * yaw_rate
        self.base_io.command_wheels(
            (speed - half_track) / ROLLING_RADIUS, (speed + half_track) / ROLLING_RADIUS
        )

    def _settled(self, reference: float) -> bool:
        along, _, heading_error = self._errors(reference)
        return abs(along) < POSITION_TOLERANCE and abs(heading_error) < HEADING_TOLERANCE
