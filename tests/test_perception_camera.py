"""Rendering cameras offscreen and back-projecting depth."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from perception.camera import CameraRenderer, camera_points, masked_points, pixel_points
from perception.errors import PerceptionError, UnknownSensorError
from robot_model import noise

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


def _red(rgb: np.ndarray) -> np.ndarray:
    return (rgb[..., 0] > 150) & (rgb[..., 1] < 80) & (rgb[..., 2] < 80)


def test_the_box_is_seen_red_left_of_the_image_centre(scene) -> None:
    _, data, renderer = scene
    rgb, _ = renderer.render_rgbd(data, "eye")
    _, columns = np.nonzero(_red(rgb))
    assert rgb.shape == (72, 96, 3) and len(columns) > 0
    assert columns.mean() < renderer.width / 2


def test_depth_back_projects_to_the_box_face_in_the_camera_frame(scene) -> None:
    _, data, renderer = scene
    rgb, depth = renderer.render_rgbd(data, "eye")
    points = camera_points(depth, renderer.intrinsics("eye"))[_red(rgb)]
    # Camera frame: x right, y up, -z forward. The face is 1.9 m ahead, 0.3 m to the left.
    assert np.allclose(np.median(-points[:, 2]), 1.9, atol=0.02)
    assert np.allclose(np.median(points[:, 0]), -0.3, atol=0.03)


def test_some_pixels_back_project_bit_for_bit_as_the_whole_image_does(scene) -> None:
    _, data, renderer = scene
    rgb, depth = renderer.render_rgbd(data, "eye")
    intrinsics = renderer.intrinsics("eye")
    whole = camera_points(depth, intrinsics)
    mask = _red(rgb)
    mask[0, 0] = mask[-1, -1] = True  # the image's first and last pixels too
    pixels = np.flatnonzero(mask)
    some = pixel_points(depth.reshape(-1)[pixels], pixels, depth.shape[1], intrinsics)
    assert some.dtype == whole.dtype and some.shape == (len(pixels), 3)
    assert np.array_equal(some, whole[mask])
    assert np.array_equal(masked_points(depth, mask, intrinsics), whole[mask])


def test_the_one_pass_depth_is_a_separate_depth_pass_bit_for_bit(scene) -> None:
    model, data, renderer = scene
    _, depth = renderer.render_rgbd(data, "eye")
    with mujoco.Renderer(model, 72, 96) as depth_pass:
        depth_pass.enable_depth_rendering()
        depth_pass.update_scene(data, camera="eye")
        reference = depth_pass.render()
    assert depth.dtype == np.float32 and np.array_equal(depth, reference)


def test_sites_and_range_finder_rays_are_not_seen() -> None:
    site = '<site name="s" pos="2 0.3 1" size="0.3" rgba="0 0 1 1"/>'
    bare = SCENE.replace("<camera", f"{site}<camera")
    with_marks = bare.replace(
        "</worldbody>",
        '<site name="ray" pos="0.5 -0.3 0.5" zaxis="1 0 0"/></worldbody>'
        '<sensor><rangefinder site="ray"/></sensor>',
    )
    images = []
    for xml in (SCENE, with_marks):
        model = mujoco.MjModel.from_xml_string(xml)
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        renderer = CameraRenderer(model, width=96, height=72)
        images.append(renderer.render_rgbd(data, "eye"))
        renderer.close()
    assert np.array_equal(images[0][0], images[1][0]) and np.array_equal(images[0][1], images[1][1])


def test_rendering_twice_gives_identical_images(scene) -> None:
    _, data, renderer = scene
    (rgb, depth), (again_rgb, again_depth) = (renderer.render_rgbd(data, "eye") for _ in "12")
    assert np.array_equal(rgb, again_rgb) and np.array_equal(depth, again_depth)


def test_an_unknown_camera_names_the_model_cameras(scene) -> None:
    _, data, renderer = scene
    with pytest.raises(UnknownSensorError, match="no camera 'nose'; cameras: eye"):
        renderer.render_rgbd(data, "nose")


def test_noisy_rgbd_renders_carry_the_sensor_noise_in_force_drawn_from_its_generator(
    scene,
) -> None:
    _, data, renderer = scene
    ideal_rgb, ideal_depth = renderer.render_rgbd(data, "eye")
    frames = []
    for _ in range(2):
        with noise.sensing(noise.SensorNoise(np.random.default_rng(7))):
            frames.append(renderer.render_rgbd(data, "eye", noisy=True))
            unasked = renderer.render_rgbd(data, "eye")
            assert np.array_equal(unasked[0], ideal_rgb)
            assert np.array_equal(unasked[1], ideal_depth)
    (rgb, depth), (again_rgb, again_depth) = frames
    assert np.array_equal(rgb, again_rgb) and np.array_equal(depth, again_depth)
    assert not np.array_equal(rgb, ideal_rgb) and not np.array_equal(depth, ideal_depth)
    near = ideal_depth < 3.0  # the box and the floor (the sky's error grows with its depth)
    spread = np.std(depth[near].astype(float) - ideal_depth[near])
    assert 0.015 < spread < 0.022  # the datasheet's 0.017 m and 0.1 % of the depth


def test_an_orthographic_camera_is_refused_by_name() -> None:
    orthographic = SCENE.replace('fovy="60"', 'projection="orthographic" fovy="2"')
    model = mujoco.MjModel.from_xml_string(orthographic)
    renderer = CameraRenderer(model, width=96, height=72)
    with pytest.raises(PerceptionError, match="camera 'eye' is orthographic"):
        renderer.render_rgbd(mujoco.MjData(model), "eye")
    renderer.close()


def test_a_window_of_sensor_rows_sees_those_rows_of_the_whole_image(scene) -> None:
    model, data, renderer = scene
    rgb, depth = renderer.render_rgbd(data, "eye")
    window = CameraRenderer(model, width=96, height=72, window=(30, 20))
    try:
        band_rgb, band_depth = window.render_rgbd(data, "eye")
        band_points = camera_points(band_depth, window.intrinsics("eye"))
    finally:
        window.close()
    assert band_rgb.shape == (20, 96, 3) and band_depth.shape == (20, 96)
    assert np.array_equal(_red(band_rgb), _red(rgb[30:50])) and _red(band_rgb).any()
    assert np.allclose(band_depth, depth[30:50], rtol=1e-5)
    whole = camera_points(depth, renderer.intrinsics("eye"))[30:50]
    assert np.allclose(band_points, whole, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("window", [(0, 7), (-1, 20), (60, 20)])
def test_a_window_off_the_sensor_or_under_8_rows_is_refused(scene, window) -> None:
    model, _, _ = scene
    with pytest.raises(ValueError, match="window of rows"):
        CameraRenderer(model, width=96, height=72, window=window)
