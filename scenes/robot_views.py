"""Offscreen pictures of the robot from a few viewpoints, tiled into one PNG.

Rendering needs an OpenGL backend; on a headless machine set ``MUJOCO_GL=egl`` (or ``osmesa``)
before MuJoCo is imported.
"""

import pathlib

import cv2
import mujoco
import numpy as np

from robot_model.home import reset_to_home
from scenes.arena import ROBOT_PREFIX, build_arena, tile_centre
from scenes.video import frame_renderer

VIEWS: tuple[tuple[str, float, float], ...] = (
    ("front", 180.0, -10.0),
    ("side", 90.0, -10.0),
    ("top", 180.0, -89.0),
    ("three-quarter", 145.0, -25.0),
)
"""Name, azimuth and elevation (degrees) of each view of the free camera."""

CAMERA_DISTANCE: float = 2.4
"""Distance from the camera to the point it looks at, in metres."""

LOOK_AT_HEIGHT: float = 0.6
"""Height of the point the camera looks at, above the robot's tile centre, in metres."""

TORSO_LIFT_FOR_VIEWS: float = 0.25
"""Torso lift shown in the pictures, in metres (mid travel, so the column is visible)."""


def _pose_for_views(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    reset_to_home(model, data, ROBOT_PREFIX)
    lift = model.joint(f"{ROBOT_PREFIX}torso_lift")
    data.qpos[lift.qposadr[0]] = TORSO_LIFT_FOR_VIEWS
    for side in ("left", "right"):
        for finger in ("a", "b"):
            data.qpos[model.joint(f"{ROBOT_PREFIX}{side}_finger_{finger}").qposadr[0]] = 0.03
    mujoco.mj_forward(model, data)


def render_robot_views(out_path: pathlib.Path, width: int = 640, height: int = 480) -> pathlib.Path:
    """Renders the robot standing on a floor from the ``VIEWS`` and tiles them 2 x 2 in a PNG.

    Args:
        out_path: Where to write the PNG; parent folders are created.
        width: Width of one view, in pixels.
        height: Height of one view, in pixels.

    Returns:
        ``out_path``, once written (an image of ``2 * height`` x ``2 * width`` pixels).

    Raises:
        ValueError: If a view size is not positive.
        OSError: If the image cannot be written.
    """
    if width <= 0 or height <= 0:
        raise ValueError(f"view size must be positive, got {width} x {height}")
    arena = build_arena(3, 3, robot_tile=(1, 1), robot_heading_deg=0.0, outer_walls=False)
    model = mujoco.MjModel.from_xml_string(arena.to_xml_string(), arena.get_assets())
    data = mujoco.MjData(model)
    _pose_for_views(model, data)

    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    x, y = tile_centre(1, 1)
    camera.lookat[:] = (x, y, LOOK_AT_HEIGHT)
    camera.distance = CAMERA_DISTANCE
    images = []
    with frame_renderer(model, width, height) as renderer:
        for name, azimuth, elevation in VIEWS:
            camera.azimuth, camera.elevation = azimuth, elevation
            renderer.update_scene(data, camera)
            image = np.ascontiguousarray(renderer.render()[:, :, ::-1])
            cv2.putText(image, name, (10, 30), cv2.FONT_HERSHEY_SIMPLEX, 0.9, (20, 20, 20), 2)
            images.append(image)
    mosaic = np.vstack([np.hstack(images[:2]), np.hstack(images[2:])])
    out_path.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out_path), mosaic):
        raise OSError(f"could not write {out_path}")
    return out_path
