"""The stated grammar of candidate features over percepts (learner.feature_grammar)."""

from __future__ import annotations

import pytest

from learner.errors import PolicyFormatError
from learner.executor import execute
from learner.feature_grammar import candidates, named, percepts_of
from learner.reference import reference_policy
from worlds.blocks import Blocks, BlocksConfig
from worlds.blocks_layouts import canonical
from worlds.env import SymbolicEnv
from worlds.keyed_rooms import KeyedRooms
from worlds.name_tags import NameTags
from worlds.two_rooms import TwoRooms


def test_blocks_candidates_compare_entities_with_the_goal_names_and_each_other() -> None:
    world = Blocks([["C", "A"], ["B"]])
    names = [c.name for c in candidates(world)]
    for name in ("focus == 'A'", "on_focus is None", "sticker == 'B'", "focus == sticker"):
        assert name in names
    assert "cmp(focus_height, stacks)" in names and "even(stacks)" in names
    depths = [c.depth for c in candidates(world)]
    assert depths.index(6) > depths.index(3)  # relations come after the simpler rules


def test_candidate_values_are_small_and_computed_from_percepts_only() -> None:
    world = Blocks([["C", "A"], ["B"]])
    config = BlocksConfig(canonical(world.stacks), focus="C", sticker="B")
    percepts = percepts_of(world, config)
    values = {c.name: c.value(percepts) for c in candidates(world)}
    assert values["on_focus == 'A'"] is True and values["focus == 'A'"] is False
    assert values["cmp(focus_height, 0)"] == "=" and values["sticker is None"] is False


def test_vector_percepts_give_the_cone_side_of_the_target() -> None:
    world = TwoRooms.default()
    cone = next(c for c in candidates(world) if c.name == "cone(doorway)")
    values = {cone.value(percepts_of(world, s.start())) for s in world.starts()}
    assert values == {"Front", "Left", "Right"}


def test_unknown_names_and_worlds_without_percepts_are_errors() -> None:
    world = Blocks([["A"], ["B"]])
    assert [c.name for c in named(world, ["focus == 'B'"])] == ["focus == 'B'"]
    with pytest.raises(PolicyFormatError, match="unknown grammar feature 'nope'"):
        named(world, ["nope"])
    with pytest.raises(PolicyFormatError, match="offers no percepts"):
        candidates(NameTags(["Bob", "Ann"]))


def test_keyed_rooms_candidates_give_the_seeds_features_on_every_step_of_a_run() -> None:
    world = KeyedRooms.training_examples()[0]
    grammar = {c.name: c for c in candidates(world)}
    names = ("half(key)", "door_colour in held", "key_colour == door_colour", "approach(exit)")
    run = execute(reference_policy(world), SymbolicEnv(), world, trace=True)
    assert run.solved
    for cycle in run.trace:
        outside, holding, key_dir, match, exit_dir = world.features(cycle.state)
        seen = percepts_of(world, cycle.state)
        half, held, same, approach = (grammar[name].value(seen) for name in names)
        assert grammar["outside"].value(seen) == outside and (approach == "None") == outside
        if not outside:
            assert (held, approach) == (holding, exit_dir)
            assert half == {"over": "Zero", None: "None"}.get(key_dir, key_dir)
            assert key_dir is None or same == match
