"""Calibration of the loaded rolling radius of the wheels from range finder measurements.

Under load the tyres sink slightly into the floor, so the wheel centre advances a little less
than ``WHEEL_RADIUS`` per radian. The robot measures the actual ratio by driving straight at a
wall: the change of the front range finder reading divided by the mean wheel encoder change is
the rolling radius. The result is stored as ``robot_model.specs.ROLLING_RADIUS``.
"""

from robot_model.specs import FRONT_RANGEFINDER
from skills.base.drive import DriveStraight
from skills.base.odometry import Odometry
from skills.errors import SkillError
from skills.runner import SkillRunner


class CalibrationError(SkillError):
    """Raised when a calibration run cannot measure what it needs."""


def calibrate_rolling_radius(runner: SkillRunner, odometry: Odometry, distance: float) -> float:
    """Drives straight towards a wall in front and measures the loaded rolling radius.

    Args:
        runner: Runner of the robot's skills.
        odometry: Pose estimate of the robot (used by the drive skill).
        distance: Signed distance to drive, in metres; the wall must stay in range and clear of
            the bumper.

    Returns:
        Wheel centre travel per radian of mean wheel rotation, in metres per radian.

    Raises:
        CalibrationError: If the front range finder sees no wall, the drive does not finish,
            or the wheels do not turn.
    """
    base_io = runner.base_io
    range_before = base_io.range(FRONT_RANGEFINDER)
    left_before, right_before = base_io.wheel_angles()
    result = runner.run(DriveStraight(base_io, odometry, distance))
    range_after = base_io.range(FRONT_RANGEFINDER)
    left_after, right_after = base_io.wheel_angles()
    if min(range_before, range_after) < 0.0:
        raise CalibrationError("the front range finder sees no wall")
    if not result.done:
        raise CalibrationError(f"the calibration drive did not finish: {result.reason}")
    rotation = 0.5 * ((left_after - left_before) + (right_after - right_before))
    if rotation == 0.0:
        raise CalibrationError("the wheels did not turn")
    return (range_before - range_after) / rotation
