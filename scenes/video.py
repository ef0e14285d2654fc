"""Offscreen H.264 videos of a scene: a stage's framing camera or one following the robot,
text overlays.

The video camera is not perception: it may follow the robot's body. Frames keep
shadows; text is drawn with OpenCV and the MP4 is written as H.264 ``yuv420p``
through ``imageio-ffmpeg`` (browsers and GitHub play it; OpenCV's own FFmpeg writes
only MPEG-4 Part 2).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import cv2
import imageio_ffmpeg
import mujoco
import numpy as np

from perception.camera import offscreen_buffer
from robot_model.home import ROBOT_PREFIX
from scenes.errors import SceneError
from scenes.stage import Stage

FPS = 20
"""Frames per second of the videos."""
SEE_THROUGH_ALPHA = 0.3
"""Opacity of the materials a :class:`VideoCamera` draws translucent."""


def frame_renderer(model: mujoco.MjModel, width: int, height: int) -> mujoco.Renderer:
    """A renderer of ``width`` x ``height`` frames (pixels) in an offscreen buffer of that
    size (:func:`perception.camera.offscreen_buffer`), whatever the model's own."""
    with offscreen_buffer(model, width, height):
        return mujoco.Renderer(model, height, width)


class VideoCamera:
    """Renders video frames of a scene from one MuJoCo camera, with shadows or without.

    Args:
        model: The compiled scene.
        camera: The camera to render from (tracking, fixed or free).
        width: Frame width, pixels (a multiple of 16).
        height: Frame height, pixels (a multiple of 16).
        see_through: Materials drawn translucent (alpha :data:`SEE_THROUGH_ALPHA`) in
            the video only, so that what hangs over the robot does not hide it.
        shadows: Whether frames have shadows (on a software renderer a frame with them
            costs about five times as much).

    Raises:
        SceneError: If the frame size is not a positive multiple of 16.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        camera: mujoco.MjvCamera,
        width: int = 640,
        height: int = 480,
        see_through: Sequence[str] = (),
        shadows: bool = True,
    ) -> None:
        if width % 16 or height % 16 or width <= 0 or height <= 0:
            raise SceneError(f"frame size {width}x{height} must be positive multiples of 16")
        self.model = model
        self.width, self.height = width, height
        self._renderer = frame_renderer(model, width, height)
        self._options = mujoco.MjvOption()
        self._options.flags[mujoco.mjtVisFlag.mjVIS_RANGEFINDER] = False
        self._camera = camera
        self._see_through = [model.material(name).id for name in see_through]
        self.shadows = shadows
        self.view: Callable[[mujoco.MjData], mujoco.MjData] | None = None
        """Maps the data given to :meth:`render` to ``model``'s (a scene's render twin,
        :mod:`scenes.render_twin`); ``None``: the data is ``model``'s own."""

    def close(self) -> None:
        """Free the rendering context."""
        self._renderer.close()

    def render(self, data: mujoco.MjData) -> np.ndarray:
        """Return the ``(height, width, 3)`` uint8 RGB frame of ``data``."""
        if self.view is not None:
            data = self.view(data)
        alphas = self.model.mat_rgba[self._see_through, 3].copy()
        self.model.mat_rgba[self._see_through, 3] = SEE_THROUGH_ALPHA
        try:
            self._renderer.update_scene(data, self._camera, scene_option=self._options)
        finally:
            self.model.mat_rgba[self._see_through, 3] = alphas
        flags = self._renderer.scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self.shadows
        return self._renderer.render().copy()


