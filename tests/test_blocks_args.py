"""Blocks world with task arguments: on(X, Y) for any two named blocks (7.3.1)."""

from __future__ import annotations

import numpy as np
import pytest

from learner.executor import execute
from learner.learn import learn
from tests.world_checks import assert_relabelling_maps_a_walk, assert_undo_restores
from worlds.blocks import Blocks
from worlds.blocks_args import BlocksArgs
from worlds.cheapest import cheapest_solution
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError
from worlds.search import reachable


def test_the_goal_names_the_two_argument_blocks_and_features_refer_to_them() -> None:
    world = BlocksArgs([["C", "F"], ["A"]], ["F", "A"])
    start = world.start()
    assert world.features(start) == ("O", "X", False)
    assert not world.is_goal(start)
    after = world.step(world.step(world.step(start, "UP"), "PUT"), "NEXT")
    assert world.features(after) == ("Y", "None", True)
    assert world.is_goal(world.step(after, "MOVS"))


def test_the_descriptor_table_is_table_5_9_with_argument_labels() -> None:
    default = Blocks([["A"], ["B"]]).descriptor_table
    table = BlocksArgs([["A"], ["B"]], ["A", "B"]).descriptor_table
    relabel = {"A": "X", "B": "Y"}
    assert table.features == default.features
    assert table.rows == tuple(tuple(relabel.get(c, c) for c in row) for row in default.rows)


def test_names_a_and_b_are_not_required_and_bad_goals_are_rejected() -> None:
    assert BlocksArgs([["P", "Q"]], ["Q", "P"]).optimum() == 0
    assert BlocksArgs([["P", "Q"]], ["P", "Q"]).optimum() == 2
    with pytest.raises(InvalidInstanceError, match="'Z'"):
        BlocksArgs([["P", "Q"]], ["Z", "P"])
    for goal in (["P"], ["P", "P"], "PQ", ["P", 3]):
        with pytest.raises(InvalidInstanceError, match="goal must be two distinct"):
            BlocksArgs([["P", "Q"]], goal)


def test_json_round_trips_and_a_missing_goal_is_named() -> None:
    world = BlocksArgs([["C", "B"], ["A"]], ["A", "C"])
    again = BlocksArgs.from_json(world.to_json())
    assert again.to_json() == {"stacks": [["C", "B"], ["A"]], "goal": ["A", "C"]}
    with pytest.raises(InvalidInstanceError, match="'goal'"):
        BlocksArgs.from_json({"stacks": [["A", "B"]]})


def test_random_instances_draw_distinct_goal_blocks_among_their_blocks() -> None:
    rng = np.random.default_rng(3)
    goals = set()
    for _ in range(200):
        world = BlocksArgs.random(rng, 4)
        assert world.variant == "args" and len(world.blocks) == 4
        assert set(world.goal) <= set(world.blocks) and world.goal[0] != world.goal[1]
        goals.add(world.goal)
    assert len(goals) == 12  # every ordered pair of A..D


def test_the_optimum_is_the_cheapest_solution_for_every_goal_of_three_blocks() -> None:
    for world in BlocksArgs.all_starts(3):
        assert world.optimum() == cheapest_solution(world)


def test_undo_restores_every_transition_and_relabelling_keeps_descriptors() -> None:
    rng = np.random.default_rng(5)
    world = BlocksArgs.random(rng, 6)
    assert_undo_restores(world, reachable(world, [world.start()], ["UP", "NEXT", "PUT"]))
    for seed in range(5):
        assert_relabelling_maps_a_walk(BlocksArgs.random(rng, 7), np.random.default_rng(seed), 60)


def test_one_learned_policy_solves_every_goal_of_every_start_of_four_blocks() -> None:
    result = learn(BlocksArgs, "args")
    env = SymbolicEnv()
    starts = BlocksArgs.all_starts(4)
    assert len(starts) == len(Blocks.all_starts(4)) * 12
    assert all(execute(result.policy, env, world).solved for world in starts)
