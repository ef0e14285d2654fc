"""All-round views of the head cameras: coloured markers located by depth.

Each head camera renders RGB and depth (:mod:`perception.camera`); the pixels of a
marker colour (:mod:`perception.colour`, OpenCV HSV ranges) are back-projected with
their depth, carried into the base frame by the robot's forward kinematics
(:mod:`perception.kinematics`, head encoders) and levelled by the IMU orientation into
compass-aligned axes (east, north, up) with the origin at the base. Points of one colour
closer than :data:`CLUSTER_RADIUS` to each other belong to one marker, a vertical
cylinder whose axis is estimated from the median visible point pushed back by the
cylinder's radius.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from perception.camera import CameraRenderer, masked_points
from perception.colour import colour_mask
from perception.errors import UnknownSensorError
from perception.kinematics import (
    Transform,
    camera_in_base,
    chain_joints,
    encoder_readings,
    rotation_matrix,
)
from robot_model import noise
from robot_model.noise import yaw_rotation

CLUSTER_RADIUS = 0.6
"""Largest horizontal distance between a marker's nearest point and its others, metres."""
MIN_RANGE = 0.35
"""Points nearer the base axis than this are the robot itself, metres."""


@dataclass(frozen=True)
class MarkerSpec:
    """What a marker looks like.

    Attributes:
        colour: Its colour name in :data:`perception.colour.COLOUR_RANGES`.
        radius: Radius of the vertical cylinder, metres.
        min_height: Lowest height above the floor where its pixels count, metres.
    """

    colour: str
    radius: float
    min_height: float = 0.0


@dataclass(frozen=True)
class Marker:
    """One marker the cameras see.

    Attributes:
        colour: Its colour name.
        east: Offset of its axis east of the base origin, metres.
        north: Offset of its axis north of the base origin, metres.
        pixels: Pixels it covers over all views.
    """

    colour: str
    east: float
    north: float
    pixels: int


def _sensor(model: mujoco.MjModel, name: str) -> int:
    index = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
    if index < 0:
        raise UnknownSensorError(f"the model has no sensor {name!r}")
    return int(model.sensor_adr[index])


class HeadViews:
    """Renders the head cameras and finds the markers they see.

    Args:
        model: The compiled model.
        prefix: Name prefix of the robot's elements.
        cameras: Head camera names, without the prefix.
        width: Image width, pixels.
        height: Image height, pixels.
        window: ``(first_row, rows)`` of the sensor rows read out, or ``None`` for all
            (:class:`perception.camera.CameraRenderer`).

    Raises:
        UnknownSensorError: If a camera or a sensor of the kinematic chain is missing.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        prefix: str,
        cameras: Sequence[str],
        width: int = 160,
        height: int = 120,
        window: tuple[int, int] | None = None,
    ) -> None:
        self.model = model
        self.prefix = prefix
        self.cameras = [prefix + name for name in cameras]
        self.renderer = CameraRenderer(model, width, height, window)
        self._base = prefix + "base"
        self._orientation = _sensor(model, prefix + "imu_orientation")
        imu_site = model.sensor(prefix + "imu_orientation").objid[0]
        self._imu_in_base = rotation_matrix(model.site_quat[imu_site])
        joints = sorted({j for c in self.cameras for j in chain_joints(model, c, self._base)})
        self._encoders = {joint: self._encoder(joint) for joint in joints}
        self._intrinsics = {c: self.renderer.intrinsics(c) for c in self.cameras}

    def _encoder(self, joint: str) -> int:
        """Sensor-data address of a joint's encoder.

        Raises:
            UnknownSensorError: If the joint has no encoder (a servo's command is not a
                measurement, so there is no fallback).
        """
        encoder = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SENSOR, joint + "_encoder")
        if encoder < 0:
            raise UnknownSensorError(f"joint {joint!r} of the camera chain has no encoder")
        return int(self.model.sensor_adr[encoder])

    def close(self) -> None:
        """Free the rendering context."""
        self.renderer.close()

    def level(self, data: mujoco.MjData) -> np.ndarray:
        """Return the ``(3, 3)`` rotation from base axes to (east, north, up), by the IMU
        (its orientation sensor, turned from the IMU site's axes to the base's)."""
        quaternion = data.sensordata[self._orientation : self._orientation + 4]
        drift = noise.active()  # the IMU's heading error, when sensors are noisy
        turn = np.eye(3) if drift is None else yaw_rotation(drift.imu_heading_error(data.time))
        return turn @ rotation_matrix(quaternion) @ self._imu_in_base.T

    def camera_pose(self, data: mujoco.MjData, camera: str) -> Transform:
        """Return the pose of ``camera`` (full name) in the base frame, from the encoders."""
        joints = encoder_readings(self.model, data, self._encoders)
        return camera_in_base(self.model, camera, self._base, joints)

    def points(self, data: mujoco.MjData, specs: Sequence[MarkerSpec]) -> dict[str, np.ndarray]:
        """Return, per colour, the ``(n, 3)`` levelled points of its pixels in all views."""
        level = self.level(data)
        found: dict[str, list[np.ndarray]] = {spec.colour: [] for spec in specs}
        for camera in self.cameras:
            rgb, depth = self.renderer.render_rgbd(data, camera, noisy=True)
            masks = [(spec, colour_mask(rgb, spec.colour)) for spec in specs]
            if not any(mask.any() for _, mask in masks):
                continue
            pose = self.camera_pose(data, camera)
            for spec, mask in masks:
                if mask.any():
                    cloud = masked_points(depth, mask, self._intrinsics[camera])
                    points = pose.apply(cloud.astype(float)) @ level.T
                    keep = (np.hypot(points[:, 0], points[:, 1]) > MIN_RANGE) & (
                        points[:, 2] >= spec.min_height
                    )
                    found[spec.colour].append(points[keep])
        return {
            colour: np.concatenate(parts) if parts else np.zeros((0, 3))
            for colour, parts in found.items()
        }

    def markers(self, data: mujoco.MjData, specs: Sequence[MarkerSpec]) -> list[Marker]:
        """Return every marker of ``specs`` the head cameras see, nearest first per colour."""
        found = self.points(data, specs)
        return [marker for spec in specs for marker in cluster(found[spec.colour], spec)]


def cluster(points: np.ndarray, spec: MarkerSpec) -> list[Marker]:
    """Group the ``(n, 3)`` points of one colour into markers, nearest first.

    Each marker takes the points within :data:`CLUSTER_RADIUS` (horizontally) of the
    nearest point left; its axis is the median point moved away from the robot by the
    cylinder's radius (the visible side of a cylinder faces the camera).
    """
    flat = points[:, :2]
    flat = flat[np.argsort(np.hypot(flat[:, 0], flat[:, 1]), kind="stable")]
    markers = []
    while len(flat):
        close = np.hypot(*(flat - flat[0]).T) < CLUSTER_RADIUS
        middle = np.median(flat[close], axis=0)
        axis = middle + spec.radius * middle / np.linalg.norm(middle)
        markers.append(Marker(spec.colour, float(axis[0]), float(axis[1]), int(close.sum())))
        flat = flat[~close]
    return markers
