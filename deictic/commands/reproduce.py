"""``deictic reproduce``: the main job.

Learns every registered world (every variant) from the seed's training examples with
the basic, memory and reversing learners, prints the learned policies in the seed's
layout and a learning-cost table, then runs the learned and the published policies on
every world's held-out test set and prints the results.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

from tqdm import tqdm

from deictic.inputs import print_json
from learner.evaluate import evaluate
from learner.held_out_sets import held_out
from learner.learn import LearningResult, cost_table, learn_all
from learner.options import ALGORITHMS
from learner.policy import Policy
from learner.reference import reference_path, reference_policy
from worlds.base import World
from worlds.registry import all_worlds, get_world

NAME = "reproduce"
HELP = (
    "the main job: learn every world, print the learned policies and their learning cost, "
    "and check learned and published policies on the held-out test sets"
)

#: The learner whose policies are printed and evaluated (they behave alike).
SHOWN_ALGO = "reversing"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``[--published-only] [--full] [--seed S] [--json]``."""
    parser.add_argument(
        "--published-only", action="store_true", help="skip learning; check the seed's policies"
    )
    parser.add_argument("--full", action="store_true", help="the seed's full test-set sizes")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the test sets")
    parser.add_argument("--json", action="store_true", help="print JSON instead of tables")


def run(args: argparse.Namespace) -> int:
    """Learn, print, evaluate; exit 1 if any held-out instance is not solved."""
    results: list[LearningResult] = [] if args.published_only else learn_all(ALGORITHMS)
    learned = [r for r in results if r.algo == SHOWN_ALGO]
    policies = [(get_world(r.world), r.variant, r.policy, f"learned ({r.algo})") for r in learned]
    rows = policy_rows(published_policies() + policies, full=args.full, seed=args.seed)
    if args.json:
        print_json({"learning": [r.stats() for r in results], "evaluation": rows})
    else:
        for result in learned:
            example = get_world(result.world).training_examples(result.variant)[0]
            print(f"## {result.world} ({result.variant}): learned by {result.algo}\n")
            print(result.policy.format_table(example))
        if results:
            print("## Learning cost (1 s a physical action, 10 s an episode)\n")
            print(cost_table(results))
        print("## Held-out test sets\n")
        print(format_rows(rows), end="")
    return 0 if all(row["solved"] == row["instances"] for row in rows) else 1


def published_policies() -> list[tuple[type[World[Any]], str, Policy, str]]:
    """Return ``(world class, variant, policy, label)`` for every published policy."""
    entries = []
    for cls in all_worlds():
        for variant in cls.variants:
            if reference_path(cls, variant).exists():
                policy = reference_policy(cls.training_examples(variant)[0])
                entries.append((cls, variant, policy, policy.source))
    return entries


def policy_rows(
    policies: list[tuple[type[World[Any]], str, Policy, str]], full: bool = False, seed: int = 0
) -> list[dict]:
    """Run each policy on its world's held-out test set.

    Args:
        policies: ``(world class, variant, policy, label)`` entries.
        full: The seed's full test-set sizes instead of the reduced ones.
        seed: Seed of the random test instances.

    Returns:
        One row per (policy, test-set part) with the evaluation report and the wall
        time in seconds.
    """
    rows = []
    for cls, variant, policy, label in policies:
        for part in held_out(cls, variant, full=full, seed=seed):
            started = time.perf_counter()
            instances = list(part.instances)
            title = f"{cls.name}/{variant}"
            with tqdm(total=len(instances), desc=title, file=sys.stderr, leave=False) as bar:
                report = evaluate(policy, instances, progress=lambda _: bar.update(1))
            rows.append(
                {
                    "world": cls.name,
                    "variant": variant,
                    "policy": label,
                    "test_set": part.description,
                    **report.to_json(),
                    "wall_seconds": round(time.perf_counter() - started, 3),
                }
            )
    return rows


def published_policy_rows(full: bool = False, seed: int = 0) -> list[dict]:
    """Run every world's published policy on its held-out test set (see :func:`policy_rows`)."""
    return policy_rows(published_policies(), full=full, seed=seed)


def format_rows(rows: list[dict]) -> str:
    """Return evaluation rows as a markdown table."""
    header = "| world | variant | policy | test set | solved | mean actions | max | optimal ratio |"
    lines = [header, "|" + " --- |" * 8]
    for row in rows:
        ratio = "n/a" if row["optimal_ratio"] is None else f"{row['optimal_ratio']:.3f}"
        lines.append(
            f"| {row['world']} | {row['variant']} | {row['policy']} | {row['test_set']} | "
            f"{row['solved']}/{row['instances']} | {row['mean_actions']:.1f} | "
            f"{row['max_actions']} | {ratio} |"
        )
    return "\n".join(lines) + "\n"
