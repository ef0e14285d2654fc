"""Offscreen rendering of a model's cameras: RGB and depth images in one pass.

Set ``MUJOCO_GL=egl`` for headless rendering (Mesa's software EGL works on CPU-only
machines). A perception render draws what a camera could see and nothing else: no
shadows or reflections (they cost most of a software frame), no sites and no range
finders' rays (they are not matter). It draws one fragment a pixel (no multisampling),
so colour and depth agree at every pixel, and reads both from the same frame: the depth
is exactly what a separate depth pass would give. RGB and depth pass through the sensor
noise in force (:func:`robot_model.noise.active`), if any, when asked.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import mujoco
import numpy as np

from perception.errors import PerceptionError, UnknownSensorError
from robot_model import noise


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
    """Renders named perspective cameras of one model at a fixed resolution.

    A renderer may read out a window of its sensor's rows (a region of interest, as
    machine-vision sensors read out a band of rows): its images are then the window's rows
    only, each pixel the same ray as in the whole sensor's image, at the cost of the rows
    read (the rendering, the readout and the pixel noise).

    Args:
        model: The compiled model.
        width: Sensor width, pixels.
        height: Sensor height, pixels.
        window: ``(first_row, rows)``: the band of sensor rows read out, from the top;
            ``None`` for the whole sensor.

    Raises:
        ValueError: If the size is under 8 x 8 pixels, or the window is under 8 rows or
            not on the sensor.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        width: int = 160,
        height: int = 120,
        window: tuple[int, int] | None = None,
    ) -> None:
        if width < 8 or height < 8:
            raise ValueError(f"image size {width}x{height} is under 8x8 pixels")
        first_row, rows = (0, height) if window is None else window
        if rows < 8 or first_row < 0 or first_row + rows > height:
            raise ValueError(
                f"window of rows {first_row} to {first_row + rows - 1} is not 8 or more "
                f"of the sensor's rows 0 to {height - 1}"
            )
        self.model = model
        self.sensor_height, self.first_row = height, first_row
        self.width, self.height = width, rows
        """The images' size, pixels (the window's)."""
        self._gl = mujoco.GLContext(width, rows)
        self._gl.make_current()
        with offscreen_buffer(model, width, rows, samples=0):  # colour and depth agree
            self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._context.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=10000)
        self._scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        self._scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        self._options = mujoco.MjvOption()
        self._options.sitegroup[:] = 0
        self._options.flags[mujoco.mjtVisFlag.mjVIS_RANGEFINDER] = False
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._viewport = mujoco.MjrRect(0, 0, width, rows)
        self._near_far = _near_far(model)

    def close(self) -> None:
        """Free the rendering context."""
        self._gl.make_current()
        self._context.free()
        self._gl.free()

    def camera_id(self, camera: str) -> int:
        """Return the id of the perspective camera called ``camera``.

        Raises:
            UnknownSensorError: Naming the model's cameras.
            PerceptionError: If the camera is orthographic.
        """
        index = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if index < 0:
            names = [self.model.camera(i).name for i in range(self.model.ncam)]
            raise UnknownSensorError(f"no camera {camera!r}; cameras: {', '.join(names)}")
        if self.model.cam_projection[index] != mujoco.mjtProjection.mjPROJ_PERSPECTIVE:
            raise PerceptionError(f"camera {camera!r} is orthographic; perception needs a pinhole")
        return index

    def intrinsics(self, camera: str) -> Intrinsics:
        """Return the pinhole intrinsics of ``camera`` at this resolution (in the
        window's pixels: the principal point's row counts from the window's first row)."""
        fovy = np.deg2rad(self.model.cam_fovy[self.camera_id(camera)])
        focal = 0.5 * self.sensor_height / np.tan(0.5 * fovy)
        centre_y = (self.sensor_height - 1) / 2.0 - self.first_row
        return Intrinsics(focal, (self.width - 1) / 2.0, centre_y)

    def render_rgbd(
        self, data: mujoco.MjData, camera: str, noisy: bool = False
    ) -> tuple[np.ndarray, np.ndarray]:
        """Render the RGB and depth images of ``camera``.

        Args:
            data: The simulation state.
            camera: The camera's name.
            noisy: Pass the images through the sensor noise in force
                (:func:`robot_model.noise.active`), if any. Off for the perception written
                for ideal images (:mod:`perception.objects`'s tolerances are for
                noise-free renders).

        Returns:
            ``(height, width, 3)`` uint8 colour and ``(height, width)`` float32 depth
            along the optical axis, metres.
        """
        rgb, depth = self._render_ideal(data, camera)
        model = noise.active() if noisy else None
        return (rgb, depth) if model is None else model.frame(rgb, depth)

    def _render_ideal(self, data: mujoco.MjData, camera: str) -> tuple[np.ndarray, np.ndarray]:
        """The noise-free RGB and depth images of ``camera``, from one frame."""
        self._camera.fixedcamid = self.camera_id(camera)
        mujoco.mjv_updateScene(
            self.model,
            data,
            self._options,
            None,
            self._camera,
            mujoco.mjtCatBit.mjCAT_ALL,
            self._scene,
        )
        if self.height < self.sensor_height:
            self._frame_window()
        self._gl.make_current()
        rgb = np.empty((self.height, self.width, 3), dtype=np.uint8)
        buffer = np.empty((self.height, self.width), dtype=np.float32)
        mujoco.mjr_render(self._viewport, self._scene, self._context)
        mujoco.mjr_readPixels(rgb, buffer, self._viewport, self._context)
        return np.flipud(rgb).copy(), np.flipud(_metres(buffer, *self._near_far)).copy()

    def _frame_window(self) -> None:
        """Narrow the scene camera's frustum from the whole sensor's rows to the window's
        (its width follows from the viewport's aspect, so the columns stay the sensor's)."""
        for camera in self._scene.camera:
            top, span = camera.frustum_top, camera.frustum_top - camera.frustum_bottom
            camera.frustum_top = top - span * self.first_row / self.sensor_height
            camera.frustum_bottom = top - span * (self.first_row + self.height) / self.sensor_height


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
    return _back_project(rows, columns, depth, intrinsics)


