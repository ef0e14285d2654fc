"""Fewest demonstrations for a universal imitated policy (issue 16, part 2; seed 7.3.2).

Run: ``python -m benchmarks.imitation [--full] [--out benchmarks/results/imitation.md]``.

For each world with percepts (two_rooms, blocks, green_box, hanoi, binary_add carry,
keyed_rooms)
it makes a stream of demonstrations (the published policy on random small instances,
:data:`learner.demonstrations.DEMO_SIZES`), learns from the first N of them for
N = 1, 2, 4, ..., 256 (:func:`learner.imitate.imitate`: descriptor features and
policy, from the percepts grammar only), and runs each policy on the world's held-out
sets (:mod:`learner.held_out_sets`; ``--full`` for the seed's sizes). It reports the
fewest N whose policy solves every held-out instance, the steps watched, the learning
time, and the learned descriptor beside the seed's hand-written one.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from learner.demonstrations import demo_sizes, make_demonstrations
from learner.evaluate import evaluate
from learner.held_out_sets import held_out
from learner.imitate import ImitationResult, imitate
from learner.policy import write_atomically
from learner.reference import reference_policy
from worlds.registry import world_variant

WORLDS = (
    ("two_rooms", None),
    ("blocks", None),
    ("green_box", None),
    ("hanoi", None),
    ("binary_add", "carry"),
    ("keyed_rooms", None),
)
COUNTS = (1, 2, 4, 8, 16, 32, 64, 128, 256)


def fewest(name: str, variant: str | None, full: bool, seed: int) -> tuple[ImitationResult, int]:
    """Return the first universal imitation result of ``name`` and the instances checked.

    Raises:
        RuntimeError: If no count of :data:`COUNTS` gives a universal policy.
    """
    cls = world_variant(name, variant)
    policy = reference_policy(cls.training_examples(variant)[0])
    rng = np.random.default_rng(seed)
    demos = list(make_demonstrations(policy, cls, COUNTS[-1], demo_sizes(cls), rng, variant))
    parts = held_out(cls, cls.check_variant(variant), full=full, seed=seed)
    tests = [instance for part in parts for instance in part.instances]
    for count in COUNTS:
        result = imitate(demos[:count])
        wrapped = [result.descriptor.wrap(instance) for instance in tests]
        report = evaluate(result.policy, wrapped)  # type: ignore[arg-type]
        print(f"  {name}: {count} demonstrations -> {report.solved}/{report.instances}")
        if report.solved == report.instances:
            return result, len(tests)
    raise RuntimeError(f"{name}: no policy from up to {COUNTS[-1]} demonstrations is universal")


def main(argv: list[str] | None = None) -> None:
    """Print (and with ``--out`` write) the table of fewest demonstrations."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true", help="the seed's held-out sizes")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", help="write the markdown table here")
    args = parser.parse_args(argv)
    lines = [
        "| world | fewest demos | steps | learning s | held-out instances | learned features "
        "| learned descriptors | seed's features | seed's descriptors |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for name, variant in WORLDS:
        result, tests = fewest(name, variant, args.full, args.seed)
        seed_table = world_variant(name, variant).training_examples(variant)[0].descriptor_table
        label = name if variant is None else f"{name} ({variant})"
        lines.append(
            f"| {label} | {result.demonstrations} | {result.steps} | {result.seconds:.3f} | "
            f"{tests} | {'; '.join(result.descriptor.features)} | "
            f"{len(result.descriptor.rows)} | {', '.join(seed_table.features)} | "
            f"{len(seed_table)} |"
        )
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        write_atomically(Path(args.out), text)


if __name__ == "__main__":
    main()
