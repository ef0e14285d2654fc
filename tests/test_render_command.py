"""``deictic render``: an H.264 MP4 of the robot completing the task on physics."""

import json

import cv2
import pytest

from deictic.cli import main

INSTANCE = {
    "orientation": "east-west",
    "rooms": [[2, 2], [2, 2]],
    "doorway": 0,
    "charger": [2, 0],
    "start": [0, 1],
    "heading": "N",
}


def test_render_writes_an_h264_mp4_that_opencv_opens_with_its_frames_size_and_duration(
    tmp_path, capsys
):
    instance = tmp_path / "instance.json"
    instance.write_text(json.dumps(INSTANCE))
    out = tmp_path / "run.mp4"
    status = main(
        [
            "render",
            "two_rooms",
            "--policy",
            "reference",
            "--out",
            str(out),
            "--instance",
            str(instance),
            "--width",
            "160",
            "--height",
            "128",
        ]
    )
    assert status == 0
    printed = capsys.readouterr().out
    assert "solved in" in printed
    video = cv2.VideoCapture(str(out))
    frames = int(video.get(cv2.CAP_PROP_FRAME_COUNT))
    assert (video.get(cv2.CAP_PROP_FRAME_WIDTH), video.get(cv2.CAP_PROP_FRAME_HEIGHT)) == (160, 128)
    assert video.get(cv2.CAP_PROP_FPS) == 20
    assert int(video.get(cv2.CAP_PROP_FOURCC)).to_bytes(4, "little") == b"h264"
    assert frames / video.get(cv2.CAP_PROP_FPS) > 2.0  # seconds: holds and the motion
    assert str(frames) in printed and frames > 40  # two holds of 20 frames and the motion
    assert video.read()[0]


@pytest.mark.usefixtures("inspect_unstaged")
def test_render_refuses_a_world_without_a_scene_in_one_line(capsys):
    status = main(["render", "inspect", "--policy", "reference", "--out", "x.mp4"])
    assert status == 2
    error = capsys.readouterr().err
    assert error.startswith("deictic: error: world 'inspect' has no MuJoCo scene")
    assert len(error.splitlines()) == 1
