"""Sensor and actuator access of the mobile base, by addresses resolved once.

Everything a base controller may know about the world goes through this class: wheel encoders,
the IMU, range finders and bumper touch sensors. It never reads body or joint poses. Readings
pass through the sensor noise in force (:func:`robot_model.noise.active`), if any.
"""

import math

import mujoco

from robot_model import noise
from robot_model.specs import BUMPER_NAMES, RANGEFINDER_NAMES
from skills.errors import SkillParameterError


def sensor_address(model: mujoco.MjModel, name: str) -> int:
    """Returns the index of sensor ``name``'s first value in ``data.sensordata``.

    Raises:
        SkillParameterError: If the model has no such sensor.
    """
    sensor_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
    if sensor_id < 0:
        raise SkillParameterError(f"the model has no sensor named {name!r}")
    return int(model.sensor_adr[sensor_id])


def actuator_id(model: mujoco.MjModel, name: str) -> int:
    """Returns the index of actuator ``name`` in ``data.ctrl``.

    Raises:
        SkillParameterError: If the model has no such actuator.
    """
    index = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
    if index < 0:
        raise SkillParameterError(f"the model has no actuator named {name!r}")
    return index


class BaseIO:
    """Reads the base's sensors and writes its wheel velocity commands.

    Args:
        model: Compiled model containing the robot.
        data: Its simulation data.
        prefix: Name prefix of the robot's elements ("" for ``robot.xml`` alone,
            ``"deictic_robot/"`` when attached by dm_control).

    Raises:
        SkillParameterError: If a sensor or actuator of the base is missing.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, prefix: str) -> None:
        self.model = model
        self.data = data
        self._left_encoder = sensor_address(model, f"{prefix}left_wheel_encoder")
        self._right_encoder = sensor_address(model, f"{prefix}right_wheel_encoder")
        self._orientation = sensor_address(model, f"{prefix}imu_orientation")
        self._ranges = tuple(sensor_address(model, prefix + name) for name in RANGEFINDER_NAMES)
        bumpers = [sensor_address(model, prefix + name) for name in BUMPER_NAMES]
        if bumpers != list(range(bumpers[0], bumpers[0] + len(bumpers))):
            raise SkillParameterError("bumper touch sensors must be declared consecutively")
        self._bumper_slice = slice(bumpers[0], bumpers[0] + len(bumpers))
        self._left_wheel = actuator_id(model, f"{prefix}left_wheel")
        self._right_wheel = actuator_id(model, f"{prefix}right_wheel")

    def wheel_angles(self) -> tuple[float, float]:
        """Returns the left and right wheel encoder angles, in radians."""
        sensordata = self.data.sensordata
        left, right = float(sensordata[self._left_encoder]), float(sensordata[self._right_encoder])
        model = noise.active()
        if model is None:
            return left, right
        return model.encoder(left), model.encoder(right)

    def imu_yaw(self) -> float:
        """Returns the IMU heading (yaw about world z), in radians, within one turn of zero."""
        w, x, y, z = self.data.sensordata[self._orientation : self._orientation + 4]
        yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
        model = noise.active()
        if model is None:
            return yaw
        return (yaw + model.imu_heading_error(self.data.time) + math.pi) % (2.0 * math.pi) - math.pi

    def correct_heading(self, error: float) -> bool:
        """Removes a heading error measured against landmarks from the IMU's output.

        An ideal IMU (no noise in force) has no error to remove.

        Args:
            error: The IMU heading minus the landmarks' heading, in radians.

        Returns:
            Whether the IMU took the correction.
        """
        model = noise.active()
        if model is None:
            return False
        model.correct_heading(error)
        return True

    def imu_uprightness(self) -> float:
        """Returns the cosine of the angle between the IMU's up axis and the world vertical."""
        _, x, y, _ = self.data.sensordata[self._orientation : self._orientation + 4]
        return float(1.0 - 2.0 * (x * x + y * y))

    def range(self, index: int) -> float:
        """Returns one range finder reading, in metres, or -1 when its ray hits nothing.

        Args:
            index: Range finder index, counter-clockwise from the front, 45 degrees apart.
        """
        reading = float(self.data.sensordata[self._ranges[index]])
        model = noise.active()
        return reading if model is None else model.range(reading)

    def bumper_force(self) -> float:
        """Returns the largest normal force on any bumper segment, in newtons."""
        return float(self.data.sensordata[self._bumper_slice].max())

    def command_wheels(self, left: float, right: float) -> None:
        """Sets the wheel velocity commands, in rad/s (clamped by the actuators' ctrlrange)."""
        ctrl = self.data.ctrl
        ctrl[self._left_wheel] = left
        ctrl[self._right_wheel] = right