def pixel_points(
    depths: np.ndarray, pixels: np.ndarray, width: int, intrinsics: Intrinsics
) -> np.ndarray:
    """Back-project some pixels of a depth image into 3-D points in the camera frame.

    Bit for bit the rows of :func:`camera_points` at those pixels, at a cost that grows
    with the pixels asked for, not with the image.

    Args:
        depths: ``(n,)`` depth along the optical axis at each pixel, metres.
        pixels: ``(n,)`` flat (row-major) indices of the pixels.
        width: The image's width, pixels.
        intrinsics: The camera's intrinsics.

    Returns:
        ``(n, 3)`` points ``(x, y, z)`` in the camera frame, metres.
    """
    rows, columns = np.divmod(pixels, width)
    return _back_project(rows.astype(np.float32), columns.astype(np.float32), depths, intrinsics)


def masked_points(depth: np.ndarray, mask: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
    """Back-project the pixels of a depth image where ``mask`` holds: bit for bit
    ``camera_points(depth, intrinsics)[mask]``.

    Args:
        depth: ``(height, width)`` depth along the optical axis, metres.
        mask: ``(height, width)`` bool, the pixels wanted.
        intrinsics: The camera's intrinsics.

    Returns:
        ``(n, 3)`` points ``(x, y, z)`` in the camera frame, metres, in row-major order.
    """
    pixels = np.flatnonzero(mask)
    return pixel_points(depth.reshape(-1)[pixels], pixels, depth.shape[1], intrinsics)


def _back_project(
    rows: np.ndarray, columns: np.ndarray, depth: np.ndarray, intrinsics: Intrinsics
) -> np.ndarray:
    """Points ``(..., 3)`` in the camera frame of pixels at ``rows`` and ``columns``
    (float32, any one shape) seen at ``depth`` (that shape, metres)."""
    x = (columns - intrinsics.centre_x) / intrinsics.focal * depth
    y = -(rows - intrinsics.centre_y) / intrinsics.focal * depth
    return np.stack([x, y, -depth], axis=-1)


@contextmanager
def offscreen_buffer(
    model: mujoco.MjModel, width: int, height: int, samples: int | None = None
) -> Iterator[None]:
    """Give ``model`` an offscreen buffer of ``width`` x ``height`` pixels (and ``samples``
    fragments a pixel, if given) while the block runs; its own settings (the robot model's
    1280 x 960, for renderers made outside this package) are restored after.

    A rendering context made in the block has a buffer of its frames' size: a frame costs
    less there than in a larger buffer (a 480 x 360 frame 1.5 ms less than in a 1280 x 960
    one), and is the same bit for bit.
    """
    visual = model.vis
    settings = (visual.quality.offsamples, visual.global_.offwidth, visual.global_.offheight)
    visual.global_.offwidth, visual.global_.offheight = width, height
    if samples is not None:
        visual.quality.offsamples = samples
    try:
        yield
    finally:
        visual.quality.offsamples, visual.global_.offwidth, visual.global_.offheight = settings


def _near_far(model: mujoco.MjModel) -> tuple[np.float32, np.float32]:
    """The near and far clipping distances of the model's cameras, metres (float32)."""
    extent = model.stat.extent
    return np.float32(model.vis.map.znear * extent), np.float32(model.vis.map.zfar * extent)


def _metres(buffer: np.ndarray, near: np.float32, far: np.float32) -> np.ndarray:
    """Turn a reversed-Z depth buffer (0 far, 1 near) of a perspective camera into
    distances along the optical axis, metres (float32; the coefficients in float32 as
    OpenGL forms its projection, the division in float64)."""
    span = far - near
    offset = np.float32(0.5) * ((far + near) / span) - np.float32(0.5)
    scale = (np.float32(2) * far * near) / span * np.float32(0.5)
    return (scale / (buffer.astype(np.float64) + offset)).astype(np.float32)
