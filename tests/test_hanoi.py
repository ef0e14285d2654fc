"""The warehouse world: move a size-ordered stack of boxes (seed section 5.7)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.world_checks import assert_undo_restores, run_reference, task_reachable
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.hanoi import (
    DESTINATION,
    SOURCE,
    TEMPORARY,
    Hanoi,
    HanoiConfig,
    move_blocker,
    move_pallets,
)
from worlds.registry import get_world
from worlds.search import shortest_solution

TABLE_5_28 = {
    3: (81, 52, 7),
    4: (243, 160, 15),
    5: (729, 484, 31),
    6: (2_187, 1_456, 63),
    7: (6_561, 4_372, 127),
    8: (19_683, 13_120, 255),
    9: (59_049, 39_364, 511),
    10: (177_147, 118_096, 1023),
}


def stacks_of(assignment: tuple[int, ...]) -> tuple[tuple[int, ...], ...]:
    """The legal stacking that puts box ``i + 1`` on pallet ``assignment[i]``."""
    return tuple(
        tuple(size for size in range(len(assignment), 0, -1) if assignment[size - 1] == p)
        for p in range(3)
    )


# ------------------------------------------------------------------- counts
@pytest.mark.parametrize("boxes", sorted(TABLE_5_28))
def test_count_reproduces_table_5_28(boxes: int) -> None:
    counts = Hanoi.count(size=boxes)
    assert (counts["configurations"], counts["reachable"], counts["minimum"]) == TABLE_5_28[boxes]


@pytest.mark.parametrize("boxes", range(1, 8))
def test_the_reachable_count_is_what_breadth_first_search_finds(boxes: int) -> None:
    assert len(task_reachable(Hanoi(boxes))) == Hanoi.count(size=boxes)["reachable"]


@pytest.mark.parametrize("boxes", range(1, 6))
def test_the_legal_count_is_every_box_on_any_pallet_and_the_robot_facing_any(boxes: int) -> None:
    legal = {
        HanoiConfig(stacks_of(assignment), facing)
        for assignment in itertools.product(range(3), repeat=boxes)
        for facing in range(3)
    }
    assert len(legal) == Hanoi.count(size=boxes)["configurations"]
    assert task_reachable(Hanoi(boxes)) <= legal


def test_the_registry_knows_hanoi() -> None:
    assert get_world("hanoi") is Hanoi


# -------------------------------------------------------------- transitions
def test_the_start_has_every_box_on_source_and_the_robot_facing_destination() -> None:
    assert Hanoi(3).start() == HanoiConfig(((3, 2, 1), (), ()), DESTINATION)


def test_the_first_move_goes_from_the_right_stack_which_is_source() -> None:
    world = Hanoi(3)
    start = world.start()
    assert world.step(start, "MRF") == HanoiConfig(((3, 2), (), (1,)), DESTINATION)
    assert world.step(start, "MRL") == HanoiConfig(((3, 2), (1,), ()), TEMPORARY)
    for action in ("MFL", "MFR", "MLR", "MLF"):
        assert world.step(start, action) is start


def test_a_move_onto_a_smaller_box_fails_and_nothing_moves() -> None:
    world = Hanoi(2)
    config = HanoiConfig(((2,), (), (1,)), DESTINATION)  # right = Source, left = Temporary
    assert world.step(config, "MRF") is config
    assert world.step(config, "MFR") == HanoiConfig(((2, 1), (), ()), SOURCE)


def test_the_seed_two_box_trap_leaves_only_mfl_and_mfr() -> None:
    world = Hanoi(2)
    config = world.start()
    for action in ("MRF", "MRL", "MRF"):
        config = world.step(config, action)
    assert config == HanoiConfig(((), (2, 1), ()), TEMPORARY)
    legal = [a.name for a in world.actions if world.step(config, a.name) != config]
    assert legal == ["MFL", "MFR"]


def test_unknown_actions_raise() -> None:
    with pytest.raises(UnknownActionError):
        Hanoi(2).step(Hanoi(2).start(), "F")


def test_the_goal_is_every_box_on_destination_with_the_robot_facing_it() -> None:
    world = Hanoi(2)
    assert world.is_goal(HanoiConfig(((), (), (2, 1)), DESTINATION))
    assert not world.is_goal(HanoiConfig(((), (), (2, 1)), SOURCE))
    assert not world.is_goal(HanoiConfig(((), (2,), (1,)), DESTINATION))


@pytest.mark.parametrize("boxes", [1, 2, 3, 4])
def test_undo_restores_every_reachable_configuration(boxes: int) -> None:
    world = Hanoi(boxes)
    assert_undo_restores(world, task_reachable(world))


def test_mfl_and_mfr_undo_each_other_and_the_other_moves_need_a_reversal() -> None:
    world = Hanoi(3)
    config = world.step(world.start(), "MRF")
    assert world.undo(world.start(), "MRF", config) == ("UNDO_MRF",)
    after = world.step(config, "MFL")
    assert world.undo(config, "MFL", after) == ("MFR",)
    assert world.undo(config, "MLR", config) == ()


# --------------------------------------------------------------- perception
def test_the_descriptors_are_numbered_as_table_5_31() -> None:
    table = Hanoi(1).descriptor_table
    assert table.features == ("IsEven", "F>R", "F>L", "R>L", "EmptyRL")
    assert len(table) == 10
    assert table.rows[1] == (False, True, False, False, False)
    assert table.rows[8] == (True, False, True, True, False)
    assert table.rows[9] == (True, False, False, False, True)


def test_the_start_is_case_2_and_the_goal_is_emptyrl() -> None:
    assert Hanoi(3).descriptor(Hanoi(3).start()) == 2
    assert Hanoi(4).descriptor(Hanoi(4).start()) == 7
    assert Hanoi(3).descriptor(HanoiConfig(((), (), (3, 2, 1)), DESTINATION)) == 5
    assert Hanoi(4).descriptor(HanoiConfig(((), (), (4, 3, 2, 1)), DESTINATION)) == 10


@pytest.mark.parametrize("boxes", [2, 3, 4, 5])
def test_reachable_configurations_show_only_the_four_cases_of_table_5_30(boxes: int) -> None:
    world = Hanoi(boxes)
    cases = {world.features(config)[1:4] for config in task_reachable(world)}
    assert cases == {
        (False, False, False),
        (True, False, False),
        (False, False, True),
        (False, True, True),
    }


def test_an_empty_pallet_is_larger_than_any_box_and_no_larger_than_a_pallet() -> None:
    world = Hanoi(1)
    assert world.features(HanoiConfig(((1,), (), ()), DESTINATION)) == (
        False,
        True,  # F (empty Destination) > R (box on Source)
        False,  # F (empty) > L (empty Temporary): pallets tie
        False,
        False,
    )


def test_the_propositional_features_are_those_of_table_5_29() -> None:
    world = Hanoi(5)
    config = HanoiConfig(((5, 4, 3), (2, 1), ()), TEMPORARY)
    assert world.propositional(config) == (
        ("RobotPos", "T"),
        ("PalletS", (5, 4, 3)),
        ("PalletT", (2, 1)),
        ("PalletD", ()),
    )


# ------------------------------------------------------------- the policy
@pytest.mark.parametrize("boxes", range(1, 13))
def test_the_published_policy_moves_the_stack_in_exactly_2_to_the_n_minus_1_moves(
    boxes: int,
) -> None:
    world = Hanoi(boxes)
    result = run_reference(world)
    assert result.solved, result.reason
    assert result.physical_actions == world.optimum() == 2**boxes - 1


@pytest.mark.parametrize("boxes", range(1, 6))
def test_the_optimum_is_what_breadth_first_search_finds(boxes: int) -> None:
    assert shortest_solution(Hanoi(boxes)) == Hanoi(boxes).optimum()


def test_the_published_policy_does_not_care_about_box_sizes() -> None:
    result = run_reference(Hanoi(4, [10, 20, 30, 45]))
    assert result.solved and result.physical_actions == 15


# --------------------------------------------------------------- the domain
def test_the_training_examples_are_a_3_box_and_a_4_box_stack() -> None:
    assert [w.boxes for w in Hanoi.training_examples()] == [3, 4]


def test_random_builds_size_boxes_and_rejects_other_sizes() -> None:
    rng = np.random.default_rng(0)
    assert Hanoi.random(rng, 20).boxes == 20
    for size in (0, 31):
        with pytest.raises(SizeOutOfRangeError):
            Hanoi.random(rng, size)


def test_json_round_trips_with_and_without_sizes() -> None:
    world = Hanoi(3, [10, 20, 30])
    assert Hanoi.from_json(world.to_json()).to_json() == {"boxes": 3, "sizes": [10, 20, 30]}
    assert Hanoi.from_json({"boxes": 2}).sizes == (1, 2)


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({}, "missing the key 'boxes'"),
        ({"boxes": "3"}, "'boxes' must be int"),
        ({"boxes": 0}, "boxes must be a positive integer"),
        ({"boxes": 2, "sizes": [1]}, "sizes must list 2 box sizes"),
        ({"boxes": 2, "sizes": [2, 1]}, "strictly increasing"),
        ({"boxes": 2, "sizes": [0, 1]}, "positive integers"),
        ({"boxes": 2, "sizes": "12"}, "'sizes' must be list"),
    ],
)
def test_malformed_json_names_the_bad_value(document: dict, message: str) -> None:
    with pytest.raises(InvalidInstanceError, match=message):
        Hanoi.from_json(document)


def test_relabelled_sizes_keep_every_descriptor_and_propositional_feature() -> None:
    world = Hanoi(4)
    other, mapping = world.relabelled(np.random.default_rng(7))
    assert other.sizes != world.sizes
    assert mapping(world.start()) == other.start()
    for config in task_reachable(world):
        mapped = mapping(config)
        assert world.descriptor(config) == other.descriptor(mapped)
        assert world.propositional(config) == other.propositional(mapped)
        for action in ("MLR", "MRL", "MLF", "MRF", "MFL", "MFR"):
            assert mapping(world.step(config, action)) == other.step(mapped, action)


@settings(max_examples=50, deadline=None)
@given(boxes=st.integers(1, 8), moves=st.lists(st.sampled_from(list(range(6))), max_size=60))
def test_random_move_sequences_keep_stacks_ordered_and_a_seed_descriptor(
    boxes: int, moves: list[int]
) -> None:
    world = Hanoi(boxes)
    names = [a.name for a in world.actions]
    config = world.start()
    for move in moves:
        before, config = config, world.step(config, names[move])
        assert all(list(stack) == sorted(stack, reverse=True) for stack in config.stacks)
        assert sorted(box for stack in config.stacks for box in stack) == list(world.sizes)
        assert 1 <= world.descriptor(config) <= 10
        restored = config
        for reverse in world.undo(before, names[move], config):
            restored = world.step(restored, reverse)
        assert restored == before


def test_a_move_names_its_pallets_from_the_one_faced() -> None:
    assert move_pallets(DESTINATION, "MRL") == (SOURCE, TEMPORARY, TEMPORARY)
    assert move_pallets(SOURCE, "MFR") == (SOURCE, TEMPORARY, TEMPORARY)
    assert move_pallets(DESTINATION, "UNDO_MLR") == (DESTINATION, SOURCE, TEMPORARY)


def test_a_move_is_blocked_from_an_empty_pallet_or_onto_a_smaller_box() -> None:
    assert move_blocker((), (3,)) == "empty"
    assert move_blocker((3, 2), (1,)) == "smaller"
    assert move_blocker((3, 1), (2,)) is None
    assert move_blocker((1,), ()) is None
