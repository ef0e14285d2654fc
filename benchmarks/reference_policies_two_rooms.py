"""Table 1.1's policy on every start of many random two-rooms instances.

Usage: ``python -m benchmarks.reference_policies_two_rooms [instances] [side]``

Prints the number of starts solved, the mean and maximum physical actions, and how
often the policy's action count equals the optimum (a breadth-first search backward
from the charger, once per instance, gives every start's optimum).
"""

from __future__ import annotations

import sys
from collections import deque

import numpy as np

from learner.executor import execute
from learner.reference import reference_policy
from worlds.env import SymbolicEnv
from worlds.two_rooms import TwoRooms, TwoRoomsConfig


def distances_to_charger(rooms: TwoRooms) -> dict[TwoRoomsConfig, int]:
    """The least number of actions from every pose to the charging tile."""
    poses = [TwoRoomsConfig(tile, heading) for tile in rooms.tiles for heading in range(8)]
    predecessors: dict[TwoRoomsConfig, list[TwoRoomsConfig]] = {pose: [] for pose in poses}
    for pose in poses:
        for action in ("F", "L", "R"):
            predecessors[rooms.step(pose, action)].append(pose)
    distance = {pose: 0 for pose in poses if rooms.is_goal(pose)}
    frontier = deque(distance)
    while frontier:
        pose = frontier.popleft()
        for before in predecessors[pose]:
            if before not in distance:
                distance[before] = distance[pose] + 1
                frontier.append(before)
    return distance


def main(instances: int = 500, side: int = 10, seed: int = 2026) -> None:
    """Run the benchmark and print one summary line per instance set."""
    rng = np.random.default_rng(seed)
    sets = {"default (Figure 1.1)": [TwoRooms.default()]}
    sets[f"random, sides 2..{side}"] = [TwoRooms.random(rng, side) for _ in range(instances)]
    for label, worlds in sets.items():
        starts = solved = optimal = 0
        actions: list[int] = []
        for rooms in worlds:
            distance = distances_to_charger(rooms)
            for world in rooms.starts():
                run = execute(reference_policy(world), SymbolicEnv(), world)
                starts += 1
                solved += run.solved
                actions.append(run.physical_actions)
                optimal += run.physical_actions == distance[world.start()]
        print(
            f"{label}: {len(worlds)} instances, {starts} starts, solved {solved}, "
            f"actions mean {np.mean(actions):.2f} max {max(actions)}, "
            f"optimal {optimal}/{starts} = {optimal / starts:.4f}"
        )


if __name__ == "__main__":
    main(*(int(arg) for arg in sys.argv[1:]))
