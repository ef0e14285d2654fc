"""The warehouse world of seed section 5.4: pick up the green box."""

from __future__ import annotations

from itertools import product

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.executor import execute
from learner.reference import reference_policy
from tests.world_checks import assert_relabelling_maps_a_walk
from worlds.cheapest import cheapest_solution
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.green_box import COLOURS, GreenBox, GreenBoxConfig

# Table 5.16 (D9 and D18: the focus is a don't care once the green box is held).
TABLE_5_16 = [
    (focus, holding, one_stack)
    for one_stack in (False, True)
    for focus, holding in [
        ("Pallet", "None"), ("AboveStack", "None"), ("notGreen", "None"), ("Green", "None"),
        ("Pallet", "notGreen"), ("AboveStack", "notGreen"), ("notGreen", "notGreen"),
        ("Green", "notGreen"), (None, "Green"),
    ]
]  # fmt: skip

SEEDS = st.integers(min_value=0, max_value=2**32 - 1)


def run(world: GreenBox):
    return execute(reference_policy(world), SymbolicEnv(), world)


def walk_to(world: GreenBox, *moves: str) -> GreenBoxConfig:
    config = world.start()
    for move in moves:
        config = world.step(config, move)
    return config


@pytest.mark.parametrize(("colours", "physical"), [(3, 10_080), (4, 51_030)])
def test_counts_reproduce_the_five_box_figures_of_5_4_1(colours: int, physical: int) -> None:
    assert GreenBox.count(size=5, colours=colours) == {"physical": physical}


@pytest.mark.parametrize(("size", "colours"), [(2, 2), (2, 3), (3, 2), (3, 3)])
def test_the_count_formula_matches_brute_force_enumeration(size: int, colours: int) -> None:
    stacks = [
        "".join(s) for height in range(size + 1) for s in product(COLOURS[:colours], repeat=height)
    ]
    arrangements = [
        p
        for p in product(stacks, repeat=size)
        if len("".join(p)) == size and "".join(p).count("G") == 1
    ]
    assert len(arrangements) == GreenBox.count(size=size, colours=colours)["physical"]


@pytest.mark.parametrize(("size", "colours"), [(3, 3), (4, 3), (5, 3), (5, 4)])
def test_all_starts_are_distinct_and_as_many_as_the_count(size: int, colours: int) -> None:
    pallets = [world.pallets for world in GreenBox.all_starts(size, colours)]
    assert (
        len(pallets) == len(set(pallets)) == GreenBox.count(size=size, colours=colours)["physical"]
    )


def test_the_descriptor_table_is_table_5_16() -> None:
    world = GreenBox.training_examples()[0]
    assert world.descriptor_table.features == ("FocusObj", "Holding", "OneStack")
    assert list(world.descriptor_table.rows) == TABLE_5_16


def test_figure_5_5_gives_table_5_15() -> None:
    world = GreenBox(["RB", "R", "", "BG", ""])
    config = GreenBoxConfig(world.pallets, robot=1, focus=1)
    assert world.propositional(config) == (
        ("RobotPos", 2), ("HoldingBox", None),
        ("Pallet1", "RB"), ("Pallet2", "R"), ("Pallet3", ""), ("Pallet4", "BG"), ("Pallet5", ""),
        ("FocusPos", 1),
    )  # fmt: skip
    assert world.features(config) == ("notGreen", "None", False)


def test_training_example_1_is_a_red_box_on_the_green_box_on_the_first_of_two_pallets() -> None:
    examples = GreenBox.training_examples()
    assert [len(e.pallets) for e in examples] == [2, 3, 4, 7]
    assert examples[0].pallets == ("GR", "")
    assert examples[0].descriptor(examples[0].start()) == 10  # Pallet, None, OneStack


def test_the_robot_starts_at_the_left_most_stack_looking_at_its_pallet() -> None:
    world = GreenBox(["", "", "RGB"])
    assert world.start() == GreenBoxConfig(("", "", "RGB"), robot=2, holding=None, focus=0)


def test_next_drives_to_the_next_non_empty_pallet_cyclically_focus_on_its_pallet() -> None:
    world = GreenBox(["R", "", "GBB", ""])
    looked_up = walk_to(world, "U")
    assert world.step(looked_up, "NXT") == GreenBoxConfig(world.pallets, robot=2, focus=0)
    assert walk_to(world, "NXT", "NXT").robot == 0


def test_the_focus_moves_up_the_stack_to_above_its_top_box() -> None:
    world = GreenBox(["RG", ""])
    seen = []
    config = world.start()
    for _ in range(3):
        seen.append(world.features(config)[0])
        config = world.step(config, "U")
    seen.append(world.features(config)[0])
    assert seen == ["Pallet", "notGreen", "Green", "AboveStack"]


