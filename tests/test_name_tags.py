"""The name-tags world of seed section 5.2."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from learner.executor import execute
from learner.reference import reference_policy
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.name_tags import NameTags, NameTagsConfig
from worlds.search import reachable

# Table 5.1: tags -> (initial configurations, environment configurations).
TABLE_5_1 = {
    2: (2, 24),
    3: (6, 180),
    4: (24, 1_440),
    5: (120, 12_600),
    6: (720, 120_960),
    8: (40_320, 14_515_200),
    10: (3_628_800, 2_395_008_000),
    15: (1_307_674_368_000, 2_667_655_710_720_000),
}

# Table 5.5: the descriptor and the actions of every time step on Figure 5.1.
TABLE_5_5 = [
    ("D2", "x1,G"), ("D9", "R"), ("D8", "G"), ("D10", "PL"), ("D7", "q,L"), ("D9", "PR"),
    ("D1", "R"), ("D2", "x1,G"), ("D9", "R"), ("D8", "G"), ("D10", "PL"), ("D7", "q,L"),
    ("D9", "PR"), ("D1", "R"), ("D1", "R"), ("D2", "x1,G"), ("D9", "R"), ("D8", "G"),
    ("D10", "PL"), ("D7", "q,L"), ("D9", "PR"), ("D3", "L"), ("D2", "x1,G"), ("D9", "R"),
    ("D8", "G"), ("D10", "PL"), ("D7", "q,L"), ("D9", "PR"), ("D1", "R"), ("D1", "R"),
    ("D2", "x1,G"), ("D9", "R"), ("D8", "G"), ("D10", "PL"), ("D7", "q,L"), ("D9", "PR"),
    ("D1", "R"), ("D5", "Q"),
]  # fmt: skip


@pytest.mark.parametrize("tags", sorted(TABLE_5_1))
def test_counts_reproduce_every_row_of_table_5_1(tags: int) -> None:
    initial, configurations = TABLE_5_1[tags]
    assert NameTags.count(size=tags) == {
        "initial": initial,
        "configurations": configurations,
        "complete": 1,
    }


@pytest.mark.parametrize("tags", [2, 3, 4, 5])
def test_the_count_formula_matches_enumeration_of_reachable_configurations(tags: int) -> None:
    world = NameTags.random(np.random.default_rng(tags), tags)
    every = reachable(world, [world.start()], [a.name for a in world.actions])
    assert len(every) == NameTags.count(size=tags)["configurations"]
    assert sum(world.is_goal(c) for c in every) == 1


def test_the_reference_policy_reproduces_table_5_5_step_by_step() -> None:
    world = NameTags.figure_5_1()
    run = execute(reference_policy(world), SymbolicEnv(), world, trace=True)
    assert run.solved
    assert [(f"D{c.descriptor}", ",".join(c.actions)) for c in run.trace] == TABLE_5_5
    assert run.trace[3].state == NameTagsConfig(
        table=(None, None, "Bob", "Fay", "Cal", "Eve"), robot=1, left="Dan", right="Ann"
    )


def test_a_left_handed_robot_picks_up_with_the_left_hand_first() -> None:
    world = NameTags(["Bob", "Ann"])
    after = world.step(world.start(), "G")
    assert (after.left, after.right, after.table) == ("Bob", None, (None, "Ann"))
    after = world.step(world.step(after, "R"), "G")
    assert (after.left, after.right, after.table) == ("Bob", "Ann", (None, None))


@pytest.mark.parametrize(
    ("moves", "illegal"),
    [((), "L"), (("R",), "R"), ((), "PL"), ((), "PR"), (("G",), "G"), (("G", "R", "G"), "G")],
)
def test_an_illegal_action_returns_the_configuration_unchanged(moves, illegal) -> None:
    world = NameTags(["Bob", "Ann"])
    config = world.start()
    for move in moves:
        config = world.step(config, move)
    assert world.step(config, illegal) is config


def test_an_unknown_action_is_an_error_naming_the_valid_ones() -> None:
    world = NameTags(["Bob", "Ann"])
    with pytest.raises(UnknownActionError, match="valid actions: R, L, G, PL, PR"):
        world.step(world.start(), "JUMP")


def test_the_goal_needs_sorted_tags_and_the_robot_at_the_right_end() -> None:
    world = NameTags(["Ann", "Bob"])
    assert not world.is_goal(world.start())
    assert world.is_goal(world.step(world.start(), "R"))


def test_a_put_from_the_right_hand_is_undone_by_picking_up_with_the_right_hand() -> None:
    world = NameTags(["Bob", "Ann"])
    config = world.start()
    for move in ("G", "R", "G", "PL", "L"):  # left hand empty, Ann in the right hand
        config = world.step(config, move)
    before, after = config, world.step(config, "PR")
    assert world.undo(before, "PR", after) == ("GR",)
    assert world.step(after, "GR") == before
    assert world.step(after, "G") != before  # G would use the empty left hand


def test_moves_undo_each_other_and_an_unchanged_step_needs_no_undo() -> None:
    world = NameTags(["Bob", "Ann"])
    start = world.start()
    assert world.undo(start, "R", world.step(start, "R")) == ("L",)
    assert world.undo(start, "L", start) == ()


def test_the_descriptor_compares_the_held_tag_with_the_facing_tag() -> None:
    world = NameTags(["Dan", "Ann", "Bob"])
    holding_dan = world.step(world.start(), "G")
    assert world.features(holding_dan) == (1, None, None, "None", None)
    assert world.descriptor(world.step(holding_dan, "R")) == 8  # Dan after Ann: NotOk


def test_json_round_trips_and_bad_documents_name_the_problem() -> None:
    world = NameTags(["Cal", "Ann", "Bob"])
    assert NameTags.from_json(world.to_json()).names == world.names
    with pytest.raises(InvalidInstanceError, match="missing the key 'names'"):
        NameTags.from_json({"tags": []})
    with pytest.raises(InvalidInstanceError, match="must not repeat"):
        NameTags.from_json({"names": ["Ann", "Ann"]})


def test_random_instances_reject_sizes_out_of_range() -> None:
    with pytest.raises(SizeOutOfRangeError, match="tags=1 is out of range"):
        NameTags.random(np.random.default_rng(0), 1)


def test_the_published_policy_sorts_random_orders_of_up_to_fifteen_tags() -> None:
    rng = np.random.default_rng(7)
    for size in range(2, 16):
        world = NameTags.random(rng, size)
        assert execute(reference_policy(world), SymbolicEnv(), world).solved, world.names


def test_an_event_swaps_two_tags_beyond_the_robots_right_neighbour() -> None:
    world = NameTags(["Eve", "Dan", "Cal", "Bob", "Ann"])
    config = NameTagsConfig(("Eve", "Dan", "Cal", None, "Ann"), robot=0, left="Bob")
    changed = world.event(config, np.random.default_rng(0))
    assert changed == NameTagsConfig(("Eve", "Dan", "Ann", None, "Cal"), robot=0, left="Bob")
    assert world.event(replace(config, robot=1), np.random.default_rng(0)) is None
    assert world.refocused(config) == config  # no focus pointer
