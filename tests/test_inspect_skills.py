import numpy as np
import pytest

from perception.box_inspection import read_cell
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.inspect_layout import (
    CELL_LOOK,
    IMAGE_SIZE,
    LEGEND,
    REGION,
    hinge_and_lip,
    lid_angle,
    look_posture,
    slot,
)
from scenes.inspect_scene import InspectScene
from scenes.inspect_skills import approach_lid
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
