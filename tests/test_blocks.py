"""The blocks world of seed section 5.3: stack block A on block B."""

from __future__ import annotations

from itertools import product

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.executor import execute
from learner.reference import reference_policy
from tests.world_checks import assert_relabelling_maps_a_walk
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_layouts import block_names, count_layouts, layouts, locate
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.search import reachable, shortest_solution

# Table 5.7: blocks -> (physical configurations, mental and physical configurations).
TABLE_5_7 = {
    3: (13, 156),
    4: (73, 1_460),
    5: (501, 15_030),
    6: (4_051, 170_142),
    7: (37_633, 2_107_448),
    8: (394_353, 28_393_416),
    9: (4_596_553, 413_689_770),
    10: (58_941_091, 6_483_520_010),
}

# Table 5.9, with the seed's letter O for "other block" (printed as 0 in the text).
TABLE_5_9 = [
    ("O", "A", False), ("O", "B", False), ("O", "O", False), ("O", "None", False),
    ("O", "A", True), ("O", "B", True), ("O", "O", True), ("O", "None", True),
    ("A", "B", False), ("A", "O", False), ("A", "None", False),
    ("A", "B", True), ("A", "O", True), ("A", "None", True),
    ("B", "A", False), ("B", "O", False), ("B", "None", False),
    ("B", "A", True), ("B", "O", True), ("B", "None", True),
]  # fmt: skip

SEEDS = st.integers(min_value=0, max_value=2**32 - 1)


def every_configuration(size: int) -> set[BlocksConfig]:
    names = block_names(size)
    return {
        BlocksConfig(layout, focus, sticker)
        for layout in layouts(names)
        for focus, sticker in product(names, (None, *names))
    }


def run(world: Blocks):
    return execute(reference_policy(world), SymbolicEnv(), world)


@pytest.mark.parametrize("size", sorted(TABLE_5_7))
def test_counts_reproduce_every_row_of_table_5_7(size: int) -> None:
    physical, configurations = TABLE_5_7[size]
    assert Blocks.count(size=size) == {"physical": physical, "configurations": configurations}


@pytest.mark.parametrize("size", [2, 3, 4, 5, 6])
def test_the_layout_formula_matches_enumeration(size: int) -> None:
    every = list(layouts(block_names(size)))
    assert len(every) == len(set(every)) == count_layouts(size)


@pytest.mark.parametrize("size", [3, 4])
def test_the_configuration_count_is_layouts_times_focus_times_sticker(size: int) -> None:
    assert len(every_configuration(size)) == Blocks.count(size=size)["configurations"]


@pytest.mark.parametrize("size", [3, 4])
def test_from_every_start_all_configurations_are_reachable_but_sticker_above_focus_towers(
    size: int,
) -> None:
    # In a single tower NEXT does nothing and the pointer only goes UP, so once a
    # block is stickered the pointer can never be below it: Table 5.7 counts those too.
    world = Blocks.all_starts(size)[0]
    starts = [start.start() for start in Blocks.all_starts(size)]
    seen = reachable(world, starts, [a.name for a in world.actions])

    def unreachable(c: BlocksConfig) -> bool:
        if len(c.stacks) > 1 or c.sticker is None:
            return False
        return locate(c.stacks, c.focus)[1] < locate(c.stacks, c.sticker)[1]

    assert seen == {c for c in every_configuration(size) if not unreachable(c)}


def test_the_descriptor_table_is_table_5_9() -> None:
    world = Blocks([["A"], ["B"]])
    assert world.descriptor_table.features == ("FocusBlock", "OnFocusBlk", "VSinUse")
    assert list(world.descriptor_table.rows) == TABLE_5_9


def test_training_example_3_gives_tables_5_10_and_5_11_and_descriptor_d16() -> None:
    example = Blocks.training_examples()[2]
    start = example.start()
    assert start.focus == "B"
    assert example.propositional(start) == (
        ("Stack", "B"), ("Position", 1), ("Stickered", None),
        ("OnA", "D"), ("OnB", "C"), ("OnC", None), ("OnD", None),
    )  # fmt: skip
    assert example.features(start) == ("B", "O", False)
    assert example.descriptor(start) == 16


def test_there_are_eleven_training_examples_of_the_sizes_chapter_4_lists() -> None:
    examples = Blocks.training_examples()
    assert sorted(len(e.blocks) for e in examples) == [2, 2, 4, 4, 4, 4, 5, 5, 6, 7, 10]
    assert examples[0].stacks == (("A",), ("B",)) and examples[1].stacks == (("A", "B"),)


