"""Two-rooms on the MuJoCo backend: policies on 50 physics starts, per-action wall time.

Usage: ``MUJOCO_GL=egl python -m benchmarks.two_rooms_physics [--policy P] [--seed S]
[--learn]``. Draws 5 random instances of different sizes (3 to 7 tiles a side, any
orientation, doorway and charger) and 10 random starts in each, runs the policy
(``reference``: Table 1.1, or a ``policy.json``) on the physics backend with the
cross-check on, and prints how many starts reach the charger, the wall time per physical
action including perception (median, 90th percentile) next to the same runs on the
symbolic backend. ``--learn`` also times ``learn(two_rooms, memory)`` on both backends
(needs :mod:`learner.learn`) and checks that policy and counts agree.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from benchmarks.physics_runs import TimedEnv
from deictic.inputs import load_policy
from learner.executor import execute
from worlds.env import SymbolicEnv
from worlds.grid import HEADINGS
from worlds.two_rooms import TwoRooms

SIZES = (3, 4, 5, 6, 7)
"""Largest room side of each of the five instances."""
STARTS = 10
"""Random starts per instance."""


def starts(rng: np.random.Generator) -> list[TwoRooms]:
    """Return the 50 starts: 10 in each of 5 random instances of different sizes."""
    chosen = []
    for size in SIZES:
        rooms = TwoRooms.random(rng, size)
        tiles = [tile for tile in rooms.tiles if tile != rooms.charger]
        for _ in range(STARTS):
            tile = tiles[int(rng.integers(len(tiles)))]
            chosen.append(rooms.with_start(tile, HEADINGS[int(rng.integers(8))]))
    return chosen


def main() -> None:
    """Run and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", default="reference")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--learn", action="store_true")
    args = parser.parse_args()
    instances = starts(np.random.default_rng(args.seed))
    policy = load_policy(args.policy, instances[0])
    physical = TimedEnv("two_rooms")
    began = time.perf_counter()
    runs = [execute(policy, physical, instance) for instance in instances]
    physics_wall = time.perf_counter() - began
    began = time.perf_counter()
    symbolic = [execute(policy, SymbolicEnv(), instance) for instance in instances]
    symbolic_wall = time.perf_counter() - began
    same = all(
        (a.solved, a.physical_actions) == (b.solved, b.physical_actions)
        for a, b in zip(runs, symbolic, strict=True)
    )
    seconds = sorted(physical.seconds)
    print(
        f"policy {args.policy}: {sum(r.solved for r in runs)}/{len(runs)} physics starts "
        f"reach the charger ({sum(r.solved for r in symbolic)} symbolic; same runs: {same})"
    )
    print(
        f"physical actions: {len(seconds)}, wall per action median "
        f"{statistics.median(seconds):.3f} s, p90 {seconds[int(0.9 * len(seconds))]:.3f} s, "
        f"max {seconds[-1]:.3f} s; simulated {physical.counters.sim_seconds:.0f} s"
    )
    print(
        f"wall: physics {physics_wall:.1f} s, symbolic {symbolic_wall:.3f} s, "
        f"ratio {physics_wall / symbolic_wall:,.0f}"
    )
    unsolved = [r.reason for r in runs if not r.solved]
    if unsolved:
        print("unsolved:", sorted(set(unsolved)))
    physical.close()
    if args.learn:
        learn_both()


def learn_both() -> None:
    """Learn two_rooms with the memory learner on both backends; print times and checks."""
    from learner.learn import learn
    from learner.options import LearnOptions
    from scenes.registry import make_env

    options = LearnOptions(algo="memory")
    began = time.perf_counter()
    symbolic = learn(TwoRooms, None, options)
    symbolic_wall = time.perf_counter() - began
    env = make_env("two_rooms")
    began = time.perf_counter()
    physics = learn(TwoRooms, None, options, env=env)
    physics_wall = time.perf_counter() - began
    env.close()
    same = symbolic.policy.to_json() == physics.policy.to_json()
    print(
        f"learn memory: physics {physics_wall:.1f} s ({physics.physical_actions} actions, "
        f"{physics.episodes} episodes), symbolic {symbolic_wall:.3f} s "
        f"({symbolic.physical_actions} actions, {symbolic.episodes} episodes); "
        f"same policy: {same}"
    )


if __name__ == "__main__":
    main()
