"""``deictic show``: a world's descriptor table, or a policy in the seed's layout."""

from __future__ import annotations

import argparse

from deictic.inputs import add_world_argument, load_policy, world_class
from learner.policy import format_descriptor_table

NAME = "show"
HELP = "print a world's descriptor table, or a policy (--policy) in the seed's table layout"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD [--variant V] [--policy reference|PATH]``."""
    add_world_argument(parser)
    parser.add_argument(
        "--policy", metavar="reference|PATH", help="the published policy, or a policy JSON file"
    )


def run(args: argparse.Namespace) -> int:
    """Print the table."""
    cls = world_class(args)
    instance = cls.training_examples(args.variant)[0]
    if args.policy is None:
        print(format_descriptor_table(instance), end="")
        return 0
    policy = load_policy(args.policy, instance)
    if policy.source:
        print(f"{cls.name} ({instance.variant}): {policy.source}\n")
    print(policy.format_table(instance), end="")
    return 0
