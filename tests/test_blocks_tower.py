"""The tower task with the high-level action ON = on(X, Y) (worlds.blocks_tower)."""

from __future__ import annotations

import numpy as np
import pytest

from learner.executor import execute
from learner.learn import learn
from tests.world_checks import assert_relabelling_maps_a_walk, assert_undo_restores
from worlds.blocks_layouts import canonical
from worlds.blocks_tower import BlocksTower, TowerConfig, place_by_clearing
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError
from worlds.search import reachable


def test_on_clears_both_blocks_to_the_table_then_stacks_the_upper_one() -> None:
    stacks = canonical([("A", "C", "D"), ("B", "E")])
    expected = canonical([("A",), ("B", "C"), ("D",), ("E",)])
    assert place_by_clearing(stacks, "C", "B") == expected


def test_features_see_the_focus_pair_the_pairs_below_and_the_top() -> None:
    world = BlocksTower([["A", "B"], ["C"]], ["A", "B", "C"])
    start = world.start()
    assert world.features(start) == (True, True, False)
    up = world.step(start, "UPT")
    assert world.features(up) == (False, True, True)
    assert world.step(up, "UPT") == up
    built = world.step(up, "ON")
    assert world.is_goal(built) and built.stacks == (("A", "B", "C"),)
    assert world.step(built, "ON") == built
    assert world.step(built, "BASE") == TowerConfig(built.stacks, 0)


def test_bad_towers_are_rejected_with_the_bad_value_named() -> None:
    with pytest.raises(InvalidInstanceError, match="2 or more"):
        BlocksTower([["A", "B"]], ["A"])
    with pytest.raises(InvalidInstanceError, match="'Z'"):
        BlocksTower([["A", "B"]], ["A", "Z"])
    with pytest.raises(InvalidInstanceError, match="'Y' is not in the stacks"):
        BlocksTower([["A", "B"]], ["A", "B", "Y"])
    with pytest.raises(InvalidInstanceError, match="must not repeat"):
        BlocksTower([["A", "B"]], ["A", "B", "A"])
    world = BlocksTower([["C", "A"], ["B"]], ["B", "C", "A"])
    assert BlocksTower.from_json(world.to_json()).to_json() == world.to_json()


def test_undo_restores_every_transition_and_relabelling_keeps_descriptors() -> None:
    rng = np.random.default_rng(4)
    world = BlocksTower.random(rng, 3)
    assert_undo_restores(world, reachable(world, [world.start()], ["ON", "UPT", "BASE"]))
    for seed in range(5):
        assert_relabelling_maps_a_walk(BlocksTower.random(rng, 4), np.random.default_rng(seed), 40)


def test_random_towers_use_distinct_blocks_among_up_to_twice_as_many() -> None:
    rng = np.random.default_rng(0)
    for size in (2, 5, 12):
        world = BlocksTower.random(rng, size)
        assert len(world.tower) == size <= len(world.blocks) <= 2 * size


def test_a_policy_learned_on_the_model_builds_500_random_towers_of_3_to_6_blocks() -> None:
    policy = learn(BlocksTower, "tower").policy
    rng = np.random.default_rng(1)
    env = SymbolicEnv()
    for _ in range(500):
        world = BlocksTower.random(rng, int(rng.integers(3, 7)))
        assert execute(policy, env, world).solved, world.to_json()
