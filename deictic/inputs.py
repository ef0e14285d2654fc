"""Argument helpers shared by the sub-commands."""

from __future__ import annotations

import argparse
import json
import math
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


#: Options (by ``dest``) that must be 0 or more.
NON_NEGATIVE = frozenset({"seed", "max_subpolicies"})
#: Options (by ``dest``) that must be 1 or more when given.
POSITIVE = frozenset(
    {"max_actions", "max_episodes", "episode_limit", "random", "repeats", "known_threshold"}
    | {"max_size", "deepen_from", "colours"}
)
#: Options (by ``dest``) naming a path or a value that may not be empty.
NOT_EMPTY = frozenset({"out", "policy", "instances", "instance", "world", "target", "variant"})


def check_arguments(args: argparse.Namespace) -> None:
    """Refuse option values no command can use, whatever the command.

    Every float must be finite (``nan`` and ``inf`` would reach ``stats.json`` as
    invalid JSON), the counts of :data:`POSITIVE` at least 1, those of
    :data:`NON_NEGATIVE` at least 0, and the paths and names of :data:`NOT_EMPTY`
    not empty.

    Raises:
        UsageError: Naming the option, the value and what it must be.
    """
    for dest, value in sorted(vars(args).items()):
        flag = "--" + dest.replace("_", "-")
        if isinstance(value, float) and not math.isfinite(value):
            raise UsageError(f"{flag} {value} must be a finite number")
        if isinstance(value, int) and not isinstance(value, bool):
            if dest in NON_NEGATIVE and value < 0:
                raise UsageError(f"{flag} {value} must be 0 or more")
            if dest in POSITIVE and value < 1:
                raise UsageError(f"{flag} {value} must be 1 or more")
        if dest in NOT_EMPTY and isinstance(value, str | Path) and not str(value).strip():
            shown = flag if dest not in ("world", "target") else dest.upper()
            raise UsageError(f"{shown} {str(value)!r} is empty")


#: The values of ``--noise``.
NOISE_CHOICES = ("on", "off")


def add_noise_argument(parser: argparse.ArgumentParser) -> None:
    """Add ``--noise on|off``: the robot's sensor noise on ``--backend mujoco`` (on by
    default, drawn from a generator seeded by ``--seed``; off: ideal sensors)."""
    parser.add_argument(
        "--noise",
        default="on",
        help="--backend mujoco: sensor noise, on (default, seeded by --seed) or off (ideal)",
    )


def noise_on(args: argparse.Namespace) -> bool:
    """Whether ``--noise`` turns the sensor noise on.

    Raises:
        UsageError: For a value other than :data:`NOISE_CHOICES`.
    """
    if args.noise not in NOISE_CHOICES:
        raise UsageError(f"--noise {args.noise!r} is unknown; valid: {', '.join(NOISE_CHOICES)}")
    return args.noise == "on"


def add_force_argument(parser: argparse.ArgumentParser) -> None:
    """Add ``--force``: replace a previous run's files in ``--out`` (else refused)."""
    parser.add_argument(
        "--force", action="store_true", help="replace the files of a previous run in --out"
    )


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
