"""One robot camera's pixels as points in the robot's levelled base frame.

The camera renders RGB and depth (:mod:`perception.camera`); each pixel is
back-projected with its depth, carried into the base frame by the robot's forward
kinematics over the encoders of the chain between base and camera (head pan and tilt,
torso lift: :mod:`perception.kinematics`), and levelled by the IMU: the base's roll
and pitch are taken out, its heading kept, so the *levelled base frame* has its origin
at the base origin, +z straight up and +x along the base's heading projected onto the
floor.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from perception.camera import CameraRenderer, camera_points
from perception.errors import UnknownSensorError
from perception.kinematics import (
    Transform,
    camera_in_base,
    chain_joints,
    encoder_readings,
    rotation_matrix,
)


@dataclass(frozen=True)
class Capture:
    """One camera frame in the levelled base frame.

    Attributes:
        rgb: ``(height, width, 3)`` uint8 colour image.
        points: ``(height, width, 3)`` levelled base-frame point of each pixel, metres.
        seen: ``(height, width)`` bool: the pixel sees a surface within range.
        camera_position: ``(3,)`` the camera's optical centre, levelled base frame, metres.
        pixel_size: Size of one pixel per metre of depth (``1 / focal``), metres/metre.
    """

    rgb: np.ndarray
    points: np.ndarray
    seen: np.ndarray
    camera_position: np.ndarray
    pixel_size: float


def _sensor_address(model: mujoco.MjModel, name: str) -> int:
    index = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
    if index < 0:
        raise UnknownSensorError(f"the model has no sensor {name!r}")
    return int(model.sensor_adr[index])


def levelling(world_from_base: np.ndarray) -> np.ndarray:
    """Return the ``(3, 3)`` rotation from base axes to levelled axes.

    Args:
        world_from_base: ``(3, 3)`` the base's orientation (from the IMU).

    Returns:
        The base's roll and pitch without its heading: the world orientation turned
        back about +z by the heading of the base's +x axis.
    """
    heading = np.arctan2(world_from_base[1, 0], world_from_base[0, 0])
    cos, sin = np.cos(-heading), np.sin(-heading)
    unturn = np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])
    return unturn @ world_from_base


class LevelledCamera:
    """Renders one camera of the robot and returns levelled base-frame points.

    Args:
        model: The compiled model.
        prefix: Name prefix of the robot's elements (``""`` for a bare model).
        camera: Camera name, without the prefix.
        width: Image width, pixels.
        height: Image height, pixels.
        max_range: Depths beyond this see nothing, metres.

    Raises:
        UnknownSensorError: If the camera, the base body, the IMU orientation sensor or
            an encoder (``<joint>_encoder``) of a chain joint is missing.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        prefix: str,
        camera: str,
        width: int = 320,
        height: int = 240,
        max_range: float = 3.0,
    ) -> None:
        if max_range <= 0:
            raise ValueError(f"max_range must be positive, got {max_range}")
        self.model = model
        self.camera = prefix + camera
        self.renderer = CameraRenderer(model, width, height)
        self.intrinsics = self.renderer.intrinsics(self.camera)
        self.max_range = max_range
        self._base = prefix + "base"
        self._orientation = _sensor_address(model, prefix + "imu_orientation")
        imu_site = model.sensor(prefix + "imu_orientation").objid[0]
        self._imu_in_base = rotation_matrix(model.site_quat[imu_site])
        self._encoders = {
            joint: _sensor_address(model, joint + "_encoder")
            for joint in chain_joints(model, self.camera, self._base)
        }

    def close(self) -> None:
        """Free the rendering context."""
        self.renderer.close()

    def level(self, data: mujoco.MjData) -> np.ndarray:
        """Return the ``(3, 3)`` rotation from base axes to levelled axes, by the IMU."""
        quaternion = data.sensordata[self._orientation : self._orientation + 4]
        return levelling(rotation_matrix(quaternion) @ self._imu_in_base.T)

    def pose(self, data: mujoco.MjData) -> Transform:
        """Return the camera's pose in the levelled base frame, from encoders and IMU."""
        joints = encoder_readings(self.model, data, self._encoders)
        level = Transform(self.level(data), np.zeros(3))
        return level.compose(camera_in_base(self.model, self.camera, self._base, joints))

    def capture(self, data: mujoco.MjData) -> Capture:
        """Render the camera and back-project every pixel into the levelled base frame."""
        rgb, depth = self.renderer.render_rgbd(data, self.camera)
        pose = self.pose(data)
        cloud = camera_points(depth, self.intrinsics).reshape(-1, 3).astype(float)
        points = pose.apply(cloud).reshape(*depth.shape, 3)
        seen = (depth > 0) & (depth < self.max_range)
        return Capture(rgb, points, seen, pose.translation.copy(), 1.0 / self.intrinsics.focal)
