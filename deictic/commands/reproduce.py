"""``deictic reproduce``: the main job.

Learns every registered world (every variant) from the seed's training examples with
the basic, memory and reversing learners, prints the learned policies in the seed's
layout and a learning-cost table, then runs the learned and the published policies on
every world's held-out test set and prints the results.

``--backend mujoco`` runs the reproduction on the robot instead
(:mod:`deictic.physics_reproduction`): every world with a MuJoCo scene learned by the
memory and reversing learners on both backends (the tables must agree), each physics
policy run on held-out instances on physics, one run per world filmed into ``--out``.
Learning runs and evaluation chunks are independent jobs (:mod:`deictic.runner`):
``--workers N`` (default: the machine's cores) or ``--engine ray`` spread them with
identical results.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

from deictic.backends import BACKENDS
from deictic.inputs import add_noise_argument, noise_on, print_json
from deictic.jobs import learn_job
from deictic.runner import ENGINES, Job, check_engine, default_workers, run_jobs
from learner.errors import UsageError
from learner.evaluate import evaluate
from learner.held_out_sets import held_out
from learner.learn import LearningResult, cost_table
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
    """``[--published-only] [--full] [--seed S] [--json] [--backend B] [--workers N]
    [--engine E] [--address A] [--noise on|off] [--instances N] [--worlds W,...] [--out DIR]``."""
    parser.add_argument(
        "--published-only", action="store_true", help="skip learning; check the seed's policies"
    )
    parser.add_argument("--full", action="store_true", help="the seed's full test-set sizes")
    parser.add_argument("--seed", type=int, default=0, help="random seed of the test sets")
    parser.add_argument("--json", action="store_true", help="print JSON instead of tables")
    parser.add_argument("--backend", default="symbolic", help=f"one of {', '.join(BACKENDS)}")
    parser.add_argument(
        "--workers", type=int, default=default_workers(), help="processes (default: the cores)"
    )
    parser.add_argument("--engine", default="process", help=f"one of {', '.join(ENGINES)}")
    parser.add_argument("--address", help="--engine ray: the cluster's address (default: local)")
    add_noise_argument(parser)
    parser.add_argument(
        "--instances", type=int, default=8, help="mujoco: held-out instances per world"
    )
    parser.add_argument("--worlds", help="mujoco: comma-separated worlds (default: every scene)")
    parser.add_argument(
        "--out", type=Path, default=Path("runs/reproduce"), help="mujoco: folder of the films"
    )


def run(args: argparse.Namespace) -> int:
    """Learn, print, evaluate; exit 1 if any held-out instance is not solved (or, on
    ``mujoco``, if the backends disagree)."""
    check_engine(args.engine, args.workers)
    if args.backend == "mujoco":
        return run_on_physics(args)
    if args.backend != "symbolic":
        raise UsageError(f"--backend {args.backend!r} is unknown; valid: {', '.join(BACKENDS)}")
    results = [] if args.published_only else learn_every_world(args)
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


def learn_every_world(args: argparse.Namespace) -> list[LearningResult]:
    """Learn every registered world and variant with every deictic learner
    (:data:`learner.options.ALGORITHMS`)."""
    jobs = [
        Job(learn_job, (cls.name, variant, algo), f"{cls.name} {variant} {algo}")
        for cls in all_worlds()
        for variant in cls.variants
        for algo in ALGORITHMS
    ]
    return [run.result for run in run_jobs(jobs, args.workers, args.engine, args.address, "learn")]


def run_on_physics(args: argparse.Namespace) -> int:
    """``--backend mujoco``: the reproduction on the robot."""
    from deictic import physics_reproduction as physics
    from scenes.registry import scene_worlds

    noise = noise_on(args)
    if args.instances < 1:
        raise UsageError(f"--instances {args.instances} must be a positive number")
    worlds = tuple(scene_worlds()) if args.worlds is None else tuple(args.worlds.split(","))
    unknown = [world for world in worlds if world not in scene_worlds()]
    if unknown:
        raise UsageError(
            f"--worlds {unknown[0]!r} has no MuJoCo scene; valid: {', '.join(scene_worlds())}"
        )
    settings = physics.Settings(
        worlds,
        args.instances,
        args.seed,
        noise,
        args.out,
        args.workers,
        args.engine,
        args.address,
    )
    document = physics.reproduce(settings)
    if args.json:
        print_json(document)
    else:
        print(physics.format_report(document), end="")
    return 0 if physics.succeeded(document) else 1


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