def test_get_and_put_track_the_box_with_the_focus() -> None:
    world = GreenBox(["GR", "B", ""])
    holding = walk_to(world, "G")
    assert (holding.pallets, holding.holding, holding.focus) == (("G", "B", ""), "R", -1)
    assert world.features(holding) == ("notGreen", "notGreen", False)
    on_stack = world.step(world.step(holding, "NXT"), "PS")
    assert on_stack == GreenBoxConfig(("G", "BR", ""), robot=1, holding=None, focus=2)


def test_put_on_pallet_carries_the_box_to_the_first_empty_pallet_to_the_right() -> None:
    world = GreenBox(["", "BB", "G", "RRR", "", ""])
    after = walk_to(world, "NXT", "NXT", "G", "PP")  # from pallet 4: pallet 5 is empty
    assert after == GreenBoxConfig(("", "BB", "G", "RR", "R", ""), robot=4, focus=1)
    wrapped = walk_to(GreenBox(["R", "", "G", "BY"]), "NXT", "NXT", "G", "PP")
    assert wrapped.robot == 1  # past the end of the row and the full first pallet


def test_pp_costs_more_than_driving_on_and_putting_on_a_stack() -> None:
    world = GreenBox(["GR", ""])
    cost = {a.name: a.cost for a in world.actions}
    kinds = {a.name: a.kind for a in world.actions}
    assert cost["PP"] > cost["NXT"] + cost["PS"] and cost["U"] == 0
    assert kinds == {
        "NXT": "physical",
        "U": "focus",
        "G": "physical",
        "PP": "physical",
        "PS": "physical",
    }


@pytest.mark.parametrize(
    ("pallets", "moves", "illegal"),
    [
        (["GR", ""], (), "NXT"),  # no other stack
        (["GR", ""], ("U", "U", "U"), "U"),  # already above the stack
        (["GR", ""], ("G",), "U"),  # holding a box
        (["GR", ""], ("G",), "G"),  # one box at a time
        (["GR", ""], (), "PS"),  # holding nothing
        (["GR", ""], (), "PP"),
        (["R", "G"], ("G",), "PS"),  # the faced pallet is empty now
        (["GR", ""], (), "PALLET"),
        (["GR", ""], (), "LOOK"),
    ],
)
def test_an_illegal_action_returns_the_configuration_unchanged(pallets, moves, illegal) -> None:
    world = GreenBox(pallets)
    config = walk_to(world, *moves)
    assert world.step(config, illegal) is config


def test_an_unknown_action_is_an_error_naming_the_valid_ones() -> None:
    world = GreenBox(["GR", ""])
    with pytest.raises(UnknownActionError, match="valid actions: NXT, U, G, PP, PS"):
        world.step(world.start(), "PRV")


def test_the_goal_is_holding_the_green_box_and_its_descriptor_ignores_the_focus() -> None:
    world = GreenBox(["G", "R", "B"])
    held = walk_to(world, "G")
    assert world.is_goal(held) and not world.is_goal(world.start())
    assert world.descriptor(held) == 9
    assert world.descriptor(world.step(held, "NXT")) == 9  # focus on the pallet


def test_a_get_that_empties_a_pallet_is_undone_by_putting_on_that_same_pallet() -> None:
    world = GreenBox(["R", "G"])
    before = walk_to(world, "U")
    after = world.step(before, "G")
    assert world.undo(before, "G", after) == ("PP",)
    assert world.step(after, "PP") == before


def test_a_drive_is_undone_by_driving_back_and_looking_up_again() -> None:
    world = GreenBox(["RB", "", "G"])
    before = walk_to(world, "U", "U")
    after = world.step(before, "NXT")
    assert world.undo(before, "NXT", after) == ("LEFT", "LEFT", "U", "U")


@settings(max_examples=40, deadline=None)
@given(seed=SEEDS)
def test_undo_restores_every_transition_of_a_random_walk_reversals_included(seed) -> None:
    rng = np.random.default_rng(seed)
    world = GreenBox.random(rng, int(rng.integers(2, 8)), colours=int(rng.integers(2, 9)))
    names = [a.name for a in (*world.actions, *world.reversal_actions)]
    config = world.start()
    for _ in range(60):
        action = names[int(rng.integers(len(names)))]
        after = world.step(config, action)
        restored = after
        for undo in world.undo(config, action, after):
            restored = world.step(restored, undo)
        assert restored == config, (config, action, world.undo(config, action, after))
        config = after


