"""Video frames: the stage's camera (framing the work, or following the robot), text
overlays, H.264 files."""

import cv2
import mujoco
import numpy as np
import pytest

from robot_model.home import ROBOT_PREFIX
from scenes.errors import SceneError
from scenes.registry import make_stage
from scenes.two_rooms import compile_scene
from scenes.video import (
    FollowCamera,
    Mp4Writer,
    SceneCamera,
    frame_renderer,
    overlay,
    render_model,
    stage_camera,
)
from worlds.binary_add import BinaryAdd
from worlds.name_tags import NameTags
from worlds.two_rooms import TwoRooms


def test_the_follow_camera_renders_frames_and_refuses_sizes_codecs_cannot_take():
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E"))
    camera = FollowCamera(scene.model, ROBOT_PREFIX + "base", 64, 48, see_through=("green",))
    frame = camera.render(scene.data)
    camera.close()
    assert frame.shape == (48, 64, 3) and frame.std() > 0
    assert scene.model.mat_rgba[scene.model.material("green").id, 3] == 1.0  # restored
    with pytest.raises(SceneError, match="multiples of 16"):
        FollowCamera(scene.model, ROBOT_PREFIX + "base", 50, 48)


def test_a_camera_can_draw_the_scene_without_shadows() -> None:
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E"))
    frames = []
    for shadows in (True, False):
        camera = FollowCamera(scene.model, ROBOT_PREFIX + "base", 64, 48, shadows=shadows)
        frames.append(camera.render(scene.data).astype(int))
        camera.close()
    shadowed, plain = frames
    assert plain.std() > 0 and abs(plain - shadowed).mean() > 1.0  # the flag took effect


def test_a_frame_renders_alike_in_a_buffer_of_its_size_and_takes_any_size() -> None:
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E"))
    model = scene.model
    buffer = (model.vis.global_.offwidth, model.vis.global_.offheight)
    frames = []
    for renderer in (mujoco.Renderer(model, 48, 64), frame_renderer(model, 64, 48)):
        renderer.update_scene(scene.data)
        frames.append(renderer.render())
        renderer.close()
    assert np.array_equal(*frames) and frames[0].std() > 0
    frame_renderer(model, 2 * buffer[0], 32).close()  # wider than the model's buffer
    assert (model.vis.global_.offwidth, model.vis.global_.offheight) == buffer  # restored


def test_overlays_darken_a_band_and_the_writer_makes_a_playable_mp4(tmp_path):
    frame = overlay(np.full((96, 64, 3), 200, np.uint8), ["D1", "F"])
    assert frame[1, 60].max() < 100 and frame[-1, -1].min() == 200
    writer = Mp4Writer(tmp_path / "clip.mp4", 64, 96)
    for _ in range(10):
        writer.write(frame)
    writer.close()
    video = cv2.VideoCapture(str(tmp_path / "clip.mp4"))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == 10


def _seen(model, data, camera: str) -> set[str]:
    """Names of the geoms the scene camera ``camera`` sees, and of their bodies."""
    renderer = mujoco.Renderer(model, 120, 160)
    renderer.enable_segmentation_rendering()
    renderer.update_scene(data, camera)
    ids = renderer.render()[..., 0]
    renderer.close()
    geoms = {int(i) for i in np.unique(ids) if i >= 0}
    return {model.geom(g).name for g in geoms} | {
        model.body(int(model.geom_bodyid[g])).name for g in geoms
    }


@pytest.mark.parametrize(
    ("world", "instance", "work"),
    [
        ("name_tags", NameTags(["Dan", "Cal", "Bob", "Ann", "Eve", "Fay", "Gus"]), None),
        ("binary_add", BinaryAdd("110110", "101011", "compound"), {"whiteboard", "marker"}),
    ],
)
def test_the_stage_camera_is_the_scene_camera_that_sees_the_work_and_both_hands(
    world, instance, work
):
    stage = make_stage(world)
    stage.reset(instance)
    scene = stage.scene
    model = render_model(scene)  # binary_add: the render twin, with the ink pixels
    data = getattr(scene, "render_data", lambda: scene.data)()
    camera = stage_camera(stage, 64, 48)
    frame = camera.render(scene.data)
    camera.close()
    fixed = SceneCamera(model, stage.video_cameras[0], 64, 48)
    assert np.array_equal(frame, fixed.render(data))
    fixed.close()
    seen = _seen(model, data, stage.video_cameras[0])
    assert (work or {f"tag_{name}" for name in instance.names}) <= seen
    assert any(name.startswith("ink_") for name in seen) == (world == "binary_add")  # printed
    hands = {side: any(f"{side}_wrist" in name for name in seen) for side in ("left", "right")}
    assert hands == {"left": True, "right": True}
    stage.close()


def test_a_stage_without_scene_cameras_is_filmed_following_the_robot():
    stage = make_stage("two_rooms")
    stage.reset(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "E"))
    camera = stage_camera(stage, 64, 48)
    assert isinstance(camera, FollowCamera)
    camera.close()
    stage.close()
