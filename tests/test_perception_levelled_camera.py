"""The levelled camera's pose comes from the encoders and the IMU, matching the simulator."""

import numpy as np

from perception.levelled_camera import LevelledCamera, levelling
from tests.pan_tilt_head import pan_tilt_scene


def test_the_camera_pose_from_encoders_and_imu_matches_the_simulated_pose_levelled():
    model, data = pan_tilt_scene({}, (0.9659, 0.0087, 0.0175, 0.2588), pan=0.3, tilt=0.7)
    camera = LevelledCamera(model, "", "head_rgbd", 32, 24)
    pose = camera.pose(data)
    camera.close()
    base = data.body("base")
    level = levelling(base.xmat.reshape(3, 3))
    world_from_level = base.xmat.reshape(3, 3) @ level.T
    index = model.camera("head_rgbd").id
    truth = world_from_level.T @ (data.cam_xpos[index] - base.xpos)
    np.testing.assert_allclose(pose.translation, truth, atol=1e-6)
    np.testing.assert_allclose(
        pose.rotation, world_from_level.T @ data.cam_xmat[index].reshape(3, 3), atol=1e-6
    )


def test_levelling_keeps_the_heading_and_removes_roll_and_pitch():
    turn = 0.5
    heading = np.array(
        [[np.cos(turn), -np.sin(turn), 0], [np.sin(turn), np.cos(turn), 0], [0, 0, 1]]
    )
    roll = np.array([[1, 0, 0], [0, np.cos(0.1), -np.sin(0.1)], [0, np.sin(0.1), np.cos(0.1)]])
    level = levelling(heading @ roll)
    np.testing.assert_allclose(level, roll, atol=1e-12)
