"""Argument helpers shared by the sub-commands."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from learner.errors import UsageError
from learner.policy import Policy
from learner.reference import reference_policy
from worlds.base import World
from worlds.registry import world_variant


def add_world_argument(parser: argparse.ArgumentParser) -> None:
    """Add the positional ``WORLD`` and the ``--variant`` option."""
    parser.add_argument("world", metavar="WORLD", help="a registered world (see `deictic worlds`)")
    parser.add_argument("--variant", help="the world's action-set variant (default: its first)")


def world_class(args: argparse.Namespace) -> type[World[Any]]:
    """Return the class of ``args.world``'s ``--variant`` (a task-argument variant's own)."""
    return world_variant(args.world, args.variant)


def load_policy(spec: str, instance: World[Any]) -> Policy:
    """Return the published policy (``reference``) or the policy file at ``spec``."""
    if spec == "reference":
        return reference_policy(instance)
    return Policy.load(Path(spec), instance)


def parse_range(text: str, name: str) -> tuple[int, int]:
    """Parse ``A:B`` (or a single ``A``) into an inclusive integer range.

    Raises:
        UsageError: Naming the bad value.
    """
    parts = text.split(":")
    try:
        numbers = [int(p) for p in parts]
    except ValueError:
        raise UsageError(f"{name} {text!r} is not A:B with integers A <= B") from None
    if len(numbers) == 1:
        numbers *= 2
    if len(numbers) != 2 or numbers[0] > numbers[1]:
        raise UsageError(f"{name} {text!r} is not A:B with integers A <= B")
    return numbers[0], numbers[1]


def print_json(document: Any) -> None:
    """Print ``document`` as indented JSON on stdout."""
    json.dump(document, sys.stdout, indent=2)
    sys.stdout.write("\n")
