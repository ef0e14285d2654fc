"""Tests of the robot model: loading, attachment, parameters, sensors, reach and the render."""

import math

import cv2
import mujoco
import numpy as np
from dm_control import mjcf

from robot_model import ROBOT_XML, TILE_SIZE, load_robot, specs
from scenes.arena import ROBOT_PREFIX, ground_truth_base_pose
from scenes.robot_views import render_robot_views
from tests.conftest import make_base


def _standalone() -> tuple[mujoco.MjModel, mujoco.MjData]:
    model = mujoco.MjModel.from_xml_path(str(ROBOT_XML))
    return model, mujoco.MjData(model)


def test_robot_xml_loads_on_its_own_with_twenty_one_actuators() -> None:
    model, _ = _standalone()
    assert model.nu == 21
    assert model.body("base").parentid == 0


def test_load_robot_is_attachable_to_a_scene_with_a_free_joint() -> None:
    scene = mjcf.RootElement()
    scene.attach(load_robot()).add("freejoint")
    model = mujoco.MjModel.from_xml_string(scene.to_xml_string(), scene.get_assets())
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert model.sensor(f"{ROBOT_PREFIX}imu_orientation").type == mujoco.mjtSensor.mjSENS_FRAMEQUAT


def test_specs_agree_with_the_compiled_model() -> None:
    model, _ = _standalone()
    left, right = model.body("left_wheel"), model.body("right_wheel")
    assert model.geom("left_wheel").size[0] == specs.WHEEL_RADIUS
    assert left.pos[1] - right.pos[1] == specs.WHEEL_TRACK
    assert math.isclose(model.body_subtreemass[model.body("base").id], specs.TOTAL_MASS)
    assert tuple(model.jnt_range[model.joint("torso_lift").id]) == specs.TORSO_LIFT_RANGE
    assert tuple(model.actuator_forcerange[model.actuator("left_wheel").id]) == (
        -specs.MAX_WHEEL_TORQUE,
        specs.MAX_WHEEL_TORQUE,
    )
    assert model.actuator_ctrlrange[model.actuator("left_wheel").id][1] == specs.MAX_WHEEL_SPEED
    assert 0.0 < specs.WHEEL_RADIUS - specs.ROLLING_RADIUS < 1e-4
    accent = model.mat_rgba[model.material("accent").id, :3]
    assert np.allclose(accent, specs.ACCENT_RGB)


def _horizontal_extent(model: mujoco.MjModel, data: mujoco.MjData, geom: int) -> float:
    """Farthest horizontal distance of a box, sphere or vertical cylinder from the base axis."""
    centre, size = data.geom_xpos[geom], model.geom_size[geom]
    if model.geom_type[geom] == mujoco.mjtGeom.mjGEOM_BOX:
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        corners = centre + (signs * size) @ data.geom_xmat[geom].reshape(3, 3).T
        return float(np.linalg.norm(corners[:, :2], axis=1).max())
    return float(np.linalg.norm(centre[:2]) + size[0])


def test_footprint_fits_inside_a_tile_with_a_fifth_of_a_metre_margin() -> None:
    model, data = _standalone()
    mujoco.mj_forward(model, data)
    base_geoms = np.flatnonzero(model.geom_bodyid == model.body("base").id)
    extent = max(_horizontal_extent(model, data, geom) for geom in base_geoms)
    assert extent <= specs.FOOTPRINT_RADIUS + 1e-3
    assert TILE_SIZE / 2 - specs.FOOTPRINT_RADIUS > 0.2


