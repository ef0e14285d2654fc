"""Properties every registered world must have (the domain contract of worlds/base.py)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from learner.executor import execute
from learner.held_out_sets import BUILDERS
from learner.policy import switch_target
from learner.reference import reference_path, reference_policy
from worlds.base import World
from worlds.env import SymbolicEnv
from worlds.errors import UnknownWorldError
from worlds.registry import all_worlds, get_world, world_names

WORLDS = all_worlds()
WALK = 60  # actions per random walk
SEEDS = st.integers(min_value=0, max_value=2**32 - 1)


def small_size(cls: type[World[Any]]) -> int:
    low, high = cls.size_limits
    return min(low + 2, high)


def walk(world: World[Any], rng: np.random.Generator, length: int = WALK):
    """Yield ``(before, action, after)`` along a random walk over the task actions."""
    names = [a.name for a in world.actions]
    config = world.start()
    for _ in range(length):
        action = names[int(rng.integers(len(names)))]
        after = world.step(config, action)
        yield config, action, after
        config = after


def test_every_world_is_registered_once_under_its_own_name() -> None:
    names = world_names()
    assert len(names) == len(set(names)) == len(WORLDS)
    assert all(get_world(cls.name) is cls for cls in WORLDS)


def test_an_unknown_world_names_the_registered_ones() -> None:
    with pytest.raises(UnknownWorldError, match=r"valid worlds: .*name_tags"):
        get_world("no_such_world")


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
def test_every_world_has_training_examples_a_test_set_and_a_published_policy(cls) -> None:
    assert cls.name in BUILDERS
    for variant in cls.variants:
        examples = cls.training_examples(variant)
        assert examples and all(isinstance(e, cls) for e in examples)
        assert reference_path(cls, variant).exists()


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
def test_published_policies_solve_their_own_training_examples(cls) -> None:
    for variant in cls.variants:
        for example in cls.training_examples(variant):
            run = execute(reference_policy(example), SymbolicEnv(), example)
            assert run.solved, (example.to_json(), run.reason)


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
def test_the_training_examples_meet_every_entry_of_the_published_policy(cls) -> None:
    # Otherwise the published policy could not have been learned from them.
    for variant in cls.variants:
        met: set[tuple[int, int]] = set()
        for example in cls.training_examples(variant):
            policy = reference_policy(example)
            for cycle in execute(policy, SymbolicEnv(), example, trace=True).trace:
                met.add((cycle.subpolicy, cycle.descriptor))
                switch = switch_target(cycle.actions[0])
                if switch is not None or cycle.actions[0] == "q":
                    met.add((switch or 0, cycle.descriptor))
        assert met == set(policy.entries)


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
@settings(max_examples=20, deadline=None)
@given(seed=SEEDS)
def test_steps_are_deterministic_and_illegal_actions_change_nothing(cls, seed) -> None:
    world = cls.random(np.random.default_rng(seed), small_size(cls))
    for before, action, after in walk(world, np.random.default_rng(seed + 1)):
        again = world.step(before, action)
        assert again == after and hash(again) == hash(after)
        if after == before:
            assert world.undo(before, action, after) == ()


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
@settings(max_examples=20, deadline=None)
@given(seed=SEEDS)
def test_the_undo_actions_restore_the_configuration(cls, seed) -> None:
    world = cls.random(np.random.default_rng(seed), small_size(cls))
    for before, action, after in walk(world, np.random.default_rng(seed + 1)):
        if after == before:
            continue
        restored = after
        for undo in world.undo(before, action, after):
            restored = world.step(restored, undo)
        assert restored == before, (action, world.undo(before, action, after))


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
@settings(max_examples=20, deadline=None)
@given(seed=SEEDS)
def test_descriptors_do_not_depend_on_names(cls, seed) -> None:
    world = cls.random(np.random.default_rng(seed), small_size(cls))
    other, mapping = world.relabelled(np.random.default_rng(seed + 2))
    for before, _, _ in walk(world, np.random.default_rng(seed + 1)):
        assert other.descriptor(mapping(before)) == world.descriptor(before)
        assert other.is_goal(mapping(before)) == world.is_goal(before)


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
def test_descriptor_tables_do_not_depend_on_instance_size(cls) -> None:
    rng = np.random.default_rng(0)
    low, high = cls.size_limits
    for variant in cls.variants:
        tables = {
            cls.random(rng, size, variant).descriptor_table.rows
            for size in sorted({low, min(low + 3, high), high})
        }
        assert len(tables) == 1


@pytest.mark.parametrize("cls", WORLDS, ids=lambda c: c.name)
@settings(max_examples=20, deadline=None)
@given(seed=SEEDS)
def test_generated_instances_are_legal_and_round_trip_through_json(cls, seed) -> None:
    rng = np.random.default_rng(seed)
    low, high = cls.size_limits
    size = int(rng.integers(low, min(high, low + 6) + 1))
    world = cls.random(rng, size)
    again = cls.from_json(world.to_json(), world.variant)
    assert again.to_json() == world.to_json()
    assert again.start() == world.start()
    assert 1 <= world.descriptor(world.start()) <= len(world.descriptor_table)
    assert dict(world.propositional(world.start()))
