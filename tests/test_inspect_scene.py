import mujoco
import numpy as np
import pytest

from perception.box_inspection import read_cell
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.inspect_scene import (
    ARRIVAL_TOLERANCE,
    CELL_LOOK,
    IMAGE_SIZE,
    LEGEND,
    REGION,
    ROBOT_POSITION,
    InspectScene,
    approach_lid,
    hinge_and_lip,
    lid_angle,
    look_posture,
    slot,
)
from skills.arm.lid import close_lid, open_lid
from skills.arm.park import park


@pytest.fixture(scope="module")
def scene():
    return InspectScene(2)


@pytest.fixture(scope="module")
def detector(scene):
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    yield ObjectDetector(camera, LEGEND, REGION)
    camera.close()


def _position(scene, body):
    return np.array(scene.data.body(body).xpos) - ROBOT_POSITION


def _place(scene, body, position):
    """Test set-up at reset time: a box put at ``position`` (base frame), as a carry would."""
    address = scene.model.joint(body).qposadr[0]
    scene.data.qpos[address : address + 3] = ROBOT_POSITION + position
    mujoco.mj_forward(scene.model, scene.data)


def _clear_inspection(scene):
    _place(scene, "box_0", np.array([0.0, 1.0, 0.1]))


def test_next_brings_the_queued_box_to_the_pick_pose_by_the_light_barrier(scene):
    scene.arrange(("ok", "nok"))
    _clear_inspection(scene)
    seconds = scene.run_conveyor("next")
    assert 1.0 < seconds < 2.5
    error = np.linalg.norm(_position(scene, "box_1") - slot("in", 0))
    assert error < ARRIVAL_TOLERANCE


def test_next_sends_a_box_at_an_outgoing_position_0_one_pitch_down_the_line(scene):
    scene.arrange(("ok", "nok"))
    _place(scene, "box_0", slot("nok", 0))
    assert scene.conveyor.broken(scene.data, "nok_0")
    scene.run_conveyor("next")
    assert not scene.conveyor.broken(scene.data, "nok_0")
    error = np.linalg.norm(_position(scene, "box_0") - slot("nok", 1))
    assert error < ARRIVAL_TOLERANCE
    assert np.linalg.norm(_position(scene, "box_1") - slot("in", 0)) < ARRIVAL_TOLERANCE


def test_rewind_runs_an_outgoing_belt_and_the_held_incoming_belt_one_pitch_back(scene):
    scene.arrange(("ok", "nok"))
    _place(scene, "box_1", slot("ok", 1))
    scene.run_conveyor("rewind_ok")
    assert np.linalg.norm(_position(scene, "box_1") - slot("ok", 0)) < ARRIVAL_TOLERANCE
    assert np.linalg.norm(_position(scene, "box_0") - slot("in", 1)) < ARRIVAL_TOLERANCE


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


def test_a_closed_box_at_the_pick_pose_is_seen_without_its_contents(scene, detector):
    scene.arrange(("ok", "nok"))
    seen = detector.detect(scene.data)
    boxes = [item for item in seen if item.name == "box"]
    assert any(np.linalg.norm(item.position[:2] - slot("in", 0)[:2]) < 0.02 for item in boxes)
    assert not [item for item in seen if item.name in ("ok", "nok")]
    assert read_cell(seen, CELL_LOOK).features == (False, False, False, "unknown")


@pytest.mark.parametrize("contents", ["ok", "nok"])
def test_the_lid_skills_open_a_box_on_the_belt_to_show_its_contents_and_close_it(
    scene, detector, contents
):
    scene.arrange((contents, "ok"))
    arms = scene.arms
    hinge, lip = hinge_and_lip(slot("in", 0))
    assert park(arms).done
    assert approach_lid(arms, lip, "right").done
    assert open_lid(arms, "right", hinge, lip, 1.2).done
    assert park(arms, posture=look_posture()).done
    opened = read_cell(detector.detect(scene.data), CELL_LOOK)
    assert opened.features == (False, False, True, contents)
    angle = lid_angle(opened.lid_top)
    assert abs(angle - float(scene.data.joint("box_0_lid").qpos[0])) < 0.05
    assert park(arms).done
    assert approach_lid(arms, lip, "right").done
    assert close_lid(arms, "right", hinge, lip, min(angle, np.pi / 2)).done
    assert park(arms, posture=look_posture()).done
    closed = read_cell(detector.detect(scene.data), CELL_LOOK)
    assert closed.features == (False, False, False, "unknown")
