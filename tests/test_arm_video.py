import subprocess

import imageio_ffmpeg
import pytest

from scenes.arm_video import render_skill_video
from skills.errors import SkillParameterError


def test_a_skill_video_is_an_h264_yuv420p_mp4(tmp_path):
    path = render_skill_video("press", tmp_path / "press.mp4", width=160, height=128)
    probe = subprocess.run(
        [imageio_ffmpeg.get_ffmpeg_exe(), "-i", str(path)], capture_output=True, text=True
    ).stderr
    assert "Video: h264" in probe and "yuv420p" in probe


def test_an_unknown_skill_cannot_be_rendered(tmp_path):
    with pytest.raises(SkillParameterError):
        render_skill_video("juggle", tmp_path / "x.mp4")
