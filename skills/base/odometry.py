"""Dead-reckoning pose estimate of the base from wheel encoders and the IMU heading."""

import math

from robot_model.specs import ROLLING_RADIUS
from skills.base.io import BaseIO


def wrap_angle(angle: float) -> float:
    """Wraps an angle to ``[-pi, pi)``.

    Args:
        angle: Angle, in radians.

    Returns:
        The equivalent angle in ``[-pi, pi)``, in radians.
    """
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


class Odometry:
    """Planar pose estimate ``(x, y, heading)`` in the world frame of a known start pose.

    Each ``update`` integrates the mean wheel travel measured by the encoders along the mean of
    the previous and current IMU headings. The heading itself is the IMU orientation output,
    unwrapped so that it is continuous over many turns.

    Args:
        base_io: Sensor access of the base.
        x: Known start position along world x, in metres.
        y: Known start position along world y, in metres.
    """

    def __init__(self, base_io: BaseIO, x: float, y: float) -> None:
        self._base_io = base_io
        self.x = x
        self.y = y
        self._left, self._right = base_io.wheel_angles()
        self.heading = base_io.imu_yaw()
        self.last_travel = 0.0
        """Distance travelled during the last update, in metres."""
        self.last_rotation = 0.0
        """Heading change during the last update, in radians."""

    def update(self) -> None:
        """Integrates the motion since the previous update from the current sensor readings."""
        left, right = self._base_io.wheel_angles()
        travel = 0.5 * ROLLING_RADIUS * ((left - self._left) + (right - self._right))
        self._left, self._right = left, right
        heading = self.heading + wrap_angle(self._base_io.imu_yaw() - self.heading)
        mid_heading = 0.5 * (self.heading + heading)
        self.x += travel * math.cos(mid_heading)
        self.y += travel * math.sin(mid_heading)
        self.last_travel = travel
        self.last_rotation = heading - self.heading
        self.heading = heading