@settings(max_examples=30, deadline=None)
@given(seed=SEEDS)
def test_recolouring_maps_every_transition_and_descriptor_onto_the_other_instance(seed) -> None:
    rng = np.random.default_rng(seed)
    world = GreenBox.random(rng, int(rng.integers(2, 9)))
    assert_relabelling_maps_a_walk(world, rng, steps=60)


def test_json_round_trips_and_bad_documents_name_the_problem() -> None:
    world = GreenBox(["BR", "G", ""], colours=4)
    again = GreenBox.from_json(world.to_json())
    assert (again.pallets, again.colours) == (("BR", "G", ""), 4)
    assert GreenBox.from_json({"pallets": ["GY", ""]}).colours == 4  # Y is the 4th colour
    bad = [
        ({"boxes": []}, "missing the key 'pallets'"),
        ({"pallets": ["GR", 1]}, "list of strings"),
        ({"pallets": ["GR", "", ""]}, "as many boxes as there are pallets"),
        ({"pallets": ["RR", ""]}, "exactly one green box"),
        ({"pallets": ["GX", ""]}, "unknown colour code 'X'"),
        ({"pallets": ["GY", ""], "colours": 3}, "colours=3 allows only G, R, B"),
        ({"pallets": ["GR", ""], "colours": 9}, "colours=9 is out of range"),
        ({"pallets": ["GR", ""], "colours": "3"}, "'colours' must be int"),
    ]
    for document, message in bad:
        with pytest.raises(InvalidInstanceError, match=message):
            GreenBox.from_json(document)


@pytest.mark.parametrize(("size", "colours"), [(1, 5), (41, 5), (5, 1), (5, 9)])
def test_random_instances_reject_sizes_and_colours_out_of_range(size, colours) -> None:
    with pytest.raises(SizeOutOfRangeError, match="is out of range"):
        GreenBox.random(np.random.default_rng(0), size, colours=colours)


def test_random_instances_have_one_green_box_and_the_requested_colours() -> None:
    rng = np.random.default_rng(4)
    seen = set()
    for _ in range(300):
        world = GreenBox.random(rng, 8)
        boxes = "".join(world.pallets)
        assert len(world.pallets) == len(boxes) == 8 and boxes.count("G") == 1
        seen.update(boxes)
    assert seen == set(COLOURS[:5])


def test_the_published_policy_solves_its_training_examples() -> None:
    assert [run(e).physical_actions for e in GreenBox.training_examples()] == [4, 5, 9, 11]


def test_the_published_policy_solves_all_10080_five_box_three_colour_starts() -> None:
    for world in GreenBox.all_starts(5, 3):
        result = run(world)
        assert result.solved, (world.pallets, result.reason)


def test_the_published_policy_solves_300_random_worlds_of_6_to_15_boxes() -> None:
    rng = np.random.default_rng(5417)
    for _ in range(300):
        world = GreenBox.random(rng, int(rng.integers(6, 16)), colours=5)
        result = run(world)
        assert result.solved, (world.pallets, result.reason)


@pytest.mark.parametrize("size", [2, 3, 4])
def test_the_published_policy_is_cost_optimal_on_every_start_of_up_to_four_boxes(size) -> None:
    for world in GreenBox.all_starts(size, 2):
        assert run(world).cost == cheapest_solution(world), world.pallets


def test_the_published_policy_is_not_cost_optimal_on_every_five_box_start() -> None:
    # PS onto the next stack, then driving round three stacks back, costs 7; carrying
    # the box to the empty first pallet (PP) right before the green stack costs 6.
    world = GreenBox(["", "GR", "R", "R", "R"])
    assert (run(world).cost, cheapest_solution(world)) == (7.0, 6.0)


def test_an_event_moves_a_top_box_between_pallets_the_robot_does_not_face() -> None:
    world = GreenBox(["GR", "B", "Y", ""])
    config = GreenBoxConfig(("GR", "B", "Y", ""), robot=1, holding=None, focus=2)
    for seed in range(30):
        changed = world.event(config, np.random.default_rng(seed))
        assert changed is not None
        assert (changed.robot, changed.holding, changed.focus) == (1, None, 2)
        assert changed.pallets[1] == "B" and sorted("".join(changed.pallets)) == sorted("GRBY")
        assert sum(a != b for a, b in zip(changed.pallets, config.pallets, strict=True)) == 2


def test_no_event_can_happen_when_every_box_is_on_the_faced_pallet() -> None:
    world = GreenBox(["GR", ""])
    assert world.event(world.start(), np.random.default_rng(0)) is None
    assert world.refocused(GreenBoxConfig(("GR", ""), 0, None, 2)).focus == 0
