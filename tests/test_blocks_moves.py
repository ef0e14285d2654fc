"""The blocks stage's moves: where a block goes on the table, how high a hand rises."""

import numpy as np
import pytest

from perception.objects import Stacks
from scenes.blocks_moves import CARRY_CLEARANCE, BlockMover, _clear_of
from scenes.blocks_scene import BLOCK_EDGE, BlocksScene
from scenes.workbench import TABLE_HEIGHT
from tests.blocks_stacks import seen_stack


@pytest.fixture(scope="module")
def mover():
    scene = BlocksScene(list("ABCDEFGHIJ"))
    return BlockMover(scene, {}, {}, list)


def test_a_block_goes_to_the_free_place_on_its_side_nearest_the_middle(mover):
    stacks = [seen_stack("BC", 0.072), seen_stack("A", -0.144)]
    objects = [item for stack in stacks for item in stack]
    place = mover._table_place(objects, objects[1])  # C
    np.testing.assert_allclose(place, [0.34, 0.144])


def test_a_block_goes_across_when_its_sides_only_free_place_is_beside_a_five_high_stack(mover):
    # the reversing run: putting H down at 0.144 the left forearm knocked D off J-D
    stacks = [
        seen_stack("E", 0.36),
        seen_stack("A", 0.288),
        seen_stack("JBIGD", 0.216),
        seen_stack("CFH", 0.072),
    ]
    objects = [item for stack in stacks for item in stack]
    place = mover._table_place(objects, objects[-1])
    assert place[1] < 0.0  # a place on the right, not 0.144 on the left


def test_a_hand_rises_a_block_and_the_carry_clearance_above_the_tallest_stack():
    stacks = Stacks((seen_stack("AB", 0.216), seen_stack("C", -0.072)), ())
    assert _clear_of(stacks) == pytest.approx(TABLE_HEIGHT + 3 * BLOCK_EDGE + CARRY_CLEARANCE)
