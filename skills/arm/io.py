"""Sensor and actuator access of the two arms and grippers, by addresses resolved once.

Everything an arm controller may know goes through this class: joint encoders, gripper finger
encoders and fingertip touch sensors. It never reads body poses or contacts. Readings pass
through the sensor noise in force (:func:`robot_model.noise.active`), if any.
"""

import mujoco
import numpy as np

from robot_model.noise import joint_readings, slide_reading, touch_readings
from robot_model.specs import ARM_JOINT_SUFFIXES
from skills.arm.ik import SIDES
from skills.base.io import actuator_id, sensor_address
from skills.errors import SkillParameterError

_HINGES = np.zeros(len(SIDES) * len(ARM_JOINT_SUFFIXES), dtype=bool)
"""Every arm joint is a hinge."""


class ArmIO:
    """Reads the arms' encoders and touch sensors and writes their position commands.

    Joint vectors have shape (14,), left arm then right arm, as in ``skills.arm.ik``.

    Args:
        model: Compiled model containing the robot.
        data: Its simulation data.
        prefix: Name prefix of the robot's elements ("" alone, ``"deictic_robot/"`` attached).

    Raises:
        SkillParameterError: If a sensor or actuator of the arms is missing.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, prefix: str) -> None:
        self.model = model
        self.data = data
        names = [f"{prefix}{side}_{suffix}" for side in SIDES for suffix in ARM_JOINT_SUFFIXES]
        self._encoders = np.array([sensor_address(model, f"{n}_encoder") for n in names])
        self._joint_actuators = np.array([actuator_id(model, n) for n in names])
        self._grippers = {s: actuator_id(model, f"{prefix}{s}_gripper") for s in SIDES}
        self._gripper_encoders = {
            s: sensor_address(model, f"{prefix}{s}_gripper_encoder") for s in SIDES
        }
        self._touch = {
            s: np.array(
                [
                    sensor_address(model, f"{prefix}{s}_fingertip_a"),
                    sensor_address(model, f"{prefix}{s}_fingertip_b"),
                ]
            )
            for s in SIDES
        }
        self._torso_encoder = sensor_address(model, f"{prefix}torso_lift_encoder")
        actuators = self._joint_actuators
        self.stiffness = np.array(model.actuator_gainprm[actuators, 0])
        """Position gain of each arm joint actuator, shape (14,), in N m/rad."""
        self.damping = -np.array(model.actuator_biasprm[actuators, 2])
        """Velocity gain of each arm joint actuator, shape (14,), in N m s/rad."""
        self.ctrl_low = np.array(model.actuator_ctrlrange[actuators, 0])
        self.ctrl_high = np.array(model.actuator_ctrlrange[actuators, 1])
        self.gripper_limit = float(model.actuator_ctrlrange[self._grippers["left"], 1])
        """Largest finger travel of a gripper, in metres."""
        if np.any(self.stiffness <= 0.0):
            raise SkillParameterError("arm joint actuators must be position servos")

    def joint_positions(self) -> np.ndarray:
        """Returns the arm joint encoder readings, shape (14,), in radians."""
        return joint_readings(self.data.sensordata[self._encoders], _HINGES)

    def torso_lift(self) -> float:
        """Returns the torso lift encoder reading, in metres."""
        return self._slide(self._torso_encoder)

    def gripper_opening(self, side: str) -> float:
        """Returns the travel of one finger of a gripper from closed, in metres."""
        return self._slide(self._gripper_encoders[side])

    def _slide(self, address: int) -> float:
        return slide_reading(float(self.data.sensordata[address]))

    def fingertip_forces(self, side: str) -> tuple[float, float]:
        """Returns the normal forces on the two fingertip touch sensors of a hand, in newtons."""
        a, b = touch_readings(self.data.sensordata[self._touch[side]]).tolist()
        return a, b

    def command_joints(self, ctrl: np.ndarray) -> None:
        """Sets the arm joint position commands, shape (14,), in radians (clipped to range)."""
        self.data.ctrl[self._joint_actuators] = np.minimum(
            np.maximum(ctrl, self.ctrl_low), self.ctrl_high
        )  # np.clip, without its overhead on 14 values

    def command_gripper(self, side: str, opening: float) -> None:
        """Sets a gripper's finger position command, in metres from closed."""
        self.data.ctrl[self._grippers[side]] = opening

    def gripper_command(self, side: str) -> float:
        """Returns a gripper's current finger position command, in metres from closed."""
        return float(self.data.ctrl[self._grippers[side]])
