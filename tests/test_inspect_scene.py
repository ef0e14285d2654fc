import numpy as np
import pytest

from perception.box_inspection import read_cell
from perception.levelled_camera import LevelledCamera
from perception.objects import ObjectDetector
from robot_model.home import ROBOT_PREFIX
from scenes.inspect_layout import CELL_LOOK, IMAGE_SIZE, LEGEND, REGION, slot
from scenes.inspect_scene import InspectScene
from tests.inspect_helpers import position


@pytest.fixture(scope="module")
def scene():
    return InspectScene(2)


@pytest.fixture(scope="module")
def detector(scene):
    camera = LevelledCamera(scene.model, ROBOT_PREFIX, "head_rgbd", *IMAGE_SIZE)
    yield ObjectDetector(camera, LEGEND, REGION)
    camera.close()


def test_arrange_queues_the_boxes_on_the_incoming_belt_first_at_the_pick_pose(scene):
    scene.arrange(("ok", "nok"))
    for index in range(2):
        assert np.linalg.norm(position(scene, f"box_{index}") - slot("in", index)) < 1e-9


@pytest.mark.parametrize("contents", [("ok",), ("ok", "maybe")])
def test_arrange_rejects_contents_that_do_not_fill_the_boxes(scene, contents):
    with pytest.raises(ValueError, match="do not fill"):
        scene.arrange(contents)


def test_a_cell_holds_one_to_six_boxes():
    with pytest.raises(ValueError, match="1 to 6 boxes"):
        InspectScene(7)


def test_a_closed_box_at_the_pick_pose_is_seen_without_its_contents(scene, detector):
    scene.arrange(("ok", "nok"))
    seen = detector.detect(scene.data)
    boxes = [item for item in seen if item.name == "box"]
    assert any(np.linalg.norm(item.position[:2] - slot("in", 0)[:2]) < 0.02 for item in boxes)
    assert not [item for item in seen if item.name in ("ok", "nok")]
    assert read_cell(seen, CELL_LOOK).features == (False, False, False, "unknown")
