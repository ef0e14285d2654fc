"""Least-cost solutions under the actions' own costs (Dijkstra's algorithm).

:func:`worlds.search.shortest_solution` counts actions; this module weighs them by
:attr:`worlds.base.Action.cost`, for worlds whose physical actions cost differently
(the green-box world's ``PP``). Practical only for small instances.
"""

from __future__ import annotations

import heapq
from collections.abc import Hashable
from itertools import count
from typing import Any

from worlds.base import World


def cheapest_solution(world: World[Any]) -> float | None:
    """Return the least total action cost from the start to a goal configuration.

    Args:
        world: The instance; only its task actions are used.

    Returns:
        The optimal cost, or ``None`` if no goal is reachable.
    """
    start = world.start()
    best: dict[Hashable, float] = {start: 0.0}
    order = count()  # breaks ties without comparing configurations
    frontier: list[tuple[float, int, Hashable]] = [(0.0, next(order), start)]
    while frontier:
        cost, _, config = heapq.heappop(frontier)
        if cost > best[config]:
            continue
        if world.is_goal(config):
            return cost
        for action in world.actions:
            after = world.step(config, action.name)
            total = cost + action.cost
            if total < best.get(after, float("inf")):
                best[after] = total
                heapq.heappush(frontier, (total, next(order), after))
    return None
