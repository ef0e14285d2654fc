"""The robot's home configuration: torso down, arms tucked, grippers closed, head level."""

import mujoco

from robot_model.specs import ARM_JOINT_SUFFIXES, ARM_TUCKED_POSE

ROBOT_MODEL_NAME: str = "deictic_robot"
"""Model name of ``robot.xml``; dm_control prefixes attached elements with it and a slash."""

ROBOT_PREFIX: str = f"{ROBOT_MODEL_NAME}/"
"""Name prefix dm_control gives to the attached robot's elements."""


def home_targets(prefix: str) -> dict[str, float]:
    """Returns the home value of every posed joint, keyed by its full name.

    Args:
        prefix: Name prefix of the robot's elements in the compiled model ("" when the robot is
            loaded on its own, ``"deictic_robot/"`` when attached by dm_control).

    Returns:
        Joint name to position (radians or metres); each joint shares its name with the
        position actuator that drives it, except the gripper actuators (finger ``a``).
    """
    targets = {f"{prefix}torso_lift": 0.0, f"{prefix}head_pan": 0.0, f"{prefix}head_tilt": 0.0}
    for side, mirror in (("left", 1.0), ("right", -1.0)):
        for suffix, angle in zip(ARM_JOINT_SUFFIXES, ARM_TUCKED_POSE, strict=True):
            mirrored = mirror * angle if suffix.endswith(("roll", "yaw")) else angle
            targets[f"{prefix}{side}_{suffix}"] = mirrored
        targets[f"{prefix}{side}_finger_a"] = 0.0
        targets[f"{prefix}{side}_finger_b"] = 0.0
    return targets


def reset_to_home(model: mujoco.MjModel, data: mujoco.MjData, prefix: str) -> None:
    """Puts the robot's joints at home and holds them there with their position actuators.

    The base pose (free joint) is left as the scene defines it; wheel commands are zeroed.

    Args:
        model: Compiled model containing the robot.
        data: Its data, modified in place (``qpos``, ``qvel``, ``ctrl``), then forwarded.
        prefix: Name prefix of the robot's elements (see ``home_targets``).
    """
    for joint_name, position in home_targets(prefix).items():
        joint = model.joint(joint_name)
        data.qpos[joint.qposadr[0]] = position
        data.qvel[joint.dofadr[0]] = 0.0
        actuator_name = joint_name.replace("finger_a", "gripper")
        if not joint_name.endswith("finger_b"):
            data.ctrl[model.actuator(actuator_name).id] = position
    for side in ("left", "right"):
        data.ctrl[model.actuator(f"{prefix}{side}_wheel").id] = 0.0
    mujoco.mj_forward(model, data)
