import mujoco
import numpy as np
import pytest

from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.inspect_scene import (
    ARRIVAL_TOLERANCE,
    IMAGE_SIZE,
    LEGEND,
    REGION,
    ROBOT_POSITION,
    InspectScene,
    slot,
)


@pytest.fixture(scope="module")
def scene():
    return InspectScene(2)


def _position(scene, body):
    return np.array(scene.data.body(body).xpos) - ROBOT_POSITION


def _clear_inspection(scene):
    """Test set-up at reset time: the first box taken off the belts (as a carry would)."""
    model, data = scene.model, scene.data
    address = model.joint("box_0").qposadr[0]
    data.qpos[address : address + 3] = ROBOT_POSITION + np.array([0.0, 1.0, 0.1])
    mujoco.mj_forward(model, data)


def test_next_brings_the_queued_box_to_the_pick_pose_by_the_light_barrier(scene):
    scene.arrange(("ok", "nok"))
    _clear_inspection(scene)
    seconds = scene.run_conveyor("next")
    assert 1.0 < seconds < 2.5
    error = np.linalg.norm(_position(scene, "box_1") - slot("in", 0))
    assert error < ARRIVAL_TOLERANCE


def test_next_with_a_box_at_the_inspection_position_moves_nothing(scene):
    scene.arrange(("ok", "nok"))
    before = _position(scene, "box_1")
    assert scene.run_conveyor("next") == 0.0
    assert np.linalg.norm(_position(scene, "box_1") - before) < 1e-4


def test_the_belts_run_bit_identically_from_the_same_reset(scene):
    runs = []
    for _ in range(2):
        scene.arrange(("ok", "nok"))
        _clear_inspection(scene)
        scene.run_conveyor("next")
        runs.append(np.array(scene.data.qpos))
    assert np.array_equal(runs[0], runs[1])


def test_the_head_camera_sees_the_box_at_the_pick_pose_but_not_its_closed_contents(scene):
    scene.arrange(("ok", "nok"))
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    try:
        seen = ObjectDetector(camera, LEGEND, REGION).detect(scene.data)
    finally:
        camera.close()
    boxes = [item for item in seen if item.name == "box"]
    assert any(np.linalg.norm(item.position[:2] - slot("in", 0)[:2]) < 0.02 for item in boxes)
    assert not [item for item in seen if item.name in ("ok", "nok")]
