"""``deictic learn``: learn a policy from a world's training examples.

Writes ``DIR/policy.json``, ``DIR/policy.md`` (the seed's table layout) and
``DIR/stats.json``; progress goes to stderr. ``--backend mujoco`` learns on the physics
backend: every action performed by the robot in the world's MuJoCo scene, every
descriptor perceived (:mod:`deictic.backends`), with sensor noise seeded by ``--seed`` as
in ``deictic reproduce`` (``--noise off``: ideal sensors).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from tqdm import tqdm

from deictic.backends import BACKENDS, make_env
from deictic.baseline_runs import OUTPUTS as BASELINE_OUTPUTS
from deictic.baseline_runs import run_baseline
from deictic.inputs import (
    add_force_argument,
    add_noise_argument,
    add_world_argument,
    noise_on,
    world_class,
)
from deictic.jobs import learn_key, noise_generator
from deictic.outputs import OutputSet, json_text
from learner.baselines import BASELINES
from learner.baselines.protocol import Budget
from learner.errors import UsageError
from learner.learn import learn
from learner.options import (
    ALGORITHMS,
    ANYTIMES,
    CANDIDATE_ORDERS,
    DEEPENINGS,
    LEGALITIES,
    TIE_RULES,
    LearnOptions,
)
from worlds.errors import did_you_mean
from worlds.registry import get_world

NAME = "learn"
HELP = (
    "learn a policy: the deictic learners (basic, memory, reversing, fast) from the training "
    "examples, or the qlearning/rmax baselines by the seed's protocol"
)

#: The files written into ``--out``.
OUTPUTS = ("policy.json", "policy.md", "stats.json")

#: The learner ``deictic learn`` runs without ``--algo``.
DEFAULT_ALGO = "fast"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD --algo A [--variant V] [--max-size N] [--seed S] --out DIR`` and options.

    Every :class:`LearnOptions` choice has a flag; the defaults are the options',
    except ``--algo``: :data:`DEFAULT_ALGO`, the cheapest learner whose policies solve
    every held-out set (``docs/learner.md``), where the library's default stays the
    seed's ``memory``.
    """
    add_world_argument(parser)
    parser.add_argument(
        "--algo",
        default=DEFAULT_ALGO,
        help=f"one of {', '.join(ALGORITHMS + BASELINES)} (default: {DEFAULT_ALGO})",
    )
    parser.add_argument("--max-actions", type=int, help="qlearning/rmax: action budget")
    parser.add_argument("--max-episodes", type=int, help="qlearning/rmax: episode budget")
    parser.add_argument("--out", required=True, metavar="DIR", help="directory for the outputs")
    add_force_argument(parser)
    parser.add_argument(
        "--max-size", type=int, help="maxSize: the entry limit (default: none, every cell)"
    )
    parser.add_argument(
        "--no-deepen", action="store_true", help="no iterative deepening of maxSize"
    )
    parser.add_argument(
        "--deepen-from", type=int, help="first maxSize of the deepening (default: #descriptors)"
    )
    parser.add_argument(
        "--seed",
        type=int,
        default=0,
        help="random seed: of the sensor noise on --backend mujoco (the learner draws none)",
    )
    parser.add_argument("--backend", default="symbolic", help=f"one of {', '.join(BACKENDS)}")
    add_noise_argument(parser)
    parser.add_argument("--max-subpolicies", type=int, default=LearnOptions.max_subpolicies)
    parser.add_argument(
        "--candidate-order",
        default=LearnOptions.candidate_order,
        help=f"one of {', '.join(CANDIDATE_ORDERS)}",
    )
    parser.add_argument(
        "--deepening", default=LearnOptions.deepening, help=f"one of {', '.join(DEEPENINGS)}"
    )
    parser.add_argument(
        "--tie-rule", default=LearnOptions.tie_rule, help=f"one of {', '.join(TIE_RULES)}"
    )
    parser.add_argument(
        "--literal",
        action="store_true",
        help="basic: a new episode for every trial policy (no resuming at the gap)",
    )
    parser.add_argument(
        "--legality",
        default=LearnOptions.legality,
        help=f"fast: what a failed action teaches; one of {', '.join(LEGALITIES)}",
    )
    parser.add_argument(
        "--descriptor-legality",
        action="store_true",
        help="fast: keep each presumption of illegality with its own descriptor",
    )
    parser.add_argument(
        "--anytime",
        default=LearnOptions.anytime,
        help=(
            f"fast: stop early by an experience-only check; one of {', '.join(ANYTIMES)} "
            f"(default: {LearnOptions.anytime})"
        ),
    )
    parser.add_argument(
        "--no-shared-parts",
        action="store_true",
        help="fast: do not share outcomes between actions of one physical part",
    )
    parser.add_argument(
        "--undo-only",
        action="store_true",
        help="fast: always back up by undo actions, never reset when cheaper",
    )
    parser.add_argument("--action-seconds", type=float, default=LearnOptions.action_seconds)
    parser.add_argument("--episode-seconds", type=float, default=LearnOptions.episode_seconds)


