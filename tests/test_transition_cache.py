"""The memoised transitions replay the world model exactly."""

from __future__ import annotations

import numpy as np

from worlds import transition_cache
from worlds.keyed_rooms import KeyedRooms
from worlds.transition_cache import TransitionCache


def walk(cache: TransitionCache, steps: int) -> list[tuple]:
    world = cache.instance
    config, state, trace = world.start(), cache.start(), []
    for index in np.random.default_rng(0).integers(0, len(cache.action_names), steps).tolist():
        state, observation, reward, terminated, info = cache.step(state, index)
        config = world.step(config, cache.action_names[index])
        assert cache.config(state) == config
        assert observation == world.descriptor(config) - 1
        assert info["descriptor"] == f"D{world.descriptor(config)}"
        assert terminated == world.is_goal(config)
        assert reward == -world.action(cache.action_names[index]).cost + 10.0 * terminated
        trace.append((observation, reward, terminated))
    return trace


def test_every_step_equals_the_world_models_step() -> None:
    cache = TransitionCache(KeyedRooms.training_examples()[0], 10.0)
    assert walk(cache, 3000) == walk(cache, 3000)  # the second walk replays the cache


def test_a_full_cache_starts_afresh_and_stays_exact(monkeypatch) -> None:
    monkeypatch.setattr(transition_cache, "MAX_ENTRIES", 7)
    cache = TransitionCache(KeyedRooms.training_examples()[0], 10.0)
    walk(cache, 2000)
    assert len(cache._configs) <= 7


def test_the_propositional_state_is_computed_when_read_and_read_only() -> None:
    instance = KeyedRooms.training_examples()[0]
    cache = TransitionCache(instance, 10.0)
    _, info = cache.view(cache.start())
    assert dict(info["propositional"]) == dict(instance.propositional(instance.start()))
    assert not hasattr(info["propositional"], "__setitem__")
