"""Learning cost of every world and algorithm beside the seed's Tables 6.1, 6.2, 6.5.

Run: ``python -m benchmarks.learning_cost [--algos basic,memory,reversing,fast]
[--worlds name_tags,hanoi] [--check] [--summary]``.

For each world (each variant) and algorithm it prints our physical actions, episodes
and metric minutes (1 s an action, 10 s an episode), the wall time, the number of
tied minimum-cost policies, the seed's figures, the ratio ours/seed of the metric,
and a lower bound: the chosen policy's own execution on the training examples plus
one episode per example (no learner can spend less than performing the task once).
``--check`` also runs the chosen policy and the published one on the held-out test
set and says whether they behave the same (same world actions on every instance).

``--summary`` prints one row per task instead: the seed's best minutes (Table 6.5),
our best algorithm with its default options (the cheapest of ``--algos``; ``fast``
with its default ``--anytime calibrated``), its ratio to the seed's best and to the
floor (the lower bound above), and whether its policy solved the whole held-out
set; then ``fast --anytime off`` (the exact search of its level) and ``fast
--anytime replay`` beside it, with the same checks (the held-out sets only judge,
they never choose an algorithm), and whether ``fast`` (default) chose the same
policy as ``reversing`` and as ``fast --anytime off``.

The seed's figures are typed in from the dissertation and labelled as the seed's;
they never enter our columns.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass

from learner.behaviour import same_behaviour
from learner.evaluate import evaluate
from learner.executor import execute
from learner.extend import Entries
from learner.held_out_sets import held_out
from learner.learn import LearningResult, learn
from learner.metric import metric_minutes
from learner.options import ALGORITHMS, LearnOptions
from learner.reference import reference_path, reference_policy
from worlds.env import SymbolicEnv
from worlds.registry import all_worlds


@dataclass(frozen=True)
class SeedFigures:
    """One row of the seed's tables for one algorithm (``None``: not reported)."""

    actions: int | None
    episodes: int | None
    minutes: float


#: The seed's learning costs: Table 6.1 (actions), 6.2 (episodes), 6.5 (minutes),
#: and section 1.1.6 for two_rooms.
#: Keyed rooms' basic row is Table 5.27 (its minutes are Table 6.5's); binary carry's
#: basic episodes are Table 5.23's 364, since Table 6.2 repeats the action count there
#: (its memory entry, 535, repeats it too: Table 6.3's 25.4 minutes imply about 99).
#: The seed gives only minutes for reversing.
EXTRA: dict = {}

SEED: dict[tuple[str, str], dict[str, SeedFigures]] = {
    # Section 1.1.6: "a total of 1015 actions, taking about 17 minutes at 1 second
    # per action" (episodes not given, so its minutes count actions only).
    ("two_rooms", "default"): {"basic": SeedFigures(1015, None, 17)},
    ("name_tags", "default"): {
        "basic": SeedFigures(12474, 2094, 557),
        "memory": SeedFigures(341, 37, 11.9),
        "reversing": SeedFigures(None, None, 6.2),
    },
    ("blocks", "default"): {
        "basic": SeedFigures(22583, 9777, 2006),
        "memory": SeedFigures(1068, 444, 91.8),
        "reversing": SeedFigures(None, None, 25.7),
    },
    ("green_box", "default"): {
        "basic": SeedFigures(14939, 3004, 220),
        "memory": SeedFigures(980, 127, 19.2),
        "reversing": SeedFigures(None, None, 10.7),
    },
    ("binary_add", "compound"): {
        "basic": SeedFigures(1222, 324, 74.4),
        "memory": SeedFigures(298, 70, 16.6),
        "reversing": SeedFigures(None, None, 7.7),
    },
    ("binary_add", "carry"): {
        "basic": SeedFigures(1727, 364, 89.5),
        "memory": SeedFigures(535, 535, 25.4),
        "reversing": SeedFigures(None, None, 11.5),
    },
    ("keyed_rooms", "default"): {
        "basic": SeedFigures(74945, 3698, 1865),
        "memory": SeedFigures(6973, 334, 191),
        "reversing": SeedFigures(None, None, 125),
    },
    ("hanoi", "default"): {
        "basic": SeedFigures(256, 58, 13.9),
        "memory": SeedFigures(136, 14, 4.6),
        "reversing": SeedFigures(None, None, 3.5),
    },
    ("inspect", "default"): {
        "basic": SeedFigures(6416, 2255, 483),
        "memory": SeedFigures(84, 16, 4.1),
        "reversing": SeedFigures(None, None, 2.1),
    },
}


def lower_bound_minutes(result: LearningResult, world: type) -> float:
    """The chosen policy's execution on the training examples, one episode each."""
    examples = world.training_examples(result.variant)
    actions = sum(execute(result.policy, SymbolicEnv(), e).physical_actions for e in examples)
    return metric_minutes(actions, len(examples))


def matches_published(result: LearningResult, world: type) -> str:
    """``same``, ``better``/``worse``/``fails`` (held-out test set) or ``n/a``."""
    if not reference_path(world, result.variant).exists():
        return "n/a"
    reference = reference_policy(world.training_examples(result.variant)[0])
    instances = [i for part in held_out(world, result.variant) for i in part.instances]
    if same_behaviour(result.policy, reference, instances):
        return "same"
    ours, theirs = evaluate(result.policy, instances), evaluate(reference, instances)
    if ours.solved < ours.instances:
        return f"fails {ours.instances - ours.solved}/{ours.instances}"
    verdict = "cheaper" if ours.mean_actions < theirs.mean_actions else "worse"
    if ours.mean_actions == theirs.mean_actions:
        verdict = "other actions, equal cost"
    return f"{verdict} ({ours.mean_actions:.1f} vs {theirs.mean_actions:.1f} actions)"


