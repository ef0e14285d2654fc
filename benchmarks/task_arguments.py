"""Acceptance figures of task arguments (issue 16, part 1; seed 7.3.1).

Run: ``python -m benchmarks.task_arguments [--count 10000] [--towers 10000]``.

Learns ONE policy for blocks ``on(X, Y)`` (variant ``args``) and one for green_box
"pick up the box of colour C" (variant ``args``) from their training examples, then
evaluates each on ``--count`` random instances with random arguments (blocks: 2-25
blocks, green_box: 2-40 boxes in 5 colours). Then learns the tower task over the
learned ``on(X, Y)`` used as its high-level action ``ON`` (:mod:`learner.compose`)
and evaluates it on ``--towers`` random towers of 3-6 named blocks. Prints one line
per figure.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from learner.compose import LearnedTask, composed_tower
from learner.evaluate import EvaluationReport, evaluate, random_instances
from learner.learn import learn
from worlds.blocks_args import BlocksArgs
from worlds.green_box_args import GreenBoxArgs


def _line(name: str, report: EvaluationReport, seconds: float) -> str:
    return (
        f"{name}: solved {report.solved}/{report.instances} "
        f"({100 * report.solved / report.instances:.2f}%), mean actions "
        f"{report.mean_actions:.1f}, max {report.max_actions}, {seconds:.0f} s"
    )


def main(argv: list[str] | None = None) -> None:
    """Learn the three policies and print the acceptance figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=10_000, help="random instances per world")
    parser.add_argument("--towers", type=int, default=10_000, help="random towers")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)

    began = time.perf_counter()
    on = learn(BlocksArgs, "args")
    blocks = evaluate(on.policy, random_instances(BlocksArgs, args.count, (2, 25), rng, "args"))
    print(_line("blocks on(X, Y), 2-25 blocks", blocks, time.perf_counter() - began))

    began = time.perf_counter()
    box = learn(GreenBoxArgs, "args")
    instances = random_instances(GreenBoxArgs, args.count, (2, 40), rng, "args", colours=5)
    print(_line("green_box target colour, 2-40 boxes", evaluate(box.policy, instances),
                time.perf_counter() - began))  # fmt: skip

    began = time.perf_counter()
    task = LearnedTask(on.policy)
    tower = composed_tower(task)
    learned = learn(tower, "tower")
    report = evaluate(learned.policy, random_instances(tower, args.towers, (3, 6), rng, "tower"))
    print(_line("composed tower of 3-6 named blocks", report, time.perf_counter() - began))
    print(
        f"  the tower policy has {len(learned.policy)} entries; ON called the learned "
        f"on(X, Y) {task.calls} times, {task.physical_actions} block moves in all"
    )


if __name__ == "__main__":
    main()