def options_from(args: argparse.Namespace) -> LearnOptions:
    """Build :class:`LearnOptions` from the parsed arguments (validated there)."""
    return LearnOptions(
        algo=args.algo,
        max_size=args.max_size,
        deepen_max_size=not args.no_deepen,
        deepen_from=args.deepen_from,
        max_subpolicies=args.max_subpolicies,
        candidate_order=args.candidate_order,
        deepening=args.deepening,
        tie_rule=args.tie_rule,
        resume_at_gap=not args.literal,
        legality=args.legality,
        feature_legality=not args.descriptor_legality,
        anytime=args.anytime,
        share_physical_parts=not args.no_shared_parts,
        reset_when_cheaper=not args.undo_only,
        action_seconds=args.action_seconds,
        episode_seconds=args.episode_seconds,
    )


def run(args: argparse.Namespace) -> int:
    """Learn, write the three files, print a one-line summary."""
    if args.algo not in ALGORITHMS + BASELINES:
        valid = ALGORITHMS + BASELINES
        raise UsageError(
            f"unknown --algo {args.algo!r}; valid: {', '.join(valid)}"
            f"{did_you_mean(args.algo, valid)}"
        )
    if args.algo in BASELINES:
        return learn_baseline(args)
    if args.max_actions is not None or args.max_episodes is not None:
        raise UsageError(
            f"--max-actions and --max-episodes apply to --algo {', '.join(BASELINES)}, "
            f"not {args.algo!r}"
        )
    cls = world_class(args)
    options = options_from(args)
    variant = cls.check_variant(args.variant)
    noise = noise_generator(noise_on(args), args.seed, learn_key(cls.name, variant, options.algo))
    with OutputSet(args.out, OUTPUTS, force=args.force) as outputs:
        env = make_env(args.backend, cls.name, noise)
        with tqdm(desc=f"learn {cls.name} ({options.algo})", file=sys.stderr, leave=False) as bar:

            def progress(index: int, total: int, size: int) -> None:
                bar.set_postfix_str(f"example {index + 1}/{total}, maxSize {size}")
                bar.update(1)

            result = learn(cls, args.variant, options, env=env, progress=progress)
        example = cls.training_examples(result.variant)[0]
        stats = result.stats(args.backend)
        outputs.write_text("policy.json", json_text(result.policy.to_json()))
        outputs.write_text("policy.md", result.policy.format_table(example))
        outputs.write_text("stats.json", json_text(stats))
        outputs.commit()
    print(
        f"{cls.name}/{result.variant} {options.algo}: {stats['physical_actions']} physical "
        f"actions, {stats['episodes']} episodes, {stats['metric_minutes']:.1f} min, "
        f"{stats['policy_entries']} entries, {stats['tied_policies']} tied; wrote {args.out}/"
    )
    return 0


def learn_baseline(args: argparse.Namespace) -> int:
    """Run ``--algo qlearning|rmax`` as ``deictic baseline`` does, with its default tuning.

    ``--variant`` then names a baseline variant (``deictic baseline --help``); the
    baselines learn on the symbolic backend only.
    """
    from deictic.commands.baseline import summary

    if args.backend != "symbolic":
        raise UsageError(
            f"--backend {args.backend} is not available for {args.algo}; valid: symbolic"
        )
    with OutputSet(args.out, BASELINE_OUTPUTS, force=args.force) as outputs:
        stats = run_baseline(
            get_world(args.world),
            args.algo,
            variant=args.variant,
            seed=args.seed,
            budget=Budget(args.max_actions, args.max_episodes),
            outputs=outputs,
        )
    print(summary(stats, Path(args.out)))
    return 0
