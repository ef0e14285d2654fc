"""Table 5.12 on the seed's test set: 100,000 random blocks worlds (5.3.6).

Worlds of 2 to 25 blocks in 1 to 5 start stacks, plus every start of 3 to 6 blocks.
Prints, per part, the instances solved, the mean and max physical and mental (focus
and policy) actions, how many runs used exactly the optimum number of block moves,
and the seconds.

Run: ``python -m benchmarks.reference_policies_blocks [count] [seed]``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Iterable

import numpy as np

from learner.executor import execute
from learner.reference import reference_policy
from worlds.blocks import Blocks
from worlds.env import SymbolicEnv


def evaluate(label: str, worlds: Iterable[Blocks]) -> int:
    """Run the published policy on ``worlds``, print one row, return the failures."""
    began = time.perf_counter()
    physical, mental, solved, optimal, failures = [], [], 0, 0, []
    policy = None
    for world in worlds:
        policy = policy or reference_policy(world)
        run = execute(policy, SymbolicEnv(), world)
        solved += run.solved
        optimal += run.physical_actions == world.optimum()
        physical.append(run.physical_actions)
        mental.append(run.mental_actions)
        if not run.solved:
            failures.append((world.to_json(), run.reason))
    seconds = time.perf_counter() - began
    print(
        f"| {label} | {len(physical)} | {solved} | {np.mean(physical):.2f} | {max(physical)} "
        f"| {np.mean(mental):.2f} | {max(mental)} | {optimal} | {seconds:.1f} |"
    )
    for failure in failures[:10]:
        print("  failed:", failure)
    return len(failures)


def random_worlds(count: int, seed: int) -> Iterable[Blocks]:
    """Yield ``count`` random worlds of 2 to 25 blocks."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield Blocks.random(rng, int(rng.integers(2, 26)))


def main(count: int = 100_000, seed: int = 0) -> int:
    """Print the table; return 1 if any instance is not solved."""
    print(
        "| test set | instances | solved | mean physical | max physical | mean mental "
        "| max mental | optimal moves | seconds |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    failures = sum(
        evaluate(f"every start of {n} blocks", Blocks.all_starts(n)) for n in range(3, 7)
    )
    failures += evaluate(f"{count} random, 2-25 blocks, 1-5 stacks", random_worlds(count, seed))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*(int(a) for a in sys.argv[1:])))
