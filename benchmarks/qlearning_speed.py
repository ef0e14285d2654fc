"""Actions per second of the Q-learning loop on each world's comparison start set.

Usage: ``python -m benchmarks.qlearning_speed [--actions N] [--quick]``.

For every world with a baseline protocol, trains Q-learning (default tuning, seed 0)
for at most ``--actions`` actions and reports two rates measured side by side:

* *cold*: the training run itself, first visits included (each first visit of a
  transition calls the world's ``step`` and ``propositional``);
* *warm*: a further ``--actions`` actions of learning episodes from the starts on the
  same tables, where nearly every transition is already memoised: the integer loop.
"""

from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from learner.baselines.protocol import Budget, train
from learner.baselines.qlearning import QLearner, QLearningOptions
from learner.baselines.starts import baseline_variants, start_sets
from learner.baselines.tabular import TabularTask
from learner.errors import LearnerError
from worlds.registry import world_names


def measure(world: str, actions: int, quick: bool) -> tuple[str, int, float, float, int]:
    """Return the part label, states met, the cold and warm rates, and actions run."""
    part = start_sets(world, None, quick)[-1]
    task = TabularTask(part.build())
    rng = np.random.default_rng(0)
    learner = QLearner(task, QLearningOptions(), rng)
    result = train(learner, Budget(max_actions=actions), rng)
    cold = result.actions_per_second
    done, began = 0, time.perf_counter()
    for start in itertools.cycle(dict.fromkeys(task.start_ids)):
        done += learner.run_episode(start, min(1000, actions - done))
        if done >= actions:
            break
    warm = done / (time.perf_counter() - began)
    return part.label, task.state_count, cold, warm, result.actions


def main() -> None:
    """Measure every world and print a markdown table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=2_000_000)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    print("| world | start set | states | training actions | cold actions/s | warm actions/s |")
    print("| --- | --- | --- | --- | --- | --- |")
    for world in world_names():
        try:
            baseline_variants(world)
            label, states, cold, warm, actions = measure(world, args.actions, args.quick)
        except LearnerError as error:  # inspect: not learnable
            print(f"| {world} | n/a: {str(error).splitlines()[0]} | | | | |")
            continue
        print(f"| {world} | {label} | {states:,} | {actions:,} | {cold:,.0f} | {warm:,.0f} |")


if __name__ == "__main__":
    main()
