"""Offscreen rendering of a model's cameras: RGB, depth and segmentation images.

Set ``MUJOCO_GL=egl`` for headless rendering (Mesa's software EGL works on CPU-only
machines). Perception renders skip shadows and reflections, which cost most of a
software frame; videos keep them. RGB and depth pass through the sensor noise in force
(:func:`robot_model.noise.active`), if any (in :meth:`CameraRenderer.render_rgbd` when
asked).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from perception.errors import UnknownSensorError
from robot_model import noise


@dataclass(frozen=True)
class CameraImages:
    """One set of images from one camera.

    Attributes:
        rgb: ``(height, width, 3)`` uint8 colour image.
        depth: ``(height, width)`` float32 distance along the optical axis, metres.
        geom_ids: ``(height, width)`` int32 id of the geom seen at each pixel
            (``-1`` where nothing is seen).
    """

    rgb: np.ndarray
    depth: np.ndarray
    geom_ids: np.ndarray


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of a rendered camera, in pixels.

    Attributes:
        focal: Focal length (square pixels), pixels.
        centre_x: Principal point column, pixels.
        centre_y: Principal point row, pixels.
    """

    focal: float
    centre_x: float
    centre_y: float


class CameraRenderer:
    """Renders named cameras of one model at a fixed resolution.

    Args:
        model: The compiled model.
        width: Image width, pixels.
        height: Image height, pixels.
        shadows: Keep shadows and reflections (for videos; off for perception).
    """

    def __init__(
        self, model: mujoco.MjModel, width: int = 160, height: int = 120, shadows: bool = False
    ) -> None:
        if width < 8 or height < 8:
            raise ValueError(f"image size {width}x{height} is too small; at least 8x8")
        self.model = model
        self.width, self.height = width, height
        self._renderer = mujoco.Renderer(model, height, width)
        self._options = mujoco.MjvOption()
        self._shadows = shadows

    def close(self) -> None:
        """Free the rendering context."""
        self._renderer.close()

    def camera_id(self, camera: str) -> int:
        """Return the id of the camera called ``camera``.

        Raises:
            UnknownSensorError: Naming the model's cameras.
        """
        index = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if index < 0:
            names = [self.model.camera(i).name for i in range(self.model.ncam)]
            raise UnknownSensorError(f"no camera {camera!r}; cameras: {', '.join(names)}")
        return index

    def intrinsics(self, camera: str) -> Intrinsics:
        """Return the pinhole intrinsics of ``camera`` at this resolution."""
        fovy = np.deg2rad(self.model.cam_fovy[self.camera_id(camera)])
        focal = 0.5 * self.height / np.tan(0.5 * fovy)
        return Intrinsics(focal, (self.width - 1) / 2.0, (self.height - 1) / 2.0)

    def render_rgbd(
        self, data: mujoco.MjData, camera: str, noisy: bool = False
    ) -> tuple[np.ndarray, np.ndarray]:
        """Render the RGB and depth images of ``camera`` only (no segmentation pass).

        Args:
            data: The simulation state.
            camera: The camera's name.
            noisy: Pass the images through the sensor noise in force
                (:func:`robot_model.noise.active`), if any, as :meth:`render` does. Off
                for the perception written for ideal images (:mod:`perception.objects`'s
                tolerances are for noise-free renders).

        Returns:
            ``(height, width, 3)`` uint8 colour and ``(height, width)`` float32 depth
            along the optical axis, metres.
        """
        rgb, depth = self._render_ideal(data, camera)
        model = noise.active() if noisy else None
        return (rgb, depth) if model is None else model.frame(rgb, depth)

    def _render_ideal(self, data: mujoco.MjData, camera: str) -> tuple[np.ndarray, np.ndarray]:
        """The noise-free RGB and depth images of ``camera``."""
        camera_id = self.camera_id(camera)
        renderer = self._renderer
        renderer.update_scene(data, camera=camera_id, scene_option=self._options)
        self._apply_shadows()
        rgb = renderer.render().copy()
        renderer.enable_depth_rendering()
        renderer.update_scene(data, camera=camera_id, scene_option=self._options)
        depth = renderer.render().astype(np.float32)
        renderer.disable_depth_rendering()
        return rgb, depth

    def render(self, data: mujoco.MjData, camera: str) -> CameraImages:
        """Render RGB, depth and segmentation images of ``camera`` in ``data`` (RGB and
        depth through the sensor noise in force)."""
        rgb, depth = self.render_rgbd(data, camera, noisy=True)
        camera_id = self.camera_id(camera)
        renderer = self._renderer
        renderer.enable_segmentation_rendering()
        renderer.update_scene(data, camera=camera_id, scene_option=self._options)
        segmentation = renderer.render()
        renderer.disable_segmentation_rendering()
        geom_ids = np.where(
            segmentation[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), segmentation[..., 0], -1
        ).astype(np.int32)
        return CameraImages(rgb=rgb, depth=depth, geom_ids=geom_ids)

    def _apply_shadows(self) -> None:
        flags = self._renderer.scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self._shadows
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = self._shadows


def camera_points(depth: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
    """Back-project a depth image into 3-D points in the camera frame.

    MuJoCo cameras look along their -z axis with +x right and +y up.

    Args:
        depth: ``(height, width)`` depth along the optical axis, metres.
        intrinsics: The camera's intrinsics.

    Returns:
        ``(height, width, 3)`` points ``(x, y, z)`` in the camera frame, metres.
    """
    rows, columns = np.indices(depth.shape, dtype=np.float32)
    x = (columns - intrinsics.centre_x) / intrinsics.focal * depth
    y = -(rows - intrinsics.centre_y) / intrinsics.focal * depth
    return np.stack([x, y, -depth], axis=-1)
