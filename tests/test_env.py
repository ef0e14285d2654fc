"""SymbolicEnv: the Env protocol on the exact model."""

from __future__ import annotations

from dataclasses import replace

import pytest

from worlds.env import ForwardingEnv, SymbolicEnv
from worlds.name_tags import NameTags


def test_reset_counts_episodes_and_act_counts_attempts_and_cost() -> None:
    env = SymbolicEnv()
    env.reset(NameTags(["Bob", "Ann"]))
    env.reset(NameTags(["Bob", "Ann"]))
    first = env.act("L")  # illegal at the left end: attempted, billed, no change
    second = env.act("R")
    assert (first.changed, first.cost, second.changed) == (False, 1.0, True)
    counters = env.counters
    assert (counters.episodes, counters.physical_actions, counters.cost) == (2, 2, 2.0)


def test_the_state_and_descriptor_follow_the_world() -> None:
    world = NameTags(["Ann", "Bob"])
    env = SymbolicEnv()
    env.reset(world)
    assert (env.state(), env.descriptor()) == (world.start(), 1)
    assert env.act("R").complete and env.descriptor() == 5


def test_using_the_env_before_reset_is_an_error() -> None:
    with pytest.raises(RuntimeError, match="reset must be called"):
        SymbolicEnv().state()


def test_an_event_changes_the_configuration_and_counts_a_restart() -> None:
    world = NameTags(["Bob", "Cal", "Ann"])
    env = SymbolicEnv()
    env.reset(world)
    changed = replace(world.start(), table=("Ann", "Cal", "Bob"))
    env.change(changed)
    assert (env.state(), env.counters.restarts, env.counters.episodes) == (changed, 1, 1)


def test_a_forwarding_env_hands_every_call_to_the_env_it_wraps() -> None:
    world = NameTags(["Bob", "Ann"])
    inner = SymbolicEnv()
    wrapper = ForwardingEnv(inner)
    wrapper.reset(world)
    assert wrapper.act("R").changed and wrapper.world is world
    assert (wrapper.state(), wrapper.descriptor()) == (inner.state(), inner.descriptor())
    assert wrapper.counters is inner.counters and inner.counters.physical_actions == 1
