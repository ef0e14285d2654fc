"""The ``--interrupt`` options of ``deictic evaluate`` (seed 7.3.3, :mod:`learner.interrupt`)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from deictic.inputs import load_policy
from learner.errors import UsageError
from learner.interrupt import Errand, InterruptingEnv, PolicyErrand, RandomErrand
from learner.policy import Policy
from worlds.base import World
from worlds.env import Env


def add_interrupt_arguments(parser: argparse.ArgumentParser) -> None:
    """``--interrupt K [--errand random|excursion|glance|reference|PATH] [--world-changes]``."""
    parser.add_argument(
        "--interrupt",
        type=int,
        metavar="K",
        help="interrupt each run at K random moments; report interruptions, extra_actions",
    )
    parser.add_argument(
        "--errand",
        default="random",
        metavar="random|excursion|glance|reference|PATH",
        help="what an interruption does: 1-4 random actions (default); excursion: 1-4 "
        "random legal actions; glance: 1-4 random legal actions undone without physical "
        "reversal actions (for a stage without their skills); or another policy of the "
        "world run to its Q (two_rooms reference: go to the charger)",
    )
    parser.add_argument(
        "--world-changes",
        action="store_true",
        help="during each interruption an event of the world moves an object (blocks, "
        "green_box, name_tags; symbolic backend); the run resumes from the new configuration",
    )


def interrupting_env(
    args: argparse.Namespace, policy: Policy, instance: World[Any], env: Env
) -> InterruptingEnv | None:
    """Return ``env`` wrapped to interrupt runs as ``args`` say, or ``None`` without
    ``--interrupt``.

    Raises:
        UsageError: On a non-positive ``K``, ``--world-changes`` without
            ``--interrupt`` or on a backend an event cannot change.
        PolicyFormatError: On an errand policy file that cannot be read.
    """
    if args.interrupt is None:
        if args.world_changes:
            raise UsageError("--world-changes needs --interrupt K")
        return None
    errand: Errand
    if args.errand in ("random", "excursion", "glance"):
        errand = RandomErrand(
            excursion=args.errand != "random", without_reversal_skills=args.errand == "glance"
        )
    else:
        errand = PolicyErrand(load_policy(args.errand, instance))
    rng = np.random.default_rng([args.seed, 7_3_3])
    return InterruptingEnv(env, policy, args.interrupt, rng, errand, args.world_changes)
