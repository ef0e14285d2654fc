"""Every published policy on its world's full held-out test set and on the seed's claims.

Usage: ``python -m benchmarks.reference_policies [--seed S] [--reduced]``.

One loop over the registry's published policies
(:func:`deictic.commands.reproduce.published_policies`): each runs on every part of its
world's held-out test set (:func:`learner.held_out_sets.held_out`, the seed's full sizes
unless ``--reduced``) and on the extra parts of :data:`EXTRA_PARTS`, which check claims
the seed makes (every start of 5 and 6 blocks; green_box's cost against the least cost;
Hanoi's ``2**N - 1`` moves up to 20 boxes; keyed_rooms' optimality when the key colours
are all distinct). Prints one markdown row per part: instances solved, mean and max
physical and mental (focus and policy) actions, mean cost, how many runs took exactly
the optimum number of physical actions (``World.optimum`` where the world has one; on
parts marked ``searched``, else by breadth-first search), how many cost exactly the least
cost (``searched`` parts: Dijkstra, :mod:`worlds.cheapest`), and the wall seconds. Exits
1 if any instance is not solved.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from deictic.commands.reproduce import published_policies
from learner.executor import execute
from learner.held_out_sets import held_out
from learner.policy import Policy
from worlds.base import World
from worlds.blocks import Blocks
from worlds.cheapest import cheapest_solution
from worlds.env import SymbolicEnv
from worlds.green_box import GreenBox
from worlds.hanoi import Hanoi
from worlds.search import shortest_solution


@dataclass(frozen=True)
class Part:
    """One set of instances to run a policy on.

    Attributes:
        description: What the set is.
        instances: The instance environments.
        searched: Small instances: search their least actions and least cost.
    """

    description: str
    instances: Iterable[World[Any]]
    searched: bool = False


def _distinct_key_colours(world: Any) -> bool:
    colours = [key.colour for _, key in world.keys]
    return len(set(colours)) == len(colours)


#: World name -> the extra parts for a variant, given the held-out parts.
EXTRA_PARTS: dict[str, Callable[[str, list[Part]], list[Part]]] = {
    "blocks": lambda variant, held: [
        Part(f"every start of {n} blocks", Blocks.all_starts(n, variant)) for n in (5, 6)
    ],
    "green_box": lambda variant, held: [
        Part(
            f"every start of {n} boxes, 2 colours",
            GreenBox.all_starts(n, 2, variant),
            searched=True,
        )
        for n in range(2, 6)
    ],
    "hanoi": lambda variant, held: [
        Part("13 to 20 boxes", [Hanoi(n, variant=variant) for n in range(13, 21)])
    ],
    "keyed_rooms": lambda variant, held: [
        Part(
            "the random ones with distinct key colours",
            [w for part in held for w in part.instances if _distinct_key_colours(w)],
        )
    ],
}

HEADER = (
    "| world | variant | test set | instances | solved | mean physical | max physical "
    "| mean mental | max mental | mean cost | least actions | least cost | seconds |\n"
    "|" + " --- |" * 13
)


def run_part(policy: Policy, part: Part) -> tuple[str, int]:
    """Run ``policy`` on every instance of ``part``; return the row's cells after the
    test set's name, and the number of unsolved instances."""
    began = time.perf_counter()
    physical, mental, cost = [], [], []
    solved = optimal = cheapest = 0
    known_optimum = True
    for world in part.instances:
        run = execute(policy, SymbolicEnv(), world)
        solved += run.solved
        physical.append(run.physical_actions)
        mental.append(run.mental_actions)
        cost.append(run.cost)
        optimum = world.optimum()
        if optimum is None and part.searched:
            optimum = shortest_solution(world)
        known_optimum = known_optimum and optimum is not None
        optimal += run.solved and run.physical_actions == optimum
        cheapest += part.searched and run.solved and run.cost == cheapest_solution(world)
        if not run.solved:
            print(f"  failed: {run.reason}: {world.to_json()}", file=sys.stderr)
    seconds = time.perf_counter() - began
    cells = (
        f"{len(physical)} | {solved} | {np.mean(physical):.2f} | {max(physical)} | "
        f"{np.mean(mental):.2f} | {max(mental)} | {np.mean(cost):.2f} | "
        f"{optimal if known_optimum else 'n/a'} | {cheapest if part.searched else 'n/a'} | "
        f"{seconds:.1f}"
    )
    return cells, len(physical) - solved


def main() -> int:
    """Print the table; return 1 if any instance is not solved."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0, help="seed of the random test sets")
    parser.add_argument("--reduced", action="store_true", help="the reduced held-out sets")
    args = parser.parse_args()
    print(HEADER)
    unsolved = 0
    for cls, variant, policy, _ in published_policies():
        held = [
            Part(part.description, list(part.instances))
            for part in held_out(cls, variant, full=not args.reduced, seed=args.seed)
        ]
        extra = EXTRA_PARTS.get(cls.name, lambda variant, held: [])(variant, held)
        for part in (*held, *extra):
            cells, failures = run_part(policy, part)
            unsolved += failures
            print(f"| {cls.name} | {variant} | {part.description} | {cells} |", flush=True)
    return 1 if unsolved else 0


if __name__ == "__main__":
    sys.exit(main())
