"""``deictic baseline``: Q-learning or R-max by the seed's protocol (sections 5.2.6 ff.).

Trains on the world's fixed comparison instance until the greedy policy solves every
start configuration, and writes ``DIR/stats.json`` (the keys of ``deictic learn``)
and ``DIR/baseline_summary.json``. See :mod:`learner.baselines.starts` for the start
sets and variants.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from deictic.baseline_runs import OUTPUTS, run_baseline
from deictic.inputs import add_force_argument
from deictic.outputs import OutputSet
from learner.baselines import BASELINES
from learner.baselines.protocol import EPISODE_STEP_LIMIT, Budget
from learner.baselines.qlearning import QLearningOptions
from learner.baselines.rmax import RMaxOptions
from worlds.registry import get_world

NAME = "baseline"
HELP = "learn a world with the Q-learning or R-max baseline by the seed's protocol"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD --algo A [--variant V] [--seed S] [budget] [tuning] [--quick] --out DIR``."""
    defaults_q, defaults_r = QLearningOptions(), RMaxOptions()
    parser.add_argument("world", metavar="WORLD", help="a registered world (not inspect)")
    parser.add_argument("--algo", required=True, choices=BASELINES, help="the baseline")
    parser.add_argument("--variant", help="the baseline variant (default: the seed's)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--max-actions", type=int, help="action budget (default: none)")
    parser.add_argument("--max-episodes", type=int, help="episode budget (default: none)")
    parser.add_argument(
        "--episode-limit",
        type=int,
        default=EPISODE_STEP_LIMIT,
        help=f"actions after which an episode is cut off (default {EPISODE_STEP_LIMIT})",
    )
    parser.add_argument(
        "--learning-rate", type=float, default=defaults_q.learning_rate, help="Q-learning alpha"
    )
    parser.add_argument(
        "--discount", type=float, default=defaults_q.discount, help="Q-learning gamma"
    )
    parser.add_argument(
        "--epsilon", type=float, default=defaults_q.epsilon, help="Q-learning exploration rate"
    )
    parser.add_argument(
        "--known-threshold",
        type=int,
        default=defaults_r.known_threshold,
        help="R-max: attempts before a pair is known",
    )
    parser.add_argument("--quick", action="store_true", help="the reduced start sets")
    parser.add_argument("--out", required=True, help="output directory")
    add_force_argument(parser)


def run(args: argparse.Namespace) -> int:
    """Train, write the files and print one summary line."""
    cls = get_world(args.world)
    budget = Budget(args.max_actions, args.max_episodes, args.episode_limit)
    qlearning = QLearningOptions(args.learning_rate, args.discount, args.epsilon)
    rmax = RMaxOptions(args.known_threshold)
    with OutputSet(args.out, OUTPUTS, force=args.force) as outputs:
        stats = run_baseline(
            cls,
            args.algo,
            variant=args.variant,
            seed=args.seed,
            budget=budget,
            outputs=outputs,
            quick=args.quick,
            qlearning=qlearning,
            rmax=rmax,
        )
    print(summary(stats, Path(args.out)))
    return 0


def summary(stats: dict[str, Any], out: Path) -> str:
    """The one-line summary of a baseline run whose ``stats.json`` is in ``out``."""
    return (
        f"{stats['algo']} on {stats['world']} ({stats['variant']}): solved all "
        f"{stats['starts']:,} starts after {stats['physical_actions']:,} physical and "
        f"{stats['mental_actions']:,} focus actions, {stats['episodes']:,} episodes, "
        f"{stats['metric_minutes'] / 1440:.3g} days; wrote {out / 'stats.json'}"
    )
