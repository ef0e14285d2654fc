"""The blocks stage's hand choices: wrist sides, elbow order, the way in to a grasp."""

import itertools

import numpy as np
import pytest

from perception.objects import SeenObject, Stacks
from scenes.blocks_hands import (
    CLEAR_MARGIN,
    TURN_STEP,
    ApproachPlanner,
    elbow_order,
    grasp_pose,
    grasp_yaw,
    turning_targets,
    wrist_sides,
)
from scenes.blocks_scene import BlocksScene, hand_over
from scenes.workbench import TABLE_HEIGHT
from skills.arm.ik import HandTarget, top_down_rotation
from tests.blocks_stacks import seen_stack


def test_the_left_hand_closes_just_above_zero_and_the_right_just_below_a_half_turn():
    assert grasp_yaw(0.0, "left") == pytest.approx(0.01)
    assert grasp_yaw(-0.05, "left") == pytest.approx(0.01)  # squared up by the fingers
    assert grasp_yaw(0.2, "left") == pytest.approx(0.2)
    assert grasp_yaw(0.0, "right") == pytest.approx(np.pi - 0.01)
    assert grasp_yaw(0.05, "right") == pytest.approx(np.pi - 0.01)
    assert grasp_yaw(-0.4, "left") == pytest.approx(-0.4 + np.pi / 2)


def test_the_wrist_side_brings_the_elbow_down_beside_the_lower_neighbour():
    yaws = wrist_sides(0.0)  # just above zero, just below a half turn
    tall_inward = Stacks((seen_stack("BCDEF", -0.144), seen_stack("A", -0.216)), ())
    # the right hand putting A's neighbour down at -0.216 once swept its forearm through F
    assert elbow_order(yaws, "right", -0.216, tall_inward, "Z") == (yaws[1], yaws[0])
    tall_outward = Stacks((seen_stack("BCDEF", -0.288),), ())
    assert elbow_order(yaws, "right", -0.216, tall_outward, "Z") == yaws
    assert elbow_order(yaws, "left", 0.216, Stacks((seen_stack("BCDEF", 0.144),), ()), "Z") == yaws
    assert elbow_order(yaws, "left", 0.216, Stacks((seen_stack("BCDEF", 0.288),), ()), "Z") == (
        yaws[1],
        yaws[0],
    )
    assert elbow_order(yaws, "right", -0.216, Stacks((seen_stack("BCDEF", -0.144),), ()), "F") == (
        yaws[1],
        yaws[0],
    )  # four high without the block moved, still the taller side
    assert elbow_order(yaws, "right", -0.216, Stacks((), ()), "Z") == yaws  # nothing beside


@pytest.fixture(scope="module")
def scene():
    return BlocksScene(list("ABCDEFGH"))


def _on_hand_over(name: str) -> SeenObject:
    x, y = hand_over()
    return SeenObject(name, np.array([x, y, TABLE_HEIGHT + 0.02]), np.full(3, 0.02), 0.0, True, 99)


def test_a_line_that_turns_the_hand_ends_at_its_target_in_small_steps():
    start = HandTarget(np.zeros(3), np.eye(3))
    end = HandTarget(np.array([0.1, 0.0, 0.0]), top_down_rotation(0.0))
    targets = turning_targets(start, end, 0.03)
    np.testing.assert_allclose(targets[-1].position, end.position)
    np.testing.assert_allclose(targets[-1].rotation, end.rotation, atol=1e-9)
    poses = [start, *targets]
    for first, second in itertools.pairwise(poses):
        turn = np.arccos(np.clip((np.trace(first.rotation.T @ second.rotation) - 1) / 2, -1, 1))
        assert turn <= TURN_STEP + 1e-9
        assert np.linalg.norm(second.position - first.position) <= 0.03


def test_the_grasp_pose_keeps_the_fingertips_above_the_surface_under_a_flat_object():
    flat = SeenObject("A", np.array([0.3, 0.0, 0.405]), np.array([0.02, 0.02, 0.005]), 0.0, True, 9)
    assert grasp_pose(flat, 0.0).position[2] == pytest.approx(0.4 + 0.016)
    cube = _on_hand_over("A")
    np.testing.assert_allclose(grasp_pose(cube, 0.0).position, cube.position)


