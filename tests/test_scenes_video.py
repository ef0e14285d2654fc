"""Video frames: a camera following the robot, text overlays, H.264 files."""

import cv2
import numpy as np
import pytest

from robot_model.home import ROBOT_PREFIX
from scenes.errors import SceneError
from scenes.two_rooms import compile_scene
from scenes.video import FollowCamera, Mp4Writer, overlay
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


def test_overlays_darken_a_band_and_the_writer_makes_a_playable_mp4(tmp_path):
    frame = overlay(np.full((96, 64, 3), 200, np.uint8), ["D1", "F"])
    assert frame[1, 60].max() < 100 and frame[-1, -1].min() == 200
    writer = Mp4Writer(tmp_path / "clip.mp4", 64, 96)
    for _ in range(10):
        writer.write(frame)
    writer.close()
    video = cv2.VideoCapture(str(tmp_path / "clip.mp4"))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == 10
