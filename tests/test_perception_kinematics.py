"""Camera-to-base transforms from the robot's kinematics match the simulator's."""

import mujoco
import numpy as np
import pytest

from perception.errors import UnknownSensorError
from perception.head_views import HeadViews
from perception.kinematics import EncoderChain, encoder_readings
from robot_model.home import ROBOT_PREFIX
from robot_model.noise import SensorNoise, sensing
from scenes.two_rooms import HEAD_CAMERAS, compile_scene
from worlds.two_rooms import TwoRooms


def test_the_head_cameras_pose_from_encoders_matches_the_simulated_pose_at_any_pan_and_tilt():
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "NE"))
    model, data = scene.model, scene.data
    for joint, value in (("head_pan", 0.7), ("head_tilt", -0.3)):
        data.qpos[model.joint(ROBOT_PREFIX + joint).qposadr[0]] = value
    mujoco.mj_forward(model, data)
    views = HeadViews(model, ROBOT_PREFIX, HEAD_CAMERAS)
    base = model.body(ROBOT_PREFIX + "base").id
    base_rotation = data.xmat[base].reshape(3, 3)
    for camera in views.cameras:
        pose = views.camera_pose(data, camera)
        index = model.camera(camera).id
        truth = base_rotation.T @ (data.cam_xpos[index] - data.xpos[base])
        np.testing.assert_allclose(pose.translation, truth, atol=1e-9)
        np.testing.assert_allclose(
            pose.rotation, base_rotation.T @ data.cam_xmat[index].reshape(3, 3), atol=1e-9
        )
    np.testing.assert_allclose(views.level(data), base_rotation, atol=1e-6)
    views.close()


def test_an_encoder_chain_gives_the_head_cameras_simulated_pose_in_the_base_frame():
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "NE"))
    model, data = scene.model, scene.data
    for joint, value in (("head_pan", -0.4), ("head_tilt", 0.5), ("torso_lift", 0.1)):
        data.qpos[model.joint(ROBOT_PREFIX + joint).qposadr[0]] = value
    mujoco.mj_forward(model, data)
    camera = ROBOT_PREFIX + "head_rgbd"
    pose = EncoderChain(model, camera, ROBOT_PREFIX + "base").pose(data)
    base = model.body(ROBOT_PREFIX + "base").id
    base_rotation = data.xmat[base].reshape(3, 3)
    index = model.camera(camera).id
    truth = base_rotation.T @ (data.cam_xpos[index] - data.xpos[base])
    np.testing.assert_allclose(pose.translation, truth, atol=1e-6)


def test_an_encoder_chain_of_a_missing_camera_is_an_unknown_sensor():
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "NE"))
    with pytest.raises(UnknownSensorError, match="no camera"):
        EncoderChain(scene.model, ROBOT_PREFIX + "chin_camera", ROBOT_PREFIX + "base")


def test_encoder_readings_are_the_joints_positions_and_pass_through_the_noise_in_force():
    scene = compile_scene(TwoRooms("east-west", ((2, 2), (2, 2)), 0, (3, 1), (0, 0), "NE"))
    model, data = scene.model, scene.data
    for joint, value in (("head_pan", -0.4), ("torso_lift", 0.1)):
        data.qpos[model.joint(ROBOT_PREFIX + joint).qposadr[0]] = value
    mujoco.mj_forward(model, data)
    names = [ROBOT_PREFIX + "head_pan", ROBOT_PREFIX + "torso_lift"]
    addresses = {name: int(model.sensor(name + "_encoder").adr[0]) for name in names}
    exact = encoder_readings(model, data, addresses)
    assert exact == pytest.approx(dict(zip(names, (-0.4, 0.1), strict=True)), abs=1e-9)
    with sensing(SensorNoise(np.random.default_rng(0))):
        noisy = encoder_readings(model, data, addresses)
    assert noisy != exact
    assert noisy[names[0]] == pytest.approx(-0.4, abs=0.005)
    assert noisy[names[1]] == pytest.approx(0.1, abs=1e-5)
