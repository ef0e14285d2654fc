import numpy as np
import pytest

from scenes.inspect_layout import ARRIVAL_TOLERANCE, slot
from scenes.inspect_scene import InspectScene
from tests.inspect_helpers import clear_inspection, place, position


@pytest.fixture(scope="module")
def scene():
    return InspectScene(2)


def test_next_brings_the_queued_box_to_the_pick_pose_by_the_light_barrier(scene):
    scene.arrange(("ok", "nok"))
    clear_inspection(scene)
    seconds = scene.run_conveyor("next")
    assert 1.5 < seconds < 3.0
    error = np.linalg.norm(position(scene, "box_1") - slot("in", 0))
    assert error < ARRIVAL_TOLERANCE


def test_next_sends_a_box_at_an_outgoing_position_0_one_pitch_down_the_line(scene):
    scene.arrange(("ok", "nok"))
    place(scene, "box_0", slot("nok", 0))
    assert scene.conveyor.broken(scene.data, "nok_0")
    scene.run_conveyor("next")
    assert not scene.conveyor.broken(scene.data, "nok_0")
    error = np.linalg.norm(position(scene, "box_0") - slot("nok", 1))
    assert error < ARRIVAL_TOLERANCE
    assert np.linalg.norm(position(scene, "box_1") - slot("in", 0)) < ARRIVAL_TOLERANCE


def test_rewind_runs_an_outgoing_belt_and_the_held_incoming_belt_one_pitch_back(scene):
    scene.arrange(("ok", "nok"))
    place(scene, "box_1", slot("ok", 1))
    scene.run_conveyor("rewind_ok")
    assert np.linalg.norm(position(scene, "box_1") - slot("ok", 0)) < ARRIVAL_TOLERANCE
    assert np.linalg.norm(position(scene, "box_0") - slot("in", 1)) < ARRIVAL_TOLERANCE


def test_next_with_a_box_at_the_inspection_position_moves_nothing(scene):
    scene.arrange(("ok", "nok"))
    before = position(scene, "box_1")
    assert scene.run_conveyor("next") == 0.0
    assert np.linalg.norm(position(scene, "box_1") - before) < 1e-4


def test_the_belts_run_bit_identically_from_the_same_reset(scene):
    runs = []
    for _ in range(2):
        scene.arrange(("ok", "nok"))
        clear_inspection(scene)
        scene.run_conveyor("next")
        runs.append(np.array(scene.data.qpos))
    assert np.array_equal(runs[0], runs[1])


def test_an_unknown_button_is_refused_by_name(scene):
    with pytest.raises(ValueError, match="no button 'stop'"):
        scene.run_conveyor("stop")
