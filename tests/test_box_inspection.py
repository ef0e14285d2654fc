"""The manufacturing world: inspect box contents (seed section 5.8)."""

from __future__ import annotations

import itertools
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.executor import execute
from learner.reference import reference_policy
from tests.world_checks import assert_undo_restores, run_reference, task_reachable
from worlds.box_inspection import Inspect
from worlds.env import SymbolicEnv
from worlds.errors import InvalidInstanceError, SizeOutOfRangeError, UnknownActionError
from worlds.registry import get_world
from worlds.search import reachable


def every_assignment(boxes: int) -> list[Inspect]:
    return [Inspect(list(c)) for c in itertools.product(("ok", "nok"), repeat=boxes)]


# ------------------------------------------------------------------- counts
@pytest.mark.parametrize("boxes", range(1, 6))
def test_count_matches_breadth_first_search_from_every_content_assignment(boxes: int) -> None:
    worlds = every_assignment(boxes)
    explored: set = set()
    for world in worlds:
        explored |= task_reachable(world)
    goals = sum(world.is_goal(config) for world in worlds for config in task_reachable(world))
    assert Inspect.count(size=boxes) == {
        "initial": len(worlds),
        "configurations": len(explored),
        "complete": goals,
    }


def test_the_registry_knows_inspect() -> None:
    assert get_world("inspect") is Inspect


# -------------------------------------------------------------- transitions
def test_the_start_has_the_first_box_closed_at_the_inspection_position() -> None:
    start = Inspect(["ok", "nok", "ok"]).start()
    assert (start.inspection, start.lid_open, start.queue) == ("1", False, ("2", "3"))
    assert start.ok_belt == start.nok_belt == (None,)
    assert start.ok_boxes == {"1", "3"}


def test_one_box_is_opened_closed_moved_and_sent_on() -> None:
    world = Inspect(["nok", "ok"])
    opened = world.step(world.start(), "O")
    assert opened.lid_open
    closed = world.step(opened, "C")
    assert closed == world.start()
    moved = world.step(closed, "MOV_NOK")
    assert (moved.inspection, moved.nok_belt) == (None, ("1",))
    sent = world.step(moved, "NEXT")
    assert (sent.inspection, sent.queue, sent.nok_belt) == ("2", (), (None, "1"))


@pytest.mark.parametrize(
    ("opened", "action"),
    [(False, "C"), (True, "O"), (True, "MOV_OK"), (True, "MOV_NOK"), (False, "NEXT")],
)
def test_an_illegal_action_leaves_the_configuration_unchanged(opened: bool, action: str) -> None:
    world = Inspect(["ok", "ok"])
    config = replace(world.start(), lid_open=opened)
    assert world.step(config, action) is config


def test_nothing_can_be_done_with_an_empty_inspection_position() -> None:
    world = Inspect(["ok"])
    done = world.step(world.step(world.start(), "MOV_OK"), "NEXT")
    for action in ("O", "C", "MOV_OK", "MOV_NOK", "NEXT"):
        assert world.step(done, action) is done


def test_unknown_actions_raise() -> None:
    with pytest.raises(UnknownActionError):
        Inspect(["ok"]).step(Inspect(["ok"]).start(), "OPEN")


def test_the_goal_needs_every_box_on_its_belt_and_the_belts_moved_on() -> None:
    world = Inspect(["ok", "nok"])
    config = world.start()
    for action in ("MOV_OK", "NEXT", "MOV_NOK"):
        config = world.step(config, action)
    assert not world.is_goal(config)
    assert world.is_goal(world.step(config, "NEXT"))


def test_a_box_on_the_wrong_belt_can_never_complete_the_task() -> None:
    world = Inspect(["ok", "nok"])
    wrong = world.step(world.start(), "MOV_NOK")
    later = reachable(world, [wrong], [a.name for a in world.actions])
    assert not any(world.is_goal(config) for config in later)


@pytest.mark.parametrize("contents", [["ok", "nok", "nok"], ["nok", "ok"]])
def test_undo_restores_every_reachable_configuration(contents: list[str]) -> None:
    world = Inspect(contents)
    assert_undo_restores(world, task_reachable(world))


def test_next_is_undone_by_rewinding_the_belt_that_moved() -> None:
    world = Inspect(["ok", "nok"])
    moved = world.step(world.start(), "MOV_OK")
    sent = world.step(moved, "NEXT")
    assert world.undo(moved, "NEXT", sent) == ("REWIND_OK",)
    assert world.undo(world.start(), "MOV_OK", moved) == ("RETURN_OK",)


# --------------------------------------------------------------- perception
def test_the_descriptors_are_numbered_as_table_5_34() -> None:
    table = Inspect(["ok"]).descriptor_table
    assert table.features == ("InEmpty", "OutBox", "BoxOpen", "ContentOk")
    assert table.rows == (
        (False, False, False, "unknown"),
        (False, False, True, "nok"),
        (False, False, True, "ok"),
        (True, True, False, "unknown"),
        (True, False, False, "unknown"),
    )


