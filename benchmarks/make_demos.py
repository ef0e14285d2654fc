"""Make demonstration JSONL for ``deictic imitate --from`` (issue 16, part 2; seed 7.3.2).

Run: ``python -m benchmarks.make_demos WORLD --count N --out FILE.jsonl [--variant V]
[--size A:B] [--seed S]``.

Each line is one run of the seed's published policy on a random small instance
(default sizes: :data:`learner.demonstrations.DEMO_SIZES`): the instance, and per
step the configuration watched and the action taken (:mod:`learner.demonstrations`).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from deictic.inputs import parse_range
from learner.demonstrations import demo_sizes, make_demonstrations, write_demonstrations
from learner.reference import reference_policy
from worlds.registry import world_variant


def main(argv: list[str] | None = None) -> None:
    """Write ``--count`` demonstrations of ``WORLD`` to ``--out``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world")
    parser.add_argument("--variant")
    parser.add_argument("--count", type=int, required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", help="A:B, the instance sizes")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    cls = world_variant(args.world, args.variant)
    sizes = parse_range(args.size, "--size") if args.size else demo_sizes(cls)
    policy = reference_policy(cls.training_examples(args.variant)[0])
    rng = np.random.default_rng(args.seed)
    demos = list(make_demonstrations(policy, cls, args.count, sizes, rng, args.variant))
    write_demonstrations(Path(args.out), demos)
    steps = sum(len(d.actions) for d in demos)
    print(f"wrote {len(demos)} demonstrations ({steps} steps) of {cls.name} to {args.out}")


if __name__ == "__main__":
    main()
