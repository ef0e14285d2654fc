"""Checks shared by the board-world tests (binary_add, hanoi, inspect)."""

from __future__ import annotations

from collections.abc import Hashable, Iterable
from typing import Any

import numpy as np

from learner.executor import Execution, execute
from learner.reference import reference_policy
from worlds.base import World
from worlds.env import SymbolicEnv
from worlds.search import reachable


def task_reachable(world: World[Any]) -> set:
    """Every configuration reachable from the start with the task's own actions."""
    return reachable(world, [world.start()], [a.name for a in world.actions])


def assert_undo_restores(world: World[Any], configs: Iterable[Hashable]) -> None:
    """Assert that undoing every task and reversal action restores each configuration."""
    names = [a.name for a in (*world.actions, *world.reversal_actions)]
    for before in configs:
        for action in names:
            after = world.step(before, action)
            restored = after
            for reverse in world.undo(before, action, after):
                restored = world.step(restored, reverse)
            assert restored == before, (before, action, after, world.undo(before, action, after))


def run_reference(world: World[Any]) -> Execution:
    """Run the seed's published policy for ``world`` on the symbolic backend."""
    return execute(reference_policy(world), SymbolicEnv(), world)


def assert_relabelling_maps_a_walk(world: World[Any], rng: np.random.Generator, steps: int) -> None:
    """Check that ``world.relabelled`` maps every transition and descriptor of a random walk."""
    other, mapping = world.relabelled(rng)
    assert other.start() == mapping(world.start())
    config = world.start()
    for _ in range(steps):
        action = world.actions[int(rng.integers(len(world.actions)))].name
        after = world.step(config, action)
        assert other.step(mapping(config), action) == mapping(after)
        assert other.descriptor(mapping(after)) == world.descriptor(after)
        config = after