def held_out_verdict(result: LearningResult, world: type) -> str:
    """``solved/instances`` of the chosen policy on the whole held-out set."""
    instances = [i for part in held_out(world, result.variant) for i in part.instances]
    report = evaluate(result.policy, instances)
    return f"{report.solved}/{report.instances}"


def summary(worlds: list[type], algos: list[str]) -> None:
    """Print our best against the seed's best and the floor, one row per task."""
    print(
        "| task | seed best min | our best | min | / seed | floor min | / floor | held-out | "
        "fast --anytime off min | / seed | held-out | --anytime replay min | / seed | "
        "held-out | fast = reversing | fast = off |"
    )
    print("|" + " --- |" * 16)
    at_most = {1.0: 0, 0.5: 0}
    universal = True
    for world in worlds:
        for variant in world.variants:
            seed = min(f.minutes for f in SEED[(world.name, variant)].values())
            runs = [learn(world, variant, LearnOptions(algo=algo)) for algo in algos]
            best = min(runs, key=lambda r: r.metric_minutes)
            modes = [
                learn(world, variant, LearnOptions(algo="fast", anytime=mode))
                for mode in ("off", "replay")
            ]
            floor = lower_bound_minutes(best, world)
            verdict = held_out_verdict(best, world)
            solved, total = verdict.split("/")
            universal = universal and solved == total
            for limit in at_most:
                at_most[limit] += best.metric_minutes <= limit * seed
            cells = [
                f"{world.name}/{variant}",
                f"{seed:g}",
                best.algo,
                f"{best.metric_minutes:.2f}",
                f"{best.metric_minutes / seed:.2f}",
                f"{floor:.2f}",
                f"{best.metric_minutes / floor:.2f}",
                verdict,
            ]
            for mode in modes:
                cells += [
                    f"{mode.metric_minutes:.2f}",
                    f"{mode.metric_minutes / seed:.2f}",
                    held_out_verdict(mode, world),
                ]
            cells += [_same_policy(runs, "reversing"), _same_policy([*runs, modes[0]], "off")]
            print("| " + " | ".join(cells) + " |", flush=True)
    rows = sum(len(w.variants) for w in worlds)
    print(
        f"\nour best at most 1.0 x the seed's best on {at_most[1.0]}/{rows} tasks, at most "
        f"0.5 x on {at_most[0.5]}/{rows}; every best policy solved its held-out set: {universal}"
    )


def _same_policy(runs: list[LearningResult], other: str) -> str:
    """Whether ``fast`` (default options) chose the very policy that ``other`` chose:
    an algorithm, or ``"off"`` for ``fast --anytime off`` (``n/a`` if not both ran)."""
    chosen: dict[str, Entries] = {}
    for r in runs:
        key = "off" if r.algo == "fast" and r.options.anytime == "off" else r.algo
        chosen.setdefault(key, r.policy.entries)
    if "fast" not in chosen or other not in chosen:
        return "n/a"
    return "yes" if chosen["fast"] == chosen[other] else "no"


def main() -> int:
    """Learn, print the table; exit 0."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--algos", default=",".join(ALGORITHMS))
    parser.add_argument("--worlds", help="comma-separated world names (default: all)")
    parser.add_argument("--check", action="store_true", help="compare with the published policy")
    parser.add_argument("--summary", action="store_true", help="our best against the seed's")
    args = parser.parse_args()
    algos = args.algos.split(",")
    chosen = set(args.worlds.split(",")) if args.worlds else None
    if args.summary:
        summary([w for w in all_worlds() if chosen is None or w.name in chosen], algos)
        return 0
    header = (
        "| world | algo | ours actions | ours episodes | ours min | wall s | tied | "
        "seed actions | seed episodes | seed min | ours/seed | lower bound min |"
    )
    if args.check:
        header += " vs published |"
    print(header)
    print("|" + " --- |" * (header.count("|") - 1))
    for world in all_worlds():
        if chosen is not None and world.name not in chosen:
            continue
        for variant in world.variants:
            for algo in algos:
                result = learn(world, variant, LearnOptions(algo=algo, **EXTRA))
                seed = SEED.get((world.name, variant), {}).get(algo)
                cells = [
                    f"{world.name}/{variant}",
                    algo,
                    str(result.physical_actions),
                    str(result.episodes),
                    f"{result.metric_minutes:.1f}",
                    f"{result.wall_seconds:.2f}",
                    str(len(result.tied)),
                    _figure(seed.actions if seed else None),
                    _figure(seed.episodes if seed else None),
                    _figure(seed.minutes if seed else None),
                    f"{result.metric_minutes / seed.minutes:.2f}" if seed else "n/a",
                    f"{lower_bound_minutes(result, world):.1f}",
                ]
                if args.check:
                    cells.append(matches_published(result, world))
                print("| " + " | ".join(cells) + " |", flush=True)
    return 0


def _figure(value: float | None) -> str:
    return "-" if value is None else f"{value:g}"


if __name__ == "__main__":
    sys.exit(main())
