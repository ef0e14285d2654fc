"""Memoised transitions of one instance, for the fast symbolic Gymnasium step.

A world's ``step``, ``is_goal``, ``descriptor`` and ``propositional`` are pure
functions of the configuration, so :class:`TransitionCache` computes each
``(configuration, action index)`` once and replays it afterwards: a step that was
taken before costs one dictionary look-up. ``info["propositional"]`` is a read-only
mapping computed on first use (:class:`Propositional`). The cache stops growing at
:data:`MAX_ENTRIES` transitions (later ones are computed every time), so memory stays
bounded on the large instances.
"""

from __future__ import annotations

from collections.abc import Hashable, Iterator, Mapping
from typing import Any

import numpy as np

from worlds.base import World

#: The most configurations one cache numbers before it starts afresh.
MAX_ENTRIES = 200_000

#: ``(next state id, observation, reward, terminated, info)``.
Transition = tuple[int, np.int64, float, bool, dict[str, Any]]


class Propositional(Mapping[str, Any]):
    """The propositional features of one configuration, computed when first read.

    Args:
        instance: The instance environment.
        config: The configuration.
    """

    def __init__(self, instance: World[Any], config: Hashable) -> None:
        self._instance = instance
        self._config = config
        self._pairs: dict[str, Any] | None = None

    def _values(self) -> dict[str, Any]:
        if self._pairs is None:
            self._pairs = dict(self._instance.propositional(self._config))
        return self._pairs

    def __getitem__(self, name: str) -> Any:
        return self._values()[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._values())

    def __len__(self) -> int:
        return len(self._values())

    def __repr__(self) -> str:
        return repr(self._values())


class TransitionCache:
    """The Gymnasium view of one instance, memoised, over integer state ids.

    Configurations are numbered as they are met (:meth:`start`, :meth:`step`), and
    each id has a row of one slot per action, so a step taken before is two list
    indexings, with no hashing of configurations. Past :data:`MAX_ENTRIES`
    configurations the numbering starts afresh (ids held from before are void).

    Args:
        instance: The instance environment.
        completion_reward: Reward added when an action completes the task.

    Attributes:
        instance: The instance.
        action_names: Its task actions, in the seed's order (action index order).
    """

    def __init__(self, instance: World[Any], completion_reward: float) -> None:
        self.instance = instance
        self.action_names = [a.name for a in instance.actions]
        self._costs = [a.cost for a in instance.actions]
        self._completion = completion_reward
        self._observations = [np.int64(i) for i in range(len(instance.descriptor_table))]
        self._clear()

    def _clear(self) -> None:
        self._generation = getattr(self, "_generation", -1) + 1
        self._ids: dict[Hashable, int] = {}
        self._configs: list[Hashable] = []
        self._views: list[tuple[np.int64, dict[str, Any]]] = []
        self._rows: list[list[Transition | None]] = []

    def _intern(self, config: Hashable) -> int:
        """Return the id of ``config``, numbering it (and its view) if new."""
        known = self._ids.get(config)
        if known is not None:
            return known
        if len(self._configs) >= MAX_ENTRIES:
            self._clear()
        descriptor = self.instance.descriptor(config)
        info = {
            "propositional": Propositional(self.instance, config),
            "descriptor": f"D{descriptor}",
        }
        self._ids[config] = len(self._configs)
        self._configs.append(config)
        self._views.append((self._observations[descriptor - 1], info))
        self._rows.append([None] * len(self.action_names))
        return len(self._configs) - 1

    def start(self) -> int:
        """Return the id of the instance's start configuration."""
        return self._intern(self.instance.start())

    def config(self, state: int) -> Hashable:
        """Return the configuration of id ``state``."""
        return self._configs[state]

    def view(self, state: int) -> tuple[np.int64, dict[str, Any]]:
        """Return the observation (descriptor index) and ``info`` of id ``state``.

        ``info["propositional"]`` is a read-only mapping shared by every step that
        reaches the configuration; the ``info`` dictionary itself is the caller's to
        copy.
        """
        return self._views[state]

    def step(self, state: int, index: int) -> Transition:
        """Return ``(next id, observation, reward, terminated, info)`` of action
        ``index`` from id ``state``."""
        row = self._rows[state]
        cached = row[index]
        if cached is not None:
            return cached
        after = self.instance.step(self._configs[state], self.action_names[index])
        complete = self.instance.is_goal(after)
        reward = -self._costs[index] + (self._completion if complete else 0.0)
        generation = self._generation
        following = self._intern(after)
        observation, info = self._views[following]
        transition = (following, observation, reward, complete, info)
        if self._generation == generation:  # else the ids were renumbered: keep nothing
            row[index] = transition
        return transition
