"""The pose of the object held in a hand, measured by that hand's wrist camera.

The wrist camera is fixed in the wrist, beside the palm (+x of the hand frame), looking
down along the fingers: it sees the held object's top face between the fingertips and the
object's face on the camera's side. One wrist RGB-D frame is back-projected into the
*hand frame* (the ``<side>_hand`` site between the fingertips: z up the fingers towards
the wrist, y the closing axis) through the camera's mounting in the robot's own model, so
no encoder enters the measurement. The object's pixels are those of its printed legend
colour (:class:`perception.objects.ColourLegend`, the hue rule of
:mod:`perception.objects`) within the hand's reach (:data:`REACH`). By their surface
normals:

* the **top face** (normal within :data:`FACE_NORMAL` of the hand's z) gives the
  centre's height (its median height minus the half height the head camera saw) and the
  centre along the closing axis (the middle of its extent across the fingers);
* the **near face** (normal within :data:`FACE_NORMAL` of the hand's x) gives the centre
  along x (its median x minus the half length the head camera saw) and the object's yaw
  in the hand (its normal's heading).

An object pivoted a little about the closing axis shows the camera's half of its top
higher than its centre: the height is the least certain figure.

Tolerances (noise-free 160 x 120 renders at 3-6 cm; stated once here): position
:data:`POSITION_TOLERANCE` (height :data:`HEIGHT_TOLERANCE`), yaw
:data:`YAW_TOLERANCE`.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import mujoco
import numpy as np

from perception.camera import CameraRenderer, camera_points
from perception.errors import FeatureNotSeenError
from perception.kinematics import rotation_matrix
from perception.objects import (
    HUE_TOLERANCE,
    MIN_SATURATION,
    ColourLegend,
    hue_distance,
    masked_normals,
)

POSITION_TOLERANCE = 0.002
"""Largest horizontal error of a measured in-hand centre, metres."""
HEIGHT_TOLERANCE = 0.004
"""Largest error of a measured in-hand centre's height, metres (a put finds the surface
by touch, so height errors cost nothing there)."""
YAW_TOLERANCE = np.deg2rad(3.0)
"""Largest error of a measured in-hand yaw, radians."""
FACE_NORMAL = np.deg2rad(40.0)
"""Largest angle of a face pixel's normal from the face's axis, radians (a cube's faces
are a quarter turn apart; a block turned 25 degrees in the hand once showed only 17 near
face pixels within 20 degrees)."""
REACH = 0.05
"""Half extent of the box about the hand site where a held object's pixels lie, metres."""
MIN_FACE_PIXELS = 20
"""Fewest pixels of a face that measure it."""
IMAGE_SIZE = (160, 120)
"""Width and height of the wrist camera's images, pixels."""


@dataclass(frozen=True)
class InHandPose:
    """A held object's pose in the hand frame.

    Attributes:
        centre: ``(3,)`` object centre in the hand frame, metres.
        yaw: Heading of the object's near-face normal about the hand's z, from the hand's
            x axis, radians.
    """

    centre: np.ndarray
    yaw: float


class WristCamera:
    """The wrist RGB-D camera of one hand, measuring what the hand holds.

    Args:
        model: The compiled model.
        prefix: Name prefix of the robot's elements.
        side: ``"left"`` or ``"right"``.
        legend: The objects' printed colours.
    """

    def __init__(self, model: mujoco.MjModel, prefix: str, side: str, legend: ColourLegend) -> None:
        self.camera = f"{prefix}{side}_wrist_camera"
        self.renderer = CameraRenderer(model, *IMAGE_SIZE)
        self.intrinsics = self.renderer.intrinsics(self.camera)
        camera = model.camera(self.camera)  # mounted in the wrist, as the hand site is
        site = model.site(f"{prefix}{side}_hand")
        site_rotation = rotation_matrix(site.quat)
        self._rotation = site_rotation.T @ rotation_matrix(camera.quat)
        self._translation = site_rotation.T @ (camera.pos - site.pos)
        self._hues = legend.hues

    def close(self) -> None:
        """Free the rendering context."""
        self.renderer.close()

    def measure(self, data: mujoco.MjData, name: str, half_size: np.ndarray) -> InHandPose:
        """Measure the pose in the hand of the held object ``name``.

        Args:
            data: The simulation data to render.
            name: The held object's legend name (its colour).
            half_size: ``(3,)`` the object's half extents along its yaw, across it and up,
                metres (as the head camera saw it).

        Raises:
            FeatureNotSeenError: If the top face or the near face is not seen.
        """
        rgb, depth = self.renderer.render_rgbd(data, self.camera)
        cloud = camera_points(depth, self.intrinsics)
        points = cloud @ self._rotation.T + self._translation
        hsv = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2HSV)
        colour = (hue_distance(hsv[..., 0].astype(int), self._hues[name][0]) <= HUE_TOLERANCE) & (
            hsv[..., 1] >= MIN_SATURATION
        )
        mask = colour & (np.abs(points) <= REACH).all(axis=-1)
        normals = masked_normals(points, mask)
        top = mask & (np.abs(normals[..., 2]) >= np.cos(FACE_NORMAL))
        near = mask & (np.abs(normals[..., 0]) >= np.cos(FACE_NORMAL))
        for face, count in (("top", top.sum()), ("near", near.sum())):
            if count < MIN_FACE_PIXELS:
                raise FeatureNotSeenError(
                    f"the wrist camera sees {count} pixels of {name!r}'s {face} face"
                )
        top_points, near_points = points[top], points[near]
        across = np.percentile(top_points[:, 1], (2, 98))
        near_normal = np.median(normals[near], axis=0)
        near_normal *= np.sign(near_normal[0])
        centre = np.array(
            [
                np.median(near_points[:, 0]) - half_size[0],
                float(np.mean(across)),
                np.median(top_points[:, 2]) - half_size[2],
            ]
        )
        return InHandPose(centre, float(np.arctan2(near_normal[1], near_normal[0])))
