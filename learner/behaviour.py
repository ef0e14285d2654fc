"""Comparing what two policies make the robot do.

Two policies *behave the same* on an instance when they make the robot perform the
same physical (and focus) actions in the same order, whatever mental switches they
use: that is "the same action on every reachable descriptor, up to renaming of
sub-policies" as far as the robot's behaviour goes.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from learner.executor import execute
from learner.policy import QUIT, RETURN, Policy, switch_target
from worlds.base import World
from worlds.env import SymbolicEnv


def world_actions_taken(policy: Policy, instance: World[Any]) -> tuple[bool, tuple[str, ...]]:
    """Return whether ``policy`` solves ``instance`` and the world actions it takes."""
    run = execute(policy, SymbolicEnv(), instance, trace=True)
    taken = tuple(
        action
        for cycle in run.trace
        for action in cycle.actions
        if action not in (QUIT, RETURN, "?") and switch_target(action) is None
    )
    return run.solved, taken


def same_behaviour(first: Policy, second: Policy, instances: Iterable[World[Any]]) -> bool:
    """Whether both policies solve every instance with the same world actions."""
    for instance in instances:
        solved_a, taken_a = world_actions_taken(first, instance)
        solved_b, taken_b = world_actions_taken(second, instance)
        if not (solved_a and solved_b and taken_a == taken_b):
            return False
    return True
