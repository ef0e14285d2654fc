"""Table 5.26's policy on many random keyed-rooms environments of 1 to 5 rooms.

Usage: ``python -m benchmarks.reference_policies_keyed_rooms [environments]``

Prints the environments solved, the mean and maximum physical actions, and how often
the policy's action count equals the breadth-first-search optimum, for all
environments and for those whose key colours are all distinct (5.6.6 claims the
policy is optimal on those).
"""

from __future__ import annotations

import sys

import numpy as np

from learner.executor import execute
from learner.reference import reference_policy
from worlds.env import SymbolicEnv
from worlds.keyed_rooms import KeyedRooms


def main(environments: int = 5000, seed: int = 2026) -> None:
    """Run the benchmark and print one summary line per subset."""
    rng = np.random.default_rng(seed)
    rows: dict[str, list[tuple[bool, int, bool]]] = {"all": [], "distinct key colours": []}
    rows.update({f"{n} rooms": [] for n in range(1, 6)})
    for _ in range(environments):
        world = KeyedRooms.random(rng, int(rng.integers(1, 6)))
        run = execute(reference_policy(world), SymbolicEnv(), world)
        row = (run.solved, run.physical_actions, run.physical_actions == world.optimum())
        colours = [key.colour for _, key in world.keys]
        rows["all"].append(row)
        rows[f"{len(world.rooms)} rooms"].append(row)
        if len(set(colours)) == len(colours):
            rows["distinct key colours"].append(row)
    for label, results in rows.items():
        count = len(results)
        solved = sum(r[0] for r in results)
        optimal = sum(r[2] for r in results)
        actions = [r[1] for r in results]
        print(
            f"{label}: {count} environments, solved {solved}, "
            f"actions mean {np.mean(actions):.2f} max {max(actions)}, "
            f"optimal {optimal}/{count} = {optimal / count:.4f}"
        )


if __name__ == "__main__":
    main(*(int(arg) for arg in sys.argv[1:]))
