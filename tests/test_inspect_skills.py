import numpy as np
import pytest

from perception.box_inspection import read_cell
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.inspect_layout import (
    CARRY_TOLERANCE,
    CELL_LOOK,
    IMAGE_SIZE,
    LEGEND,
    REGION,
    RETURN_SETBACK,
    hinge_and_lip,
    lid_angle,
    look_posture,
    slot,
)
from scenes.inspect_scene import InspectScene
from scenes.inspect_skills import approach_lid, carry_box
from skills.arm.lid import close_lid, open_lid
from skills.arm.park import park
from skills.arm.result import ArmFailure
from tests.inspect_helpers import clear_inspection, place, position


@pytest.fixture(scope="module")
def scene():
    return InspectScene(2)


@pytest.fixture(scope="module")
def detector(scene):
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    yield ObjectDetector(camera, LEGEND, REGION)
    camera.close()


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


@pytest.mark.parametrize("belt", ["ok", "nok"])
def test_both_hands_carry_a_closed_box_upright_to_an_outgoing_position_0(scene, belt):
    scene.arrange(("ok", "nok"))
    result = carry_box(scene.arms, slot("in", 0), slot(belt, 0))
    assert result.done, result.result.reason
    assert np.linalg.norm(position(scene, "box_0") - slot(belt, 0)) < CARRY_TOLERANCE
    assert scene.data.body("box_0").xmat[8] > np.cos(np.radians(3.0))
    assert scene.conveyor.broken(scene.data, f"{belt}_0")


def test_a_box_is_carried_back_from_an_outgoing_belt_to_the_inspection_position(scene):
    scene.arrange(("ok", "nok"))
    clear_inspection(scene)
    place(scene, "box_1", slot("ok", 0))
    target = slot("in", 0) - np.array([RETURN_SETBACK, 0.0, 0.0])
    result = carry_box(scene.arms, slot("ok", 0), target)
    assert result.done, result.result.reason
    assert np.linalg.norm(position(scene, "box_1") - target) < CARRY_TOLERANCE
    assert scene.conveyor.broken(scene.data, "in")


def test_a_carry_from_a_place_without_a_box_is_a_typed_failure(scene):
    scene.arrange(("ok", "nok"))
    clear_inspection(scene)
    result = carry_box(scene.arms, slot("in", 0), slot("ok", 0))
    assert result.failure is ArmFailure.NOTHING_GRASPED