class FollowCamera(VideoCamera):
    """Renders a scene from a camera that keeps the robot's base in view.

    Args:
        model: The compiled scene.
        body: Name of the body to follow.
        width: Frame width, pixels (a multiple of 16).
        height: Frame height, pixels (a multiple of 16).
        distance: Camera distance from the body, metres.
        elevation: Camera elevation, degrees (negative looks down).
        azimuth: Camera azimuth, degrees.
        see_through: Materials drawn translucent (see :class:`VideoCamera`).
        shadows: Whether frames have shadows.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        body: str,
        width: int = 640,
        height: int = 480,
        distance: float = 7.0,
        elevation: float = -76.0,
        azimuth: float = 90.0,
        see_through: Sequence[str] = (),
        shadows: bool = True,
    ) -> None:
        camera = mujoco.MjvCamera()
        camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        camera.trackbodyid = model.body(body).id
        camera.distance, camera.elevation = distance, elevation
        camera.azimuth = azimuth
        super().__init__(model, camera, width, height, see_through, shadows)


class SceneCamera(VideoCamera):
    """Renders a scene from one of its own (fixed) cameras.

    Args:
        model: The compiled scene.
        name: The scene camera's name.
        width: Frame width, pixels (a multiple of 16).
        height: Frame height, pixels (a multiple of 16).
        see_through: Materials drawn translucent (see :class:`VideoCamera`).
        shadows: Whether frames have shadows.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        name: str,
        width: int = 640,
        height: int = 480,
        see_through: Sequence[str] = (),
        shadows: bool = True,
    ) -> None:
        camera = mujoco.MjvCamera()
        camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
        camera.fixedcamid = model.camera(name).id
        super().__init__(model, camera, width, height, see_through, shadows)


def stage_camera(stage: Stage[Any], width: int, height: int, shadows: bool = True) -> VideoCamera:
    """Return the video camera of a stage's current scene: its first ``video_cameras``
    entry, the camera that frames the work; with none, a camera following the robot's base
    from the stage's ``video_view`` (distance, elevation, azimuth) if it has one."""
    scene, see_through = stage.scene, stage.see_through
    model = render_model(scene)
    if stage.video_cameras:
        camera: VideoCamera = SceneCamera(
            model, stage.video_cameras[0], width, height, see_through, shadows
        )
    else:
        view = getattr(stage, "video_view", {})
        base = ROBOT_PREFIX + "base"
        camera = FollowCamera(
            model, base, width, height, see_through=see_through, shadows=shadows, **view
        )
    camera.view = getattr(scene, "render_data", None)
    return camera


def render_model(scene: Any) -> mujoco.MjModel:
    """Return the model a scene's cameras draw: its ``render_model`` (a render twin's, with
    the ink pixels its physics model leaves out) if it has one, else its ``model``."""
    return getattr(scene, "render_model", scene.model)


def overlay(frame: np.ndarray, lines: Sequence[str]) -> np.ndarray:
    """Draw ``lines`` of text in a band at the top of an RGB frame (in place); return it."""
    band = 10 + 22 * len(lines)
    frame[:band] = (0.35 * frame[:band]).astype(np.uint8)
    for index, line in enumerate(lines):
        origin = (10, 24 + 22 * index)
        cv2.putText(
            frame, line, origin, cv2.FONT_HERSHEY_SIMPLEX, 0.6, (255, 255, 255), 1, cv2.LINE_AA
        )
    return frame


class Mp4Writer:
    """Writes RGB frames to an H.264 MP4 file.

    Args:
        path: Output file; parent folders are created.
        width: Frame width, pixels.
        height: Frame height, pixels.
        fps: Frames per second.
    """

    def __init__(self, path: Path, width: int, height: int, fps: int = FPS) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        self.frames = 0
        self._writer = imageio_ffmpeg.write_frames(
            str(path),
            (width, height),
            fps=fps,
            codec="libx264",
            pix_fmt_out="yuv420p",
            ffmpeg_log_level="quiet",  # failures surface as exceptions, not log lines
        )
        self._writer.send(None)

    def write(self, frame: np.ndarray) -> None:
        """Append one ``(height, width, 3)`` uint8 RGB frame."""
        self._writer.send(np.ascontiguousarray(frame))
        self.frames += 1

    def close(self) -> None:
        """Finish the file."""
        self._writer.close()