def test_with_nothing_beside_the_grasp_the_hand_comes_in_by_the_skills_own_transfer(scene):
    block = _on_hand_over("B")
    approach = ApproachPlanner(scene.arms).plan(
        "left", lambda yaw: grasp_pose(block, yaw), 0.05, wrist_sides(0.0), [], [block]
    )
    assert approach.moves == () and approach.clearance >= CLEAR_MARGIN


def test_beside_a_four_high_stack_the_receiving_hand_comes_in_another_way_clear_of_it(scene):
    # the reversing run's stop: C-E on the innermost left place, the left hand reaching
    # down to B on the hand-over place by the skill's transfer struck E with its forearm
    block, stacks = (
        _on_hand_over("B"),
        Stacks((seen_stack("A", 0.216), seen_stack("CFHE", 0.072)), ()),
    )
    others = [item for stack in stacks.stacks for item in stack]
    yaws = elbow_order(wrist_sides(0.0), "left", 0.0, stacks, "B")
    planner = ApproachPlanner(scene.arms)
    above = grasp_pose(block, yaws[1]).shifted([0.0, 0.0, 0.05])
    transfer = tuple(scene.arms.transfer("left", above))
    own = planner._checked("left", transfer, grasp_pose(block, yaws[1]), others, [block])
    approach = planner.plan("left", lambda yaw: grasp_pose(block, yaw), 0.05, yaws, others, [block])
    assert own < CLEAR_MARGIN <= approach.clearance
    assert approach.moves != ()


def test_the_way_back_is_the_scenes_own_when_nothing_stands_near(scene):
    planner = ApproachPlanner(scene.arms)
    moves = planner.way_back(scene, "right", [], TABLE_HEIGHT)
    own = scene.look_moves("right", TABLE_HEIGHT)
    assert len(moves) == len(own)
    for planned, expected in zip(moves, own, strict=True):
        np.testing.assert_array_equal(planned, expected)


def test_beside_a_three_high_stack_the_hand_comes_down_from_the_highest_pose_above(scene):
    # the reversing run: every other way in to A on the innermost right place swept the
    # right forearm, or the joint move in, through B atop D, F, B one place outward
    block = seen_stack("A", -0.072)
    stacks = Stacks((block, seen_stack("DFB", -0.144), seen_stack("E", -0.216)), ())
    others = [item for stack in stacks.stacks[1:] for item in stack]
    yaws = elbow_order(wrist_sides(0.0), "right", -0.072, stacks, "A")
    planner = ApproachPlanner(scene.arms)
    approach = planner.plan(
        "right", lambda yaw: grasp_pose(block[0], yaw), 0.05, yaws, others, block
    )
    assert approach.clearance >= CLEAR_MARGIN


def test_a_clear_transfer_is_taken_without_planning_the_other_ways(scene, monkeypatch):
    block = _on_hand_over("B")
    planner = ApproachPlanner(scene.arms)
    planned = []
    transfer = scene.arms.transfer
    monkeypatch.setattr(
        scene.arms, "transfer", lambda side, above: planned.append(above) or transfer(side, above)
    )
    monkeypatch.setattr(planner, "_ways_in", lambda side, above: planned.append("ways") or iter(()))
    approach = planner.plan(
        "left", lambda yaw: grasp_pose(block, yaw), 0.05, wrist_sides(0.0), [], [block]
    )
    assert approach.moves == () and approach.yaw == wrist_sides(0.0)[0]
    assert len(planned) == 1  # the first wrist side's transfer alone


def test_the_ways_back_after_a_clear_one_are_not_planned(scene, monkeypatch):
    planner = ApproachPlanner(scene.arms)
    looks = []
    look_moves = scene.look_moves
    monkeypatch.setattr(
        scene,
        "look_moves",
        lambda side, clear_of: looks.append(clear_of) or look_moves(side, clear_of),
    )
    planner.way_back(scene, "right", [], 0.9)
    assert looks == [0.9]
