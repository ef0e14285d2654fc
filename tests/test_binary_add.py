"""The binary addition world (seed section 5.5)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.reference import reference_policy
from tests.world_checks import assert_undo_restores, run_reference, task_reachable
from worlds.binary_add import BinaryAdd, BinaryAddConfig
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.registry import get_world
from worlds.search import reachable, shortest_solution

VARIANTS = BinaryAdd.variants

TABLE_5_19 = {
    3: (64, 14_355),
    4: (256, 218_475),
    5: (1_024, 3_146_139),
    6: (4_096, 43_806_843),
    7: (16_384, 596_540_475),
    8: (65_536, 7_996_088_763),
    9: (262_144, 105_916_021_947),
    10: (1_048_576, 1_389_945_502_395),
}


def all_problems(bits: int, variant: str) -> list[BinaryAdd]:
    numbers = ["".join(d) for d in itertools.product("01", repeat=bits)]
    return [BinaryAdd(a, b, variant) for a in numbers for b in numbers]


# ------------------------------------------------------------------- counts
@pytest.mark.parametrize("bits", sorted(TABLE_5_19))
def test_count_reproduces_table_5_19(bits: int) -> None:
    initial, configurations = TABLE_5_19[bits]
    counts = BinaryAdd.count(size=bits)
    assert (counts["initial"], counts["configurations"]) == (initial, configurations)


@pytest.mark.parametrize("bits", [1, 2, 3, 4])
def test_count_formula_matches_enumerating_every_problem_with_writes_and_moves(bits: int) -> None:
    problems = all_problems(bits, "compound")
    explored = sum(
        len(reachable(world, [world.start()], ["W0", "W1", "L", "R"])) for world in problems
    )
    assert BinaryAdd.count(size=bits) == {
        "initial": len(problems),
        "configurations": explored,
        "complete": len(problems),
    }


def test_the_registry_knows_binary_add_with_compound_as_default_variant() -> None:
    assert get_world("binary_add") is BinaryAdd
    assert BinaryAdd("1", "0").variant == "compound"


# -------------------------------------------------------------- transitions
def test_the_start_pads_the_addends_to_the_length_of_the_sum() -> None:
    start = BinaryAdd("1011", "0111").start()
    assert (start.addend1, start.addend2) == ("01011", "00111")
    assert start.result == (None,) * 5 and start.hand == 0
    assert BinaryAdd("0001", "0001").start().addend1 == "01"
    assert BinaryAdd("0", "0").start().width == 1


def test_writes_overwrite_the_cell_under_the_hand_and_moves_shift_the_hand() -> None:
    world = BinaryAdd("01", "01")
    config = world.step(world.start(), "W1")
    assert config.result == ("1", None)
    config = world.step(config, "W0.s")
    assert config.result == ("0", None)
    config = world.step(world.step(config, "L"), "W1.q")
    assert (config.result, config.hand) == (("0", "1"), 1)
    assert world.step(config, "R").hand == 0


@pytest.mark.parametrize(
    ("hand", "action"), [(0, "R"), (2, "L"), (2, "W0"), (2, "W1.s"), (2, "W0.q")]
)
def test_an_illegal_move_leaves_the_configuration_unchanged(hand: int, action: str) -> None:
    world = BinaryAdd("01", "01")
    config = BinaryAddConfig("10", "01", (None, None), hand, (False,) * 3)
    assert world.step(config, action) is config


def test_a_carry_write_marks_the_next_column_to_the_left_and_keeps_the_hand() -> None:
    world = BinaryAdd("01", "01", "carry")
    config = world.step(world.start(), "W0C")
    assert (config.result, config.hand, config.carries) == (("0", None), 0, (False, True, False))
    assert world.features(config) == ("Written", False)
    assert world.features(world.step(config, "L")) == ("00", True)


def test_a_carry_write_on_the_left_most_digit_marks_the_column_left_of_the_sum() -> None:
    world = BinaryAdd("1", "0", "carry")
    config = world.step(world.start(), "W1C")
    assert world.features(world.step(config, "L")) == (" ", True)
    assert world.descriptor(world.step(config, "L")) == 11


def test_actions_of_the_other_variant_are_unknown() -> None:
    with pytest.raises(UnknownActionError):
        BinaryAdd("1", "1").step(BinaryAdd("1", "1").start(), "W0C")
    with pytest.raises(UnknownActionError):
        BinaryAdd("1", "1", "carry").step(BinaryAdd("1", "1").start(), "W0.s")
    with pytest.raises(UnknownActionError):
        BinaryAdd("1", "1").action("EC")


def test_carry_writes_cost_two_and_compound_writes_cost_one() -> None:
    assert BinaryAdd("1", "1", "carry").action("W1C").cost == 2
    assert BinaryAdd("1", "1").action("W1.s").cost == 1
    assert BinaryAdd("1", "1").action("W1.s").switch == "sub"
    assert BinaryAdd("1", "1").action("W0.q").switch == "main"


def test_the_goal_needs_the_sum_and_the_hand_left_of_it() -> None:
    world = BinaryAdd("01", "01")
    right = BinaryAddConfig("01", "01", ("0", "1"), 2, (False,) * 3)
    assert world.is_goal(right)
    assert not world.is_goal(BinaryAddConfig("01", "01", ("0", "1"), 1, (False,) * 3))
    assert not world.is_goal(BinaryAddConfig("01", "01", ("1", "1"), 2, (False,) * 3))
    carry = BinaryAdd("01", "01", "carry")
    assert carry.is_goal(BinaryAddConfig("01", "01", ("0", "1"), 2, (False, True, True)))


@pytest.mark.parametrize("variant", VARIANTS)
def test_undo_restores_every_configuration_of_a_small_problem(variant: str) -> None:
    world = BinaryAdd("011", "001", variant)
    configs = reachable(world, [world.start()], [a.name for a in world.actions])
    assert_undo_restores(world, configs)


# --------------------------------------------------------------- perception
def test_the_compound_descriptors_are_numbered_as_table_5_21() -> None:
    table = BinaryAdd("0", "0").descriptor_table
    assert table.features == ("AddInfo",)
    assert [row[0] for row in table.rows] == ["00", "01", "10", "11", " ", "Written"]


def test_the_carry_descriptors_are_numbered_as_table_5_22() -> None:
    table = BinaryAdd("0", "0", "carry").descriptor_table
    assert table.features == ("AddInfo", "Carry")
    assert table.index(("00", False)) == 1 and table.index(("Written", False)) == 6
    assert table.index(("00", True)) == 7 and table.index(("11", True)) == 10
    assert table.index((" ", True)) == 11 and table.index(("Written", True)) == 12


def test_the_descriptor_reads_the_addend_digits_under_the_hand_upper_first() -> None:
    world = BinaryAdd("10", "00")
    start = world.start()
    assert world.features(start) == ("00",)
    assert world.features(world.step(start, "L")) == ("10",)
    assert world.descriptor(world.step(world.step(start, "L"), "L")) == 5


def test_the_propositional_features_are_those_of_table_5_20() -> None:
    world = BinaryAdd("1010", "1101")
    config = BinaryAddConfig("01010", "01101", ("1", None, "1", "1", "0"), 2, (False,) * 6)
    assert world.propositional(config) == (
        ("HandPos", 2),
        ("Addend1", "01010"),
        ("Addend2", "01101"),
        ("Sum", "011 1"),
    )
    carry = BinaryAdd("1010", "1101", "carry")
    marked = BinaryAddConfig("01010", "01101", (None,) * 5, 0, (False, True, *(False,) * 4))
    assert carry.propositional(marked)[-1] == ("Carry", "    c ")


# ------------------------------------------------------------ the policies
@pytest.mark.parametrize("variant", VARIANTS)
def test_the_published_policy_solves_the_training_problems(variant: str) -> None:
    for world in BinaryAdd.training_examples(variant):
        assert run_reference(world).solved, world.to_json()


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("bits", [2, 3])
def test_the_published_policy_solves_every_two_and_three_bit_problem(
    variant: str, bits: int
) -> None:
    for world in all_problems(bits, variant):
        result = run_reference(world)
        assert result.solved, (world.to_json(), result.reason)
        assert result.physical_actions == world.optimum()


@pytest.mark.parametrize("variant", VARIANTS)
def test_the_published_policy_solves_500_random_problems_of_1_to_64_bits(variant: str) -> None:
    rng = np.random.default_rng(55)
    for size in rng.integers(1, 65, size=500):
        world = BinaryAdd.random(rng, int(size), variant)
        result = run_reference(world)
        assert result.solved, (world.to_json(), result.reason)


def test_the_compound_policy_is_optimal_against_breadth_first_search() -> None:
    for world in [*all_problems(1, "compound"), *all_problems(2, "compound")]:
        result = run_reference(world)
        assert result.physical_actions == world.optimum() == shortest_solution(world)


def test_the_carry_policy_pays_for_its_carry_marks() -> None:
    world = BinaryAdd("0011", "1011", "carry")
    result = run_reference(world)
    assert result.physical_actions == world.optimum() == shortest_solution(world) == 8
    assert result.cost == 10  # two carry writes at 2 units each


def test_the_compound_policy_uses_one_sub_policy_and_the_carry_policy_none() -> None:
    assert reference_policy(BinaryAdd("1", "1")).subpolicies == 1
    assert reference_policy(BinaryAdd("1", "1", "carry")).subpolicies == 0


@settings(max_examples=60, deadline=None)
@given(
    a=st.integers(0, 2**40 - 1),
    b=st.integers(0, 2**40 - 1),
    variant=st.sampled_from(VARIANTS),
)
def test_the_published_policies_write_the_sum_of_any_two_numbers(
    a: int, b: int, variant: str
) -> None:
    bits = max(a.bit_length(), b.bit_length(), 1)
    world = BinaryAdd(format(a, f"0{bits}b"), format(b, f"0{bits}b"), variant)
    result = run_reference(world)
    assert result.solved and result.physical_actions == 2 * len(format(a + b, "b"))


# --------------------------------------------------------------- the domain
def test_the_training_examples_are_the_seven_problems_of_5_5_5() -> None:
    problems = ["+".join(w.to_json()["addends"]) for w in BinaryAdd.training_examples()]
    assert problems == ["0+0", "0+1", "1+0", "01+01", "001+011", "011+001", "0011+1011"]


def test_random_draws_addends_of_the_requested_bits_and_rejects_other_sizes() -> None:
    rng = np.random.default_rng(1)
    assert BinaryAdd.random(rng, 64, "carry").bits == 64
    for size in (0, 129):
        with pytest.raises(SizeOutOfRangeError):
            BinaryAdd.random(rng, size)


@pytest.mark.parametrize("variant", VARIANTS)
def test_json_round_trips(variant: str) -> None:
    world = BinaryAdd("0011", "1011", variant)
    again = BinaryAdd.from_json(world.to_json(), variant)
    assert again.to_json() == {"addends": ["0011", "1011"]} and again.variant == variant


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({}, "missing the key 'addends'"),
        ({"addends": "0011"}, "'addends' must be list"),
        ({"addends": ["1"]}, "exactly 2 addends"),
        ({"addends": ["12", "01"]}, "addend1 must be a non-empty string of 0 and 1"),
        ({"addends": ["01", 1]}, "addend2 must be"),
        ({"addends": ["01", "1"]}, "same number of bits"),
        ({"addends": ["", ""]}, "non-empty"),
    ],
)
def test_malformed_json_names_the_bad_value(document: dict, message: str) -> None:
    with pytest.raises(InvalidInstanceError, match=message):
        BinaryAdd.from_json(document)


@pytest.mark.parametrize("variant", VARIANTS)
def test_relabelling_with_leading_zeros_keeps_every_descriptor(variant: str) -> None:
    world = BinaryAdd("011", "001", variant)
    other, mapping = world.relabelled(np.random.default_rng(3))
    assert other.bits > world.bits
    assert other.start() == mapping(world.start())
    for config in task_reachable(world):
        assert world.descriptor(config) == other.descriptor(mapping(config))
        assert world.is_goal(config) == other.is_goal(mapping(config))
