"""Camera-to-base transforms by the robot's own forward kinematics.

A camera on the head sees points in its own frame; perception needs them in the base
frame. The transform comes from the model's fixed body offsets and the joint readings
of the chain between the base and the camera (head pan and tilt encoders, the torso
lift), never from the simulator's world poses of the bodies; the readings pass through
the sensor noise in force (:func:`encoder_readings`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import mujoco
import numpy as np

from perception.errors import UnknownSensorError
from robot_model.noise import joint_readings


@dataclass(frozen=True)
class Transform:
    """A rigid transform ``p -> rotation @ p + translation``.

    Attributes:
        rotation: ``(3, 3)`` rotation matrix.
        translation: ``(3,)`` translation, metres.
    """

    rotation: np.ndarray
    translation: np.ndarray

    def compose(self, other: Transform) -> Transform:
        """Return ``self`` after ``other`` (``other`` applied first)."""
        return Transform(
            self.rotation @ other.rotation, self.rotation @ other.translation + self.translation
        )

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Transform ``(n, 3)`` points (or any ``(..., 3)``).

        Written out per axis rather than as ``points @ rotation.T``: for a head image's
        cloud (76,800 points) that product goes through multi-threaded OpenBLAS, which took
        0.11 s on a busy 2-core machine against 0.01 s for these element-wise sums.
        """
        x, y, z = points[..., 0], points[..., 1], points[..., 2]
        rows = zip(self.rotation, self.translation, strict=True)
        return np.stack([r[0] * x + r[1] * y + r[2] * z + t for r, t in rows], axis=-1)


def rotation_matrix(quaternion: np.ndarray) -> np.ndarray:
    """Return the ``(3, 3)`` rotation matrix of a unit quaternion ``(w, x, y, z)``."""
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, np.asarray(quaternion, dtype=float))
    return matrix.reshape(3, 3)


def _offset(position: np.ndarray, quaternion: np.ndarray) -> Transform:
    return Transform(rotation_matrix(quaternion), np.asarray(position, dtype=float).copy())


def chain_joints(model: mujoco.MjModel, camera: str, base_body: str) -> list[str]:
    """Return the names of the joints between ``base_body`` and ``camera``, base first.

    Raises:
        UnknownSensorError: If the camera or body is missing or not below the base.
    """
    return [
        model.joint(j).name
        for body in _chain(model, camera, base_body)
        for j in _joints(model, body)
    ]


def _chain(model: mujoco.MjModel, camera: str, base_body: str) -> list[int]:
    camera_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
    base_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, base_body)
    if camera_id < 0 or base_id < 0:
        raise UnknownSensorError(f"no camera {camera!r} or body {base_body!r} in the model")
    bodies = []
    body = int(model.cam_bodyid[camera_id])
    while body != base_id:
        if body == 0:
            raise UnknownSensorError(f"camera {camera!r} is not carried by {base_body!r}")
        bodies.append(body)
        body = int(model.body_parentid[body])
    return bodies[::-1]


def _joints(model: mujoco.MjModel, body: int) -> range:
    start = int(model.body_jntadr[body])
    return range(start, start + int(model.body_jntnum[body])) if start >= 0 else range(0)


def encoder_readings(
    model: mujoco.MjModel, data: mujoco.MjData, addresses: Mapping[str, int]
) -> dict[str, float]:
    """Return the encoder reading of each joint (radians or metres) as the sensors in
    force report them.

    Args:
        model: The compiled model (joint types).
        data: The simulation data.
        addresses: Sensor-data address of each joint's encoder, by joint name.
    """
    names = list(addresses)
    prismatic = np.array(
        [model.jnt_type[model.joint(name).id] == mujoco.mjtJoint.mjJNT_SLIDE for name in names],
        dtype=bool,
    )
    readings = joint_readings(data.sensordata[list(addresses.values())], prismatic)
    return {name: float(value) for name, value in zip(names, readings, strict=True)}


def camera_in_base(
    model: mujoco.MjModel, camera: str, base_body: str, joints: Mapping[str, float]
) -> Transform:
    """Return the pose of ``camera`` in the frame of ``base_body``.

    Args:
        model: The compiled model (fixed offsets, joint axes).
        camera: Camera name.
        base_body: Name of the base body.
        joints: Reading of every hinge or slide joint of the chain, by joint name
            (radians or metres); see :func:`chain_joints`.

    Returns:
        The transform from camera-frame points to base-frame points.

    Raises:
        UnknownSensorError: If a joint reading is missing or a joint is not a hinge or slide.
    """
    pose = Transform(np.eye(3), np.zeros(3))
    for body in _chain(model, camera, base_body):
        pose = pose.compose(_offset(model.body_pos[body], model.body_quat[body]))
        for joint in _joints(model, body):
            name = model.joint(joint).name
            if name not in joints:
                raise UnknownSensorError(f"no reading of joint {name!r} for camera {camera!r}")
            value = joints[name] - float(model.qpos0[model.jnt_qposadr[joint]])
            axis, anchor = model.jnt_axis[joint], model.jnt_pos[joint]
            if model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_HINGE:
                turn = np.zeros(4)
                mujoco.mju_axisAngle2Quat(turn, axis, value)
                rotation = rotation_matrix(turn)
                motion = Transform(rotation, anchor - rotation @ anchor)
            elif model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_SLIDE:
                motion = Transform(np.eye(3), axis * value)
            else:
                raise UnknownSensorError(f"joint {name!r} is neither a hinge nor a slide")
            pose = pose.compose(motion)
    camera_id = model.camera(camera).id
    return pose.compose(_offset(model.cam_pos[camera_id], model.cam_quat[camera_id]))


class EncoderChain:
    """The pose of a camera in the base frame, from the encoders of its kinematic chain.

    Every joint between the base and the camera (torso lift, head pan and tilt) must have
    a ``<joint>_encoder`` joint-position sensor; the pose is :func:`camera_in_base` of
    those readings.

    Args:
        model: The compiled model.
        camera: Camera name (with the robot's prefix).
        base_body: Name of the base body.

    Raises:
        UnknownSensorError: If the camera, the base or a joint's encoder is missing.
    """

    def __init__(self, model: mujoco.MjModel, camera: str, base_body: str) -> None:
        self.model = model
        self.camera = camera
        self.base_body = base_body
        self._addresses: dict[str, int] = {}
        for joint in chain_joints(model, camera, base_body):
            sensor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, joint + "_encoder")
            if sensor < 0:
                raise UnknownSensorError(f"joint {joint!r} of camera {camera!r} has no encoder")
            self._addresses[joint] = int(model.sensor_adr[sensor])

    def pose(self, data: mujoco.MjData) -> Transform:
        """Return the camera-to-base transform at the current encoder readings."""
        joints = encoder_readings(self.model, data, self._addresses)
        return camera_in_base(self.model, self.camera, self.base_body, joints)
