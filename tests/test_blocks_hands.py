"""The blocks stage's hand choices: wrist sides, elbow order, the way in to a grasp."""

import numpy as np
import pytest

from perception.objects import SeenObject, Stacks
from scenes.blocks_hands import elbow_order, grasp_yaw, wrist_sides
from scenes.blocks_scene import BLOCK_EDGE
from scenes.workbench import TABLE_HEIGHT


def test_the_left_hand_closes_just_above_zero_and_the_right_just_below_a_half_turn():
    assert grasp_yaw(0.0, "left") == pytest.approx(0.01)
    assert grasp_yaw(-0.05, "left") == pytest.approx(0.01)  # squared up by the fingers
    assert grasp_yaw(0.2, "left") == pytest.approx(0.2)
    assert grasp_yaw(0.0, "right") == pytest.approx(np.pi - 0.01)
    assert grasp_yaw(0.05, "right") == pytest.approx(np.pi - 0.01)
    assert grasp_yaw(-0.4, "left") == pytest.approx(-0.4 + np.pi / 2)


def _stack(names: str, y: float) -> tuple[SeenObject, ...]:
    half = np.full(3, BLOCK_EDGE / 2)
    return tuple(
        SeenObject(
            name, np.array([0.34, y, TABLE_HEIGHT + BLOCK_EDGE * (i + 0.5)]), half, 0.0, True, 99
        )
        for i, name in enumerate(names)
    )


def test_the_wrist_side_brings_the_elbow_down_beside_the_lower_neighbour():
    yaws = wrist_sides(0.0)  # just above zero, just below a half turn
    tall_inward = Stacks((_stack("BCDEF", -0.144), _stack("A", -0.216)), ())
    # the right hand putting A's neighbour down at -0.216 once swept its forearm through F
    assert elbow_order(yaws, "right", -0.216, tall_inward, "Z") == (yaws[1], yaws[0])
    tall_outward = Stacks((_stack("BCDEF", -0.288),), ())
    assert elbow_order(yaws, "right", -0.216, tall_outward, "Z") == yaws
    assert elbow_order(yaws, "left", 0.216, Stacks((_stack("BCDEF", 0.144),), ()), "Z") == yaws
    assert elbow_order(yaws, "left", 0.216, Stacks((_stack("BCDEF", 0.288),), ()), "Z") == (
        yaws[1],
        yaws[0],
    )
    assert elbow_order(yaws, "right", -0.216, Stacks((_stack("BCDEF", -0.144),), ()), "F") == (
        yaws[1],
        yaws[0],
    )  # four high without the block moved, still the taller side
    assert elbow_order(yaws, "right", -0.216, Stacks((), ()), "Z") == yaws  # nothing beside