def test_robot_has_encoders_imu_rangefinders_bumpers_and_fingertip_touch_sensors() -> None:
    model, _ = _standalone()
    kinds = {
        "left_wheel_encoder": mujoco.mjtSensor.mjSENS_JOINTPOS,
        "right_wheel_encoder": mujoco.mjtSensor.mjSENS_JOINTPOS,
        "imu_gyro": mujoco.mjtSensor.mjSENS_GYRO,
        "imu_accelerometer": mujoco.mjtSensor.mjSENS_ACCELEROMETER,
        "imu_orientation": mujoco.mjtSensor.mjSENS_FRAMEQUAT,
    }
    kinds |= {name: mujoco.mjtSensor.mjSENS_RANGEFINDER for name in specs.RANGEFINDER_NAMES}
    kinds |= {name: mujoco.mjtSensor.mjSENS_TOUCH for name in specs.BUMPER_NAMES}
    kinds |= {name: mujoco.mjtSensor.mjSENS_TOUCH for name in specs.FINGERTIP_NAMES}
    for name, kind in kinds.items():
        assert model.sensor(name).type == kind, name


def test_each_arm_has_seven_limited_position_actuated_joints_and_a_gripper() -> None:
    model, _ = _standalone()
    for side in ("left", "right"):
        for suffix in specs.ARM_JOINT_SUFFIXES:
            joint = model.joint(f"{side}_{suffix}")
            actuator = model.actuator(f"{side}_{suffix}")
            assert joint.limited[0] and joint.range[0] < joint.range[1]
            assert actuator.trnid[0] == joint.id
            assert actuator.biastype[0] == mujoco.mjtBias.mjBIAS_AFFINE
        gripper = model.actuator(f"{side}_gripper")
        assert gripper.ctrlrange[1] == specs.GRIPPER_OPEN


def test_hands_carry_a_tool_site_an_rfid_reader_and_a_wrist_camera() -> None:
    model, _ = _standalone()
    for side in ("left", "right"):
        hand_body = model.site(f"{side}_hand").bodyid[0]
        assert model.site(f"{side}_hand_rfid_reader").bodyid[0] == hand_body
        assert model.camera(f"{side}_wrist_camera").bodyid[0] == hand_body
    assert model.site("base_rfid_reader").pos[2] < 0.02
    assert model.camera("head_rgbd").bodyid[0] == model.body("head").id


def _hand_height(lift: float, shoulder_pitch: float) -> tuple[float, float]:
    model, data = _standalone()
    data.qpos[model.joint("torso_lift").qposadr[0]] = lift
    data.qpos[model.joint("left_shoulder_pitch").qposadr[0]] = shoulder_pitch
    mujoco.mj_kinematics(model, data)
    x, _, z = data.site("left_hand").xpos
    return x, z


def test_torso_lift_lets_a_hand_reach_the_floor_outside_the_footprint() -> None:
    x, z = _hand_height(lift=0.0, shoulder_pitch=-0.55)
    assert x > specs.FOOTPRINT_RADIUS
    assert z < 0.02


def test_torso_lift_lets_a_hand_reach_a_table_and_high_on_a_whiteboard() -> None:
    _, table_z = _hand_height(lift=0.2, shoulder_pitch=-1.57)
    _, board_z = _hand_height(lift=0.7, shoulder_pitch=-2.4)
    assert abs(table_z - 0.75) < 0.05
    assert board_z > 1.6


def test_home_pose_stands_still_upright_and_warning_free_for_three_seconds() -> None:
    base = make_base()
    start = ground_truth_base_pose(base.model, base.data)
    mujoco.mj_step(base.model, base.data, nstep=1500)
    end = ground_truth_base_pose(base.model, base.data)
    assert math.dist(start[:2], end[:2]) < 1e-4
    assert base.base_io.imu_uprightness() > math.cos(math.radians(0.5))
    assert sum(warning.number for warning in base.data.warning) == 0
    for side in ("left", "right"):
        hand = base.data.site(f"{ROBOT_PREFIX}{side}_hand").xpos
        assert math.dist(hand[:2], end[:2]) < specs.FOOTPRINT_RADIUS


def test_render_robot_views_writes_a_two_by_two_png_with_the_robot_in_view(tmp_path) -> None:
    out_path = render_robot_views(tmp_path / "views" / "robot.png", width=160, height=120)
    image = cv2.imread(str(out_path))
    assert image.shape == (240, 320, 3)
    for row in range(2):
        for col in range(2):
            view = image[row * 120 : (row + 1) * 120, col * 160 : (col + 1) * 160]
            assert view.std() > 20.0