def test_figure_5_3_gives_table_5_8_and_the_moves_the_text_describes() -> None:
    world, config = Blocks.figure_5_3()
    assert world.propositional(config)[:10] == (
        ("Stack", "E"), ("Position", 2), ("Stickered", "D"),
        ("OnA", "G"), ("OnB", "H"), ("OnC", "D"), ("OnD", None),
        ("OnE", "A"), ("OnF", None), ("OnG", None),
    )  # fmt: skip
    moved = world.step(config, "MOVS")
    assert moved.stacks == (("B", "H"), ("C",), ("E", "A", "G", "D"), ("F",))
    assert (moved.focus, moved.sticker) == ("A", None)
    assert world.step(config, "MOVT").stacks == (("B", "H"), ("C", "D"), ("E", "A"), ("F",), ("G",))
    assert world.step(config, "NEXT").focus == "F"
    assert world.step(config, "UP").focus == "G"


def test_next_visits_the_stacks_bottoms_in_alphabetical_order_cyclically() -> None:
    world = Blocks([["D", "A"], ["B"], ["C"]])
    config = world.start()
    visited = []
    for _ in range(4):
        config = world.step(config, "NEXT")
        visited.append(config.focus)
    assert visited == ["B", "C", "D", "B"]


def test_moving_the_focused_top_block_to_the_table_moves_the_pointer_down() -> None:
    world = Blocks([["C", "A", "B"]])
    top = world.step(world.step(world.start(), "UP"), "UP")
    after = world.step(top, "MOVT")
    assert (after.stacks, after.focus) == ((("B",), ("C", "A")), "A")
    kept = world.step(world.start(), "MOVT")
    assert kept.focus == "C"


def test_the_sticker_stays_on_a_block_moved_to_the_table_and_movs_frees_it() -> None:
    world = Blocks([["B", "A"], ["C"]])
    stickered = world.step(world.step(world.start(), "UP"), "PUT")
    after = world.step(world.step(stickered, "DOWN"), "MOVT")
    assert after.sticker == "A" and after.stacks == (("A",), ("B",), ("C",))
    assert after.focus == "B"
    stacked = world.step(after, "MOVS")
    assert stacked.sticker is None and world.is_goal(stacked)


@pytest.mark.parametrize(
    ("stacks", "moves", "illegal"),
    [
        ([["A", "B"]], ("UP",), "UP"),  # the top block has nothing above it
        ([["A", "B"]], (), "NEXT"),  # one stack only
        ([["A"], ["B"]], ("PUT",), "PUT"),  # sticker in use
        ([["A"], ["B"]], (), "MOVS"),  # no stickered block
        ([["A", "C"], ["B"]], ("PUT", "NEXT"), "MOVS"),  # the stickered block is not clear
        ([["A"], ["B"]], ("PUT",), "MOVS"),  # the stickered block tops the focus stack
        ([["A"], ["B"]], (), "MOVT"),  # a single-block stack
        ([["A"], ["B"]], (), "DOWN"),
        ([["A"], ["B"]], (), "UNPUT"),
        ([["A"], ["B"]], (), "MOV.A.Table"),  # already on the table
        ([["A", "C"], ["B"]], (), "MOV.A.B"),  # A is not clear
    ],
)
def test_an_illegal_action_returns_the_configuration_unchanged(stacks, moves, illegal) -> None:
    world = Blocks(stacks)
    config = world.start()
    for move in moves:
        config = world.step(config, move)
    assert world.step(config, illegal) is config


def test_an_unknown_action_is_an_error_naming_the_valid_ones() -> None:
    world = Blocks([["A"], ["B"]])
    with pytest.raises(UnknownActionError, match="valid actions: UP, NEXT, PUT, MOVS, MOVT"):
        world.step(world.start(), "MOVF")


def test_the_goal_is_a_directly_on_b_wherever_the_focus_and_sticker_are() -> None:
    assert Blocks([["B", "A"]]).is_goal(Blocks([["B", "A"]]).start())
    assert not Blocks([["B", "C", "A"]]).is_goal(Blocks([["B", "C", "A"]]).start())
    assert not Blocks([["A", "B"]]).is_goal(Blocks([["A", "B"]]).start())


def test_a_move_to_the_table_is_undone_by_the_named_move_back_and_the_pointer_up() -> None:
    world = Blocks([["C", "A", "B"]])
    before = world.step(world.step(world.start(), "UP"), "UP")
    after = world.step(before, "MOVT")
    assert world.undo(before, "MOVT", after) == ("MOV.B.A", "UP")


def test_a_stack_move_is_undone_by_restickering_and_moving_the_block_back() -> None:
    world = Blocks([["C", "A"], ["B"]])
    before = world.step(world.step(world.step(world.start(), "UP"), "PUT"), "NEXT")
    after = world.step(before, "MOVS")
    assert world.undo(before, "MOVS", after) == ("UP", "PUT", "DOWN", "MOV.A.C")


