"""``deictic evaluate``: run a policy on held-out instances.

``--backend mujoco`` runs it on the robot (each action by its skills, each descriptor
perceived, checked against the symbolic model), with sensor noise seeded by ``--seed``
(``--noise off``: ideal sensors); the report then adds the simulated seconds, the
wall-clock seconds and the wall-clock seconds per physical action.
"""

from __future__ import annotations

import argparse
import inspect
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from deictic.backends import BACKENDS, make_env
from deictic.inputs import (
    add_noise_argument,
    add_world_argument,
    load_policy,
    noise_on,
    parse_range,
    print_json,
    world_class,
)
from deictic.interrupt_options import add_interrupt_arguments, interrupting_env
from deictic.jobs import evaluate_stopping, merge_reports, noise_generator
from learner.errors import UsageError
from learner.evaluate import random_instances, read_instances
from learner.imitate import read_learned_descriptor

NAME = "evaluate"
HELP = "run a policy (the published one, or a learned policy file) on held-out instances"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD --policy reference|PATH (--random N --size A:B --seed S | --instances F)``."""
    add_world_argument(parser)
    parser.add_argument("--policy", required=True, metavar="reference|PATH")
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--random", type=int, metavar="N", help="N random instances")
    source.add_argument("--instances", metavar="FILE.jsonl", help="instances, one JSON a line")
    parser.add_argument("--size", metavar="A:B", help="bounds of the size parameter (--random)")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    parser.add_argument("--colours", type=int, help="box colours for green_box (default 5)")
    parser.add_argument("--backend", default="symbolic", help=f"one of {', '.join(BACKENDS)}")
    add_noise_argument(parser)
    parser.add_argument("--json", action="store_true", help="print a JSON object")
    add_interrupt_arguments(parser)


def run(args: argparse.Namespace) -> int:
    """Evaluate and print the report."""
    cls = world_class(args)
    noise = noise_generator(noise_on(args), args.seed, f"evaluate {cls.name}")
    options: dict[str, Any] = {}
    if args.colours is not None:
        if "colours" not in inspect.signature(cls.random).parameters:
            raise UsageError(f"--colours does not apply to {cls.name}")
        options["colours"] = args.colours
    if args.instances is not None:
        instances = read_instances(Path(args.instances), cls, args.variant)
        total = len(instances)
    else:
        low, high = cls.size_limits
        sizes = parse_range(args.size, "--size") if args.size else (low, high)
        if sizes[0] < low or sizes[1] > high:
            raise UsageError(
                f"--size {sizes[0]}:{sizes[1]} is out of range for {cls.name}; "
                f"valid: {low} to {high} {cls.size_name}"
            )
        rng = np.random.default_rng(args.seed)
        instances = random_instances(cls, args.random, sizes, rng, args.variant, **options)
        total = args.random
    first = cls.training_examples(args.variant)[0]
    learned = None if args.policy == "reference" else read_learned_descriptor(args.policy, cls.name)
    if learned is not None:  # a policy learned by imitation carries its descriptor
        first, instances = learned.wrap(first), [learned.wrap(i) for i in instances]
    policy = load_policy(args.policy, first)
    env = make_env(args.backend, cls.name, noise)
    started = time.perf_counter()
    try:
        interrupting = interrupting_env(args, policy, first, env)
        runner = env if interrupting is None else interrupting
        with tqdm(total=total, desc=f"evaluate {cls.name}", file=sys.stderr, leave=False) as bar:
            reports = []
            for instance in instances:
                reports.append(evaluate_stopping(policy, instance, runner))
                bar.update(1)
        report = merge_reports(reports)
    finally:
        if args.backend != "symbolic":
            env.close()  # the scene's renderers
    document = report.to_json()
    if interrupting is not None:
        document.update(interrupting.finish().to_json())
    if args.backend != "symbolic":
        wall = time.perf_counter() - started
        document |= {
            "sim_seconds": env.counters.sim_seconds,
            "wall_seconds": wall,
            "wall_per_action": wall / max(env.counters.physical_actions, 1),
        }
    if args.json:
        print_json(document)
    else:
        ratio = "n/a" if report.optimal_ratio is None else f"{report.optimal_ratio:.3f}"
        print(
            f"{cls.name}: solved {report.solved}/{report.instances}, "
            f"mean actions {report.mean_actions:.1f}, max {report.max_actions}, "
            f"optimal ratio {ratio}"
        )
        if interrupting is not None:
            print(
                f"  {document['interruptions']} interruptions, "
                f"{document['extra_actions']} extra actions"
            )
        if "wall_seconds" in document:
            print(
                f"  {args.backend}: {document['sim_seconds']:.1f} s simulated, "
                f"{document['wall_seconds']:.1f} s wall, "
                f"{document['wall_per_action']:.3f} s wall per physical action"
            )
        for failure in report.failures:
            print(f"  failed: {failure['reason']}: {failure['instance']}")
    return 0 if report.solved == report.instances else 1