def test_the_descriptor_never_sees_the_contents_of_a_closed_box() -> None:
    rng = np.random.default_rng(5)
    for _ in range(20):
        world = Inspect.random(rng, int(rng.integers(1, 5)))
        for config in task_reachable(world):
            flipped = replace(config, ok_boxes=frozenset(world.names) - config.ok_boxes)
            if config.inspection is not None and config.lid_open:
                assert world.features(config) != world.features(flipped)
            else:
                assert world.features(config) == world.features(flipped)
                assert world.descriptor(config) == world.descriptor(flipped)
            assert config != flipped  # the full configuration does hold the contents


def test_an_open_box_shows_its_contents() -> None:
    world = Inspect(["nok"])
    assert world.features(world.start()) == (False, False, False, "unknown")
    assert world.features(world.step(world.start(), "O")) == (False, False, True, "nok")


def test_the_propositional_features_give_every_box_location_lid_and_contents() -> None:
    world = Inspect(["ok", "nok", "ok"])
    config = world.step(world.step(world.step(world.start(), "MOV_OK"), "NEXT"), "O")
    assert world.propositional(config) == (
        ("Box1Loc", ("okbelt", 1)),
        ("Box1Lid", "closed"),
        ("Box1Content", "ok"),
        ("Box2Loc", ("inbelt", 0)),
        ("Box2Lid", "open"),
        ("Box2Content", "nok"),
        ("Box3Loc", ("inbelt", 1)),
        ("Box3Lid", "closed"),
        ("Box3Content", "ok"),
    )


# ------------------------------------------------------------- the policy
def test_the_published_policy_follows_the_seed_narrative_for_an_ok_box() -> None:
    world = Inspect(["ok"])
    result = execute(reference_policy(world), SymbolicEnv(), world, trace=True)
    steps = [(cycle.descriptor, cycle.actions) for cycle in result.trace]
    assert steps == [
        (1, ("O",)),
        (3, ("x2", "C")),
        (1, ("MOV_OK",)),
        (4, ("q", "NEXT")),
        (5, ("Q",)),
    ]
    assert result.solved


def test_the_published_policy_solves_the_training_examples_with_both_sub_policies() -> None:
    used = set()
    for world in Inspect.training_examples():
        result = execute(reference_policy(world), SymbolicEnv(), world, trace=True)
        assert result.solved
        used |= {cycle.subpolicy for cycle in result.trace}
    assert used == {0, 1, 2}


def test_the_published_policy_solves_300_random_belts_of_1_to_50_boxes() -> None:
    rng = np.random.default_rng(58)
    for size in rng.integers(1, 51, size=300):
        world = Inspect.random(rng, int(size))
        result = run_reference(world)
        assert result.solved, (world.to_json(), result.reason)
        assert result.physical_actions == 4 * len(world.names)


# --------------------------------------------------------------- the domain
def test_the_training_examples_are_two_single_boxes_and_a_pair() -> None:
    contents = [w.contents for w in Inspect.training_examples()]
    assert contents == [("ok",), ("nok",), ("ok", "nok")]


def test_random_fills_the_incoming_belt_and_rejects_other_sizes() -> None:
    rng = np.random.default_rng(2)
    world = Inspect.random(rng, 50)
    assert len(world.names) == 50 and set(world.contents) == {"ok", "nok"}
    for size in (0, 101):
        with pytest.raises(SizeOutOfRangeError):
            Inspect.random(rng, size)


def test_json_round_trips() -> None:
    world = Inspect(["ok", "nok"], ["a", "b"])
    assert Inspect.from_json(world.to_json()).to_json() == world.to_json()
    assert Inspect.from_json({"contents": ["nok"]}).names == ("1",)


@pytest.mark.parametrize(
    ("document", "message"),
    [
        ({}, "missing the key 'contents'"),
        ({"contents": "ok"}, "'contents' must be list"),
        ({"contents": []}, "non-empty list of 'ok'/'nok'"),
        ({"contents": ["ok", "bad"]}, "'ok'/'nok'"),
        ({"contents": ["ok"], "names": ["a", "b"]}, "names must name the 1 boxes"),
        ({"contents": ["ok", "ok"], "names": ["a", "a"]}, "must not repeat"),
    ],
)
def test_malformed_json_names_the_bad_value(document: dict, message: str) -> None:
    with pytest.raises(InvalidInstanceError, match=message):
        Inspect.from_json(document)


def test_relabelled_boxes_keep_every_descriptor() -> None:
    world = Inspect(["ok", "nok", "ok"])
    other, mapping = world.relabelled(np.random.default_rng(4))
    assert set(other.names).isdisjoint(world.names)
    assert mapping(world.start()) == other.start()
    for config in task_reachable(world):
        assert world.descriptor(config) == other.descriptor(mapping(config))
        assert world.is_goal(config) == other.is_goal(mapping(config))


@settings(max_examples=60, deadline=None)
@given(
    contents=st.lists(st.sampled_from(["ok", "nok"]), min_size=1, max_size=6),
    actions=st.lists(st.sampled_from(["O", "C", "MOV_OK", "MOV_NOK", "NEXT"]), max_size=40),
)
def test_random_action_sequences_never_reveal_a_closed_box(
    contents: list[str], actions: list[str]
) -> None:
    world = Inspect(contents)
    config = world.start()
    for action in actions:
        config = world.step(config, action)
        flipped = replace(config, ok_boxes=frozenset(world.names) - config.ok_boxes)
        box_open = config.inspection is not None and config.lid_open
        assert (world.descriptor(config) == world.descriptor(flipped)) != box_open
