"""The blocks table: places within both hands' bands, colours, arrangement at reset."""

import numpy as np
import pytest

from scenes.blocks_scene import (
    BLOCK_EDGE,
    MAX_BLOCKS,
    BlocksScene,
    hand_over,
    legend,
    look_posture,
    places,
    smooth_prefix,
)
from scenes.workbench import TABLE_HEIGHT


def test_the_places_leave_the_middle_free_for_the_hand_over_and_keep_a_forearm_apart():
    row = places()
    assert len(row) == MAX_BLOCKS
    assert (row[: MAX_BLOCKS // 2, 1] > 0).all() and (row[MAX_BLOCKS // 2 :, 1] < 0).all()
    gaps = np.diff(np.sort(np.append(row[:, 1], hand_over()[1])))
    assert gaps.min() > BLOCK_EDGE + 0.03  # an open hand and a forearm pass between blocks


def test_every_block_gets_its_own_colour_in_name_order():
    colours = legend(["C", "A", "B"]).colours
    assert list(colours) == ["A", "B", "C"]
    assert len(set(colours.values())) == 3


def test_arranging_sets_the_stacks_on_spread_places_and_refuses_missing_blocks():
    scene = BlocksScene(["A", "B", "C"])
    scene.arrange([["B", "A"], ["C"]])
    b, a, c = (scene.object_pose(name)[0] for name in "BAC")
    assert a[:2] == pytest.approx(b[:2]) and a[2] == pytest.approx(b[2] + BLOCK_EDGE)
    assert c[2] == pytest.approx(TABLE_HEIGHT + BLOCK_EDGE / 2)
    assert b[1] > c[1]  # the first stack stands left
    np.testing.assert_allclose(scene.arms.reference, look_posture(), atol=1e-9)
    with pytest.raises(ValueError, match="do not hold"):
        scene.arrange([["A", "B"]])


def test_a_rise_stops_before_the_first_waypoint_where_the_wrist_turns_over():
    start = np.zeros(14)
    path = np.array([np.full(14, 0.02), np.full(14, 0.04), np.full(14, 0.9), np.full(14, 0.92)])
    np.testing.assert_array_equal(smooth_prefix(start, path), path[:2])
    np.testing.assert_array_equal(smooth_prefix(start, path[:2]), path[:2])
    assert len(smooth_prefix(start, path[2:])) == 0


def test_nine_or_ten_stacks_stand_each_on_its_own_place():
    for count in (9, 10):
        names = [chr(ord("A") + i) for i in range(count)]
        scene = BlocksScene(names)
        scene.arrange([[name] for name in names])
        centres = np.array([scene.object_pose(name)[0][:2] for name in names])
        gaps = np.linalg.norm(centres[:, None] - centres[None], axis=2) + np.eye(count)
        assert gaps.min() > BLOCK_EDGE
