"""``deictic imitate``: learn a descriptor and a policy from demonstrated runs (7.3.2).

Writes ``DIR/policy.json`` (the policy with its learned descriptor; ``deictic evaluate
WORLD --policy DIR/policy.json`` runs it), ``DIR/policy.md`` (the learned table) and
``DIR/stats.json``. The demonstrations come from ``--from FILE.jsonl`` (made by
``python -m benchmarks.make_demos``) or, without it, from the published policy on
random small instances drawn with ``--seed``.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from deictic.inputs import add_world_argument, parse_range, world_class
from learner.demonstrations import demo_sizes, make_demonstrations, read_demonstrations
from learner.errors import UsageError
from learner.imitate import imitate
from learner.policy import write_atomically
from learner.reference import reference_policy

NAME = "imitate"
HELP = "learn the descriptor features and the policy from N demonstrated runs"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``WORLD --demos N --out DIR [--from FILE.jsonl | --size A:B --seed S]``."""
    add_world_argument(parser)
    parser.add_argument("--demos", type=int, required=True, metavar="N", help="runs to watch")
    parser.add_argument("--out", required=True, metavar="DIR", help="directory for the outputs")
    parser.add_argument(
        "--from", dest="source", metavar="FILE.jsonl", help="demonstrations, one JSON a line"
    )
    parser.add_argument("--size", metavar="A:B", help="instance sizes of made demonstrations")
    parser.add_argument("--seed", type=int, default=0, help="random seed (default 0)")


def run(args: argparse.Namespace) -> int:
    """Read or make the demonstrations, learn, write the three files."""
    cls = world_class(args)
    if args.demos < 1:
        raise UsageError(f"--demos {args.demos} must be a positive number of runs")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {str(out)!r} exists and is not a directory")
    if args.source is not None:
        demos = read_demonstrations(Path(args.source), cls, args.variant, args.demos)
    else:
        sizes = parse_range(args.size, "--size") if args.size else demo_sizes(cls)
        policy = reference_policy(cls.training_examples(args.variant)[0])
        rng = np.random.default_rng(args.seed)
        demos = list(make_demonstrations(policy, cls, args.demos, sizes, rng, args.variant))
    result = imitate(demos)
    example = result.descriptor.wrap(demos[0].instance)
    write_atomically(out / "policy.json", json.dumps(result.policy_document(), indent=2) + "\n")
    write_atomically(out / "policy.md", result.policy.format_table(example))  # type: ignore[arg-type]
    write_atomically(out / "stats.json", json.dumps(result.stats(), indent=2) + "\n")
    print(
        f"{cls.name}/{result.policy.variant} imitation: {result.demonstrations} demonstrations, "
        f"{result.steps} steps, {len(result.descriptor.features)} features "
        f"({', '.join(result.descriptor.features)}), {len(result.descriptor.rows)} descriptors, "
        f"{result.seconds:.2f} s; wrote {out}/"
    )
    return 0
