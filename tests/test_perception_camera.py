"""Rendering cameras offscreen and back-projecting depth."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from perception.camera import CameraRenderer, camera_points
from perception.errors import UnknownSensorError

# A camera at the origin, 0.5 m up, looking along +x; a red box 2 m ahead, left of centre.
SCENE = """
<mujoco>
  <worldbody>
    <light pos="0 0 3"/>
    <geom type="plane" size="5 5 .1" rgba=".8 .8 .8 1"/>
    <geom name="red_box" type="box" pos="2 0.3 0.5" size="0.1 0.1 0.1" rgba="1 0 0 1"/>
    <camera name="eye" pos="0 0 0.5" xyaxes="0 -1 0 0 0 1" fovy="60"/>
  </worldbody>
</mujoco>
"""


@pytest.fixture(scope="module")
def scene():
    model = mujoco.MjModel.from_xml_string(SCENE)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    renderer = CameraRenderer(model, width=96, height=72)
    yield model, data, renderer
    renderer.close()


def test_segmentation_finds_the_box_left_of_the_image_centre(scene) -> None:
    model, data, renderer = scene
    images = renderer.render(data, "eye")
    box_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "red_box")
    rows, columns = np.nonzero(images.geom_ids == box_id)
    assert len(columns) > 0 and columns.mean() < renderer.width / 2
    assert images.rgb.shape == (72, 96, 3) and images.rgb[rows[0], columns[0], 0] > 150


def test_depth_back_projects_to_the_box_face_in_the_camera_frame(scene) -> None:
    model, data, renderer = scene
    images = renderer.render(data, "eye")
    box_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "red_box")
    points = camera_points(images.depth, renderer.intrinsics("eye"))[images.geom_ids == box_id]
    # Camera frame: x right, y up, -z forward. The face is 1.9 m ahead, 0.3 m to the left.
    assert np.allclose(np.median(-points[:, 2]), 1.9, atol=0.02)
    assert np.allclose(np.median(points[:, 0]), -0.3, atol=0.03)


def test_rendering_twice_gives_identical_images(scene) -> None:
    _, data, renderer = scene
    first, second = renderer.render(data, "eye"), renderer.render(data, "eye")
    assert np.array_equal(first.rgb, second.rgb) and np.array_equal(first.depth, second.depth)


def test_an_unknown_camera_names_the_model_cameras(scene) -> None:
    _, data, renderer = scene
    with pytest.raises(UnknownSensorError, match="no camera 'nose'; cameras: eye"):
        renderer.render(data, "nose")
