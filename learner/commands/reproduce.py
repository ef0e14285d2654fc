"""``deictic reproduce``: the main job.

Runs every registered world's published policy (and every variant's) on its
held-out test set and prints a results table.
"""

from __future__ import annotations

import argparse
import sys
import time

from tqdm import tqdm

from learner.commands.common import print_json
from learner.evaluate import evaluate
from learner.reference import reference_path, reference_policy
from learner.test_sets import held_out
from worlds.registry import all_worlds

NAME = "reproduce"
HELP = "run every world's published policy on its held-out test set and print a results table"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``[--full] [--seed S] [--json]``."""
    parser.add_argument("--full", action="store_true", help="the seed's full test-set sizes")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the test sets")
    parser.add_argument("--json", action="store_true", help="print JSON rows instead of a table")


def run(args: argparse.Namespace) -> int:
    """Evaluate every published policy; exit 1 if any instance is not solved."""
    rows = published_policy_rows(full=args.full, seed=args.seed)
    if args.json:
        print_json(rows)
    else:
        print(format_rows(rows), end="")
    return 0 if all(row["solved"] == row["instances"] for row in rows) else 1


def published_policy_rows(full: bool = False, seed: int = 0) -> list[dict]:
    """Run every world's published policy on its held-out test set.

    Args:
        full: The seed's full test-set sizes instead of the reduced ones.
        seed: Seed of the random test instances.

    Returns:
        One row per (world, variant, test-set part) with the evaluation report and
        the wall time in seconds.
    """
    rows = []
    for cls in all_worlds():
        for variant in cls.variants:
            if not reference_path(cls, variant).exists():
                continue
            policy = reference_policy(cls.training_examples(variant)[0])
            for part in held_out(cls, variant, full=full, seed=seed):
                started = time.perf_counter()
                instances = list(part.instances)
                label = f"{cls.name}/{variant}"
                with tqdm(total=len(instances), desc=label, file=sys.stderr, leave=False) as bar:
                    report = evaluate(policy, instances, progress=lambda _: bar.update(1))
                rows.append(
                    {
                        "world": cls.name,
                        "variant": variant,
                        "policy": policy.source,
                        "test_set": part.description,
                        **report.to_json(),
                        "wall_seconds": round(time.perf_counter() - started, 3),
                    }
                )
    return rows


def format_rows(rows: list[dict]) -> str:
    """Return the results as a markdown table."""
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
