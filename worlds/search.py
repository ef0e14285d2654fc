"""Exhaustive search over a world's configurations: reachability and optima.

Used to check configuration counts against enumeration on small sizes, and to find
optimal solution lengths on small instances.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable, Iterable
from typing import Any

from worlds.base import World


def reachable(world: World[Any], starts: Iterable[Hashable], actions: Iterable[str]) -> set:
    """Return every configuration reachable from ``starts`` with ``actions``.

    Args:
        world: The instance whose ``step`` is used.
        starts: Start configurations.
        actions: Action names to expand with.

    Returns:
        The set of reachable configurations, the starts included.
    """
    names = tuple(actions)
    seen = set(starts)
    frontier = deque(seen)
    while frontier:
        config = frontier.popleft()
        for action in names:
            after = world.step(config, action)
            if after not in seen:
                seen.add(after)
                frontier.append(after)
    return seen


def shortest_solution(world: World[Any], physical_only: bool = True) -> int | None:
    """Return the least number of actions from the start to a goal configuration.

    Breadth-first search; practical only for small instances.

    Args:
        world: The instance.
        physical_only: Count only physical actions (focus actions are free moves
            explored with 0-1 BFS).

    Returns:
        The optimal action count, or ``None`` if no goal is reachable.
    """
    start = world.start()
    kinds = {a.name: a.kind for a in world.actions}
    distance = {start: 0}
    frontier: deque[Hashable] = deque([start])
    while frontier:
        config = frontier.popleft()
        here = distance[config]
        if world.is_goal(config):
            return here
        for action, kind in kinds.items():
            after = world.step(config, action)
            step = 1 if (kind == "physical" or not physical_only) else 0
            if after not in distance or distance[after] > here + step:
                distance[after] = here + step
                if step == 0:
                    frontier.appendleft(after)
                else:
                    frontier.append(after)
    return None
