"""Offscreen H.264 videos of the arm skills in motion, for people who want to see them.

The scene and prerequisites of each skill are those of ``scenes.arm_bench.BENCHMARKS``; the
skill runs through the normal runner, and its observer renders a frame every
``PERIODS_PER_FRAME`` control periods from a free camera over the robot's shoulder. Frames go
to ``imageio-ffmpeg`` as H.264 (``libx264``, ``yuv420p``), which browsers and notebooks play.
Rendering needs ``MUJOCO_GL=egl`` (or another backend) on a headless machine.
"""

import pathlib

import cv2
import imageio_ffmpeg
import mujoco
import numpy as np

from scenes.arm_bench import BENCHMARKS
from scenes.video import frame_renderer
from scenes.workbench import ROBOT_POSITION
from skills.errors import SkillParameterError

PERIODS_PER_FRAME: int = 4
"""Control periods (10 ms each) between two video frames: 25 frames per second."""

CAMERA_VIEW: tuple[float, float, float, tuple[float, float, float]] = (
    1.7,
    -30.0,
    -35.0,
    (0.4, 0.0, 0.6),
)
"""Distance (m), azimuth and elevation (degrees) and look-at point (base frame, m)."""


def render_skill_video(
    skill: str, out_path: pathlib.Path, width: int = 640, height: int = 480
) -> pathlib.Path:
    """Runs one arm skill in its benchmark scene and writes a video of it.

    Args:
        skill: Name of a skill in ``scenes.arm_bench.BENCHMARKS`` (grasp, put, lift, put_box,
            write, erase, press, open, close).
        out_path: Where to write the MP4; parent folders are created.
        width: Frame width, in pixels, a positive multiple of 16.
        height: Frame height, in pixels, a positive multiple of 16.

    Returns:
        ``out_path``, once written.

    Raises:
        SkillParameterError: If the skill is unknown, the frame size is not allowed, or a
            prerequisite does not finish.
    """
    benchmarks = {name: (build, before, run) for name, build, before, run in BENCHMARKS}
    if skill not in benchmarks:
        raise SkillParameterError(f"unknown skill {skill!r}, expected one of {list(benchmarks)}")
    if width <= 0 or height <= 0 or width % 16 or height % 16:
        raise SkillParameterError(
            f"frame size must be positive multiples of 16, got {width}x{height}"
        )
    build, before, run = benchmarks[skill]
    workbench = build()
    model, arms = workbench.render_model, workbench.arms
    for step in before:
        if not step(arms).done:
            raise SkillParameterError(f"a prerequisite of {skill!r} did not finish")
    camera = mujoco.MjvCamera()
    distance, azimuth, elevation, look_at = CAMERA_VIEW
    camera.distance, camera.azimuth, camera.elevation = distance, azimuth, elevation
    camera.lookat[:] = ROBOT_POSITION + np.array(look_at)
    out_path.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio_ffmpeg.write_frames(
        str(out_path),
        (width, height),
        fps=100.0 / PERIODS_PER_FRAME,
        codec="libx264",
        pix_fmt_out="yuv420p",
        macro_block_size=16,
    )
    writer.send(None)
    options = mujoco.MjvOption()
    options.flags[mujoco.mjtVisFlag.mjVIS_RANGEFINDER] = False
    periods = [0]
    with frame_renderer(model, width, height) as renderer:

        def frame(observed: mujoco.MjData) -> None:
            if periods[0] % PERIODS_PER_FRAME == 0:
                renderer.update_scene(workbench.render_data(observed), camera, options)
                image = np.ascontiguousarray(renderer.render())
                cv2.putText(image, skill, (12, 32), cv2.FONT_HERSHEY_SIMPLEX, 0.9, (20, 20, 20), 2)
                writer.send(image)
            periods[0] += 1

        arms.runner.observer = frame
        try:
            run(arms)
        finally:
            arms.runner.observer = None
            writer.close()
    return out_path
