"""Random-action steps per second of every symbolic Gymnasium env against MiniGrid.

Usage: ``python -m benchmarks.gym_speed [--steps N] [--rounds R] [--out FILE]``, with
MiniGrid installed (the benchmark-only extra: ``pip install -e '.[bench]'``).

Every env is made with ``gymnasium.make`` (so with Gymnasium's default wrappers:
order enforcing, the passive env checker, the time limit), reset with seed 0, and
stepped ``--steps`` times with actions drawn beforehand from ``numpy``'s generator
(seed 0), resetting whenever an episode terminates or is truncated. The rounds
alternate over all envs, so MiniGrid and the deictic envs share the machine's load;
each env's rate is its median over the rounds. The ratio is the deictic env's rate
over the *faster* MiniGrid env's (DoorKey-8x8 and KeyCorridorS3R3, the two the
issue compared with).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import gymnasium
import numpy as np

import worlds  # noqa: F401 - registers the deictic envs
from worlds.gym_env import env_id
from worlds.registry import all_worlds

MINIGRID_IDS = ("MiniGrid-DoorKey-8x8-v0", "MiniGrid-KeyCorridorS3R3-v0")
#: The speed goal: every deictic env at least this many times MiniGrid's rate.
GOAL_RATIO = 25.0


def steps_per_second(identifier: str, steps: int) -> float:
    """Return the random-action step rate of ``identifier`` (see the module doc)."""
    env = gymnasium.make(identifier)
    env.reset(seed=0)
    actions = np.random.default_rng(0).integers(0, env.action_space.n, steps).tolist()
    began = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    elapsed = time.perf_counter() - began
    env.close()
    return steps / elapsed


def deictic_ids() -> list[str]:
    """Every registered symbolic id, in the registry's order."""
    return [env_id(cls, variant) for cls in all_worlds() for variant in cls.variants]


def main() -> None:
    """Measure, print a markdown table and write it to ``--out``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=100_000, help="steps per env and round")
    parser.add_argument("--rounds", type=int, default=3, help="rounds (median taken)")
    parser.add_argument("--out", type=Path, help="also write the table to this file")
    args = parser.parse_args()
    try:
        import minigrid  # noqa: F401 - registers the MiniGrid envs
    except ImportError:
        parser.exit(2, "gym_speed: MiniGrid is not installed: pip install -e '.[bench]'\n")
    ids = [*MINIGRID_IDS, *deictic_ids()]
    rates: dict[str, list[float]] = {identifier: [] for identifier in ids}
    for _ in range(args.rounds):
        for identifier in ids:
            rates[identifier].append(steps_per_second(identifier, args.steps))
    median = {identifier: statistics.median(values) for identifier, values in rates.items()}
    reference = max(median[i] for i in MINIGRID_IDS)
    lines = [
        f"Random steps per second, median of {args.rounds} rounds of {args.steps:,} steps; "
        f"ratio over the faster MiniGrid env ({reference:,.0f} steps/s); goal {GOAL_RATIO:g}.",
        "",
        "| env | steps/s | ratio | goal met |",
        "| --- | --- | --- | --- |",
    ]
    for identifier in ids:
        ratio = median[identifier] / reference
        met = "" if identifier in MINIGRID_IDS else ("yes" if ratio >= GOAL_RATIO else "no")
        lines.append(f"| {identifier} | {median[identifier]:,.0f} | {ratio:.1f} | {met} |")
    table = "\n".join(lines) + "\n"
    print(table, end="")
    if args.out is not None:
        args.out.write_text(table)


if __name__ == "__main__":
    main()
