"""The hanoi warehouse: three pallets a third of a turn apart around the robot, boxes of
five sizes stacked by the reset, the faced pallet from the IMU heading."""

import math

import numpy as np
import pytest

from scenes.green_box_scene import DECK_TOP, PALLET_AHEAD, PALLET_SIDE, box_name
from scenes.hanoi_scene import (
    CENTRE,
    EDGES,
    HanoiScene,
    facing_heading,
    pallet_xy,
    size_tag,
)
from worlds.hanoi import DESTINATION, SOURCE, TEMPORARY


@pytest.fixture(scope="module")
def scene():
    return HanoiScene(3)


def test_the_robot_faces_destination_at_heading_zero_and_source_a_third_turn_right():
    assert facing_heading(DESTINATION) == 0.0
    assert facing_heading(SOURCE) == pytest.approx(-2 * math.pi / 3)
    assert facing_heading(TEMPORARY) == pytest.approx(2 * math.pi / 3)


def test_every_pallet_stands_front_left_of_the_robot_facing_it():
    for pallet in range(3):
        heading = facing_heading(pallet)
        dx, dy = np.subtract(pallet_xy(pallet), CENTRE)
        ahead = math.cos(heading) * dx + math.sin(heading) * dy
        left = -math.sin(heading) * dx + math.cos(heading) * dy
        assert (ahead, left) == pytest.approx((PALLET_AHEAD, PALLET_SIDE))


def test_every_box_fits_one_hand_and_tags_its_edge_in_millimetres():
    assert max(EDGES) <= 0.05
    assert [size_tag(rank) for rank in range(len(EDGES))] == ["22", "29", "36", "43", "50"]


def test_the_reset_stacks_the_boxes_by_size_and_faces_the_given_pallet(scene):
    scene.reset([(2, 1), (0,), ()], TEMPORARY)
    data = scene.data
    assert scene.faced_pallet() == TEMPORARY
    source = np.array(pallet_xy(SOURCE))
    np.testing.assert_allclose(data.body(box_name(2)).xpos[:2], source, atol=0.002)
    bottom_top = DECK_TOP + EDGES[2]
    assert data.body(box_name(1)).xpos[2] == pytest.approx(bottom_top + EDGES[1] / 2, abs=0.002)
    np.testing.assert_allclose(data.body(box_name(0)).xpos[:2], pallet_xy(TEMPORARY), atol=0.002)


def test_the_load_cells_weigh_each_pallets_boxes(scene):
    scene.reset([(2, 1, 0), (), ()], DESTINATION)
    loads = [scene.data.sensor(name).data[0] / scene.box_weight() for name in scene.load_cells()]
    np.testing.assert_allclose(loads, [3, 0, 0], atol=0.2)


def test_a_warehouse_of_no_boxes_or_more_sizes_than_it_has_is_refused():
    with pytest.raises(ValueError, match="1 to 5 boxes"):
        HanoiScene(6)
    with pytest.raises(ValueError, match="1 to 5 boxes"):
        HanoiScene(0)