@settings(max_examples=40, deadline=None)
@given(seed=SEEDS)
def test_undo_restores_every_transition_of_a_random_walk_reversal_moves_included(seed) -> None:
    rng = np.random.default_rng(seed)
    world = Blocks.random(rng, int(rng.integers(2, 7)))
    names = [a.name for a in (*world.actions, *world.reversal_actions)]
    config = world.start()
    for _ in range(40):
        action = names[int(rng.integers(len(names)))] if rng.random() < 0.3 else None
        action = action or world.actions[int(rng.integers(len(world.actions)))].name
        after = world.step(config, action)
        restored = after
        for undo in world.undo(config, action, after):
            restored = world.step(restored, undo)
        assert restored == config, (config, action, world.undo(config, action, after))
        config = after


@settings(max_examples=30, deadline=None)
@given(seed=SEEDS)
def test_relabelling_maps_every_transition_and_descriptor_onto_the_other_instance(seed) -> None:
    rng = np.random.default_rng(seed)
    world = Blocks.random(rng, int(rng.integers(2, 9)))
    assert_relabelling_maps_a_walk(world, rng, steps=40)


def test_json_round_trips_and_bad_documents_name_the_problem() -> None:
    world = Blocks([["B", "C"], ["A", "D"]])
    again = Blocks.from_json(world.to_json())
    assert again.stacks == world.stacks and again.start() == world.start()
    bad = [
        ({"blocks": []}, "missing the key 'stacks'"),
        ({"stacks": "AB"}, "'stacks' must be list"),
        ({"stacks": [["A"], []]}, "non-empty lists"),
        ({"stacks": [["A", "A"], ["B"]]}, "must not repeat"),
        ({"stacks": [["A"], ["C"]]}, "must include blocks 'A' and 'B'"),
        ({"stacks": [["A"], ["B"], ["Table"]]}, "'Table' is not valid"),
        ({"stacks": [["A"], ["B", "C.1"]]}, "'C.1' is not valid"),
        ({"stacks": [["A"], ["B", 3]]}, "non-empty strings"),
    ]
    for document, message in bad:
        with pytest.raises(InvalidInstanceError, match=message):
            Blocks.from_json(document)


@pytest.mark.parametrize("size", [1, 101])
def test_random_instances_reject_sizes_out_of_range(size: int) -> None:
    with pytest.raises(SizeOutOfRangeError, match=f"blocks={size} is out of range"):
        Blocks.random(np.random.default_rng(0), size)


def test_random_instances_use_one_to_five_stacks_never_more_than_blocks() -> None:
    rng = np.random.default_rng(3)
    counts = {size: set() for size in (2, 3, 12)}
    for size in counts:
        for _ in range(200):
            world = Blocks.random(rng, size)
            assert world.blocks == block_names(size)
            counts[size].add(len(world.stacks))
    assert counts == {2: {1, 2}, 3: {1, 2, 3}, 12: {1, 2, 3, 4, 5}}


def test_the_published_policy_solves_its_eleven_training_examples_optimally() -> None:
    for example in Blocks.training_examples():
        result = run(example)
        assert result.solved, (example.stacks, result.reason)
        assert result.physical_actions == example.optimum()


@pytest.mark.parametrize("size", [2, 3, 4, 5])
def test_the_published_policy_solves_every_start_of_up_to_five_blocks_optimally(size: int) -> None:
    for world in Blocks.all_starts(size):
        result = run(world)
        assert result.solved, (world.stacks, result.reason)
        assert result.physical_actions == world.optimum()


def test_the_published_policy_solves_2000_random_worlds_of_2_to_25_blocks_optimally() -> None:
    rng = np.random.default_rng(5312)
    for _ in range(2000):
        world = Blocks.random(rng, int(rng.integers(2, 26)))
        result = run(world)
        assert result.solved, (world.stacks, result.reason)
        assert result.physical_actions == world.optimum()


@pytest.mark.parametrize("size", [2, 3, 4])
def test_the_optimum_formula_matches_breadth_first_search(size: int) -> None:
    for world in Blocks.all_starts(size):
        assert world.optimum() == shortest_solution(world), world.stacks


def test_an_event_moves_one_clear_block_and_keeps_the_focus_and_the_sticker() -> None:
    world = Blocks([["A", "C"], ["B"]])
    config = BlocksConfig(world.start().stacks, "C", "B")
    seen = set()
    for seed in range(40):
        changed = world.event(config, np.random.default_rng(seed))
        assert changed is not None and (changed.focus, changed.sticker) == ("C", "B")
        seen.add(changed.stacks)
    # C to the table, C onto B, B onto C: the three legal moves of a clear block
    assert seen == {(("A",), ("B",), ("C",)), (("A",), ("B", "C")), (("A", "C", "B"),)}


def test_refocusing_puts_the_focus_on_the_left_most_bottom_block_without_a_sticker() -> None:
    world = Blocks([["C", "A"], ["B"]])
    config = BlocksConfig(world.start().stacks, "A", "B")
    assert world.refocused(config) == BlocksConfig(config.stacks, "B", None)
