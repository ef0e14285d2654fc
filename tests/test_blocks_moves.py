"""The blocks stage's moves: where a block goes on the table, how high a hand rises."""

import numpy as np
import pytest

from perception.objects import SeenObject, Stacks
from scenes.blocks_moves import CARRY_CLEARANCE, BlockMover, _clear_of
from scenes.blocks_scene import BLOCK_EDGE, BlocksScene
from scenes.workbench import TABLE_HEIGHT


def _stack(names: str, y: float) -> tuple[SeenObject, ...]:
    half = np.full(3, BLOCK_EDGE / 2)
    return tuple(
        SeenObject(
            name, np.array([0.34, y, TABLE_HEIGHT + BLOCK_EDGE * (i + 0.5)]), half, 0.0, True, 99
        )
        for i, name in enumerate(names)
    )


@pytest.fixture(scope="module")
def mover():
    scene = BlocksScene(list("ABCDEFGHIJ"))
    return BlockMover(scene, {}, {}, list)


def test_a_block_goes_to_the_free_place_on_its_side_nearest_the_middle(mover):
    stacks = [_stack("BC", 0.072), _stack("A", -0.144)]
    objects = [item for stack in stacks for item in stack]
    place = mover._table_place(objects, objects[1])  # C
    np.testing.assert_allclose(place, [0.34, 0.144])


def test_a_block_goes_across_when_its_sides_only_free_place_is_beside_a_five_high_stack(mover):
    # the reversing run: putting H down at 0.144 the left forearm knocked D off J-D
    stacks = [_stack("E", 0.36), _stack("A", 0.288), _stack("JBIGD", 0.216), _stack("CFH", 0.072)]
    objects = [item for stack in stacks for item in stack]
    place = mover._table_place(objects, objects[-1])
    assert place[1] < 0.0  # a place on the right, not 0.144 on the left


def test_a_hand_rises_a_block_and_the_carry_clearance_above_the_tallest_stack():
    stacks = Stacks((_stack("AB", 0.216), _stack("C", -0.072)), ())
    assert _clear_of(stacks) == pytest.approx(TABLE_HEIGHT + 3 * BLOCK_EDGE + CARRY_CLEARANCE)
