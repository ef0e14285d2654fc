"""Warehouse world with a task argument: pick up the box of colour C (7.3.1)."""

from __future__ import annotations

import numpy as np
import pytest

from learner.executor import execute
from learner.learn import learn
from tests.world_checks import assert_relabelling_maps_a_walk, assert_undo_restores
from worlds.cheapest import cheapest_solution
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError
from worlds.green_box import GreenBox
from worlds.green_box_args import GreenBoxArgs, swap_colours
from worlds.search import reachable


def test_the_target_box_is_picked_up_and_green_boxes_are_ordinary_boxes() -> None:
    world = GreenBoxArgs(["GR", "G", ""], "R", 3)
    start = world.start()
    assert world.features(start) == ("Pallet", "None", False)
    assert world.features(world.step(world.step(start, "U"), "U")) == ("Target", "None", False)
    held = world.step(start, "G")
    assert world.is_goal(held) and world.features(held) == ("Target", "Target", False)
    other = GreenBoxArgs(["RG", "G", ""], "R", 3)
    green = other.step(other.start(), "G")
    assert not other.is_goal(green) and other.features(green)[1] == "notTarget"


def test_the_descriptor_table_is_table_5_16_with_target_classes() -> None:
    default = GreenBox(["G", "R"]).descriptor_table
    table = GreenBoxArgs(["G", "R"], "R").descriptor_table
    relabel = {"Green": "Target", "notGreen": "notTarget"}
    assert table.rows == tuple(tuple(relabel.get(c, c) for c in row) for row in default.rows)


def test_bad_targets_name_the_problem() -> None:
    with pytest.raises(InvalidInstanceError, match="exactly one target box 'R', got 2"):
        GreenBoxArgs(["RR", ""], "R")
    with pytest.raises(InvalidInstanceError, match="'Q' is not valid"):
        GreenBoxArgs(["R", "G"], "Q")
    with pytest.raises(InvalidInstanceError, match="colours=3 allows only G, R, B"):
        GreenBoxArgs(["R", "Y"], "Y", 3)


def test_json_round_trips_and_a_missing_target_is_named() -> None:
    world = GreenBoxArgs(["GR", "", "B"], "B", 4)
    assert GreenBoxArgs.from_json(world.to_json()).to_json() == {
        "pallets": ["GR", "", "B"],
        "colours": 4,
        "target": "B",
    }
    with pytest.raises(InvalidInstanceError, match="'target'"):
        GreenBoxArgs.from_json({"pallets": ["GR", ""]})


def test_random_warehouses_hold_one_box_of_a_uniform_target_colour() -> None:
    rng = np.random.default_rng(1)
    targets = set()
    for _ in range(300):
        world = GreenBoxArgs.random(rng, 6, colours=4)
        assert "".join(world.pallets).count(world.target) == 1
        targets.add(world.target)
    assert targets == {"G", "R", "B", "Y"}
    assert swap_colours(("GRR", "B"), "G", "R") == ("RGG", "B")


def test_undo_restores_transitions_and_relabelling_recolours_the_target() -> None:
    rng = np.random.default_rng(2)
    world = GreenBoxArgs.random(rng, 4, colours=3)
    assert_undo_restores(world, reachable(world, [world.start()], ["NXT", "U", "G", "PS"]))
    for seed in range(5):
        assert_relabelling_maps_a_walk(GreenBoxArgs.random(rng, 6), np.random.default_rng(seed), 60)


def test_one_learned_policy_solves_every_target_of_every_four_box_start() -> None:
    policy = learn(GreenBoxArgs, "args").policy
    env = SymbolicEnv()
    starts = GreenBoxArgs.all_starts(4, 3)
    assert len(starts) == 3 * len(GreenBox.all_starts(4, 3))
    assert all(execute(policy, env, world).solved for world in starts)
    assert cheapest_solution(starts[0]) is not None
