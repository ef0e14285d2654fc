"""Table 5.17 on the seed's test sets (5.4.6), and its cost against the optimum.

All 10080 five-box three-colour starts and 10,000 random worlds of 6 to 15 boxes in
five colours. Prints, per part, the instances solved, the mean and max physical
actions and cost, and the seconds; then, on every start of 2 to 5 boxes, how often
the policy's cost equals the least cost (Dijkstra, :mod:`worlds.cheapest`) and its
physical actions the least number (breadth-first search), with the worst cases.

Run: ``python -m benchmarks.reference_policies_green_box [count] [seed]``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable

import numpy as np

from learner.executor import execute
from learner.reference import reference_policy
from worlds.cheapest import cheapest_solution
from worlds.env import SymbolicEnv
from worlds.green_box import GreenBox
from worlds.search import shortest_solution


def evaluate(label: str, worlds: Iterable[GreenBox]) -> int:
    """Run the published policy on ``worlds``, print one row, return the failures."""
    began = time.perf_counter()
    physical, cost, solved, failures = [], [], 0, []
    policy = None
    for world in worlds:
        policy = policy or reference_policy(world)
        run = execute(policy, SymbolicEnv(), world)
        solved += run.solved
        physical.append(run.physical_actions)
        cost.append(run.cost)
        if not run.solved:
            failures.append((world.to_json(), run.reason))
    seconds = time.perf_counter() - began
    print(
        f"| {label} | {len(physical)} | {solved} | {np.mean(physical):.2f} | {max(physical)} "
        f"| {np.mean(cost):.2f} | {max(cost):.0f} | {seconds:.1f} |"
    )
    for failure in failures[:10]:
        print("  failed:", failure)
    return len(failures)


def random_worlds(count: int, seed: int) -> Iterable[GreenBox]:
    """Yield ``count`` random worlds of 6 to 15 boxes in five colours."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield GreenBox.random(rng, int(rng.integers(6, 16)), colours=5)


def optimality(size: int) -> None:
    """Print how often the policy is optimal on every start of ``size`` boxes.

    Colours other than green do not change any transition's outcome for the policy
    or the optimum, so two colours cover every case.
    """
    worlds = list(GreenBox.all_starts(size, 2))
    policy = reference_policy(worlds[0])
    cost_optimal = action_optimal = 0
    worst = (0.0, None)
    for world in worlds:
        run = execute(policy, SymbolicEnv(), world)
        least = cheapest_solution(world)
        cost_optimal += run.cost == least
        action_optimal += run.physical_actions == shortest_solution(world)
        if run.cost - least > worst[0]:
            worst = (run.cost - least, (world.pallets, run.cost, least))
    print(
        f"| {size} | {len(worlds)} | {cost_optimal} | {action_optimal} | "
        f"{worst[0]:.0f} | {worst[1] or ''} |"
    )


def main(count: int = 10_000, seed: int = 0) -> int:
    """Print the tables; return 1 if any instance is not solved."""
    print(
        "| test set | instances | solved | mean physical | max physical | mean cost "
        "| max cost | seconds |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    failures = evaluate("all 10080 five-box three-colour starts", GreenBox.all_starts(5, 3))
    failures += evaluate(f"{count} random, 6-15 boxes, 5 colours", random_worlds(count, seed))
    print()
    print(
        "| boxes | starts (2 colours) | cost-optimal | action-optimal | worst extra cost "
        "| worst case (pallets, cost, least) |"
    )
    print("| --- | --- | --- | --- | --- | --- |")
    for size in range(2, 6):
        optimality(size)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*(int(a) for a in sys.argv[1:])))
