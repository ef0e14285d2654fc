"""``deictic bench``: speed of the robot's skills against raw physics."""

from __future__ import annotations

import argparse

from deictic.backends import use_offscreen_gl
from deictic.inputs import print_json
from learner.errors import UsageError

NAME = "bench"
HELP = "benchmark the base and arm skills: simulated and wall seconds, overhead over raw mj_step"

SUITES = ("skills",)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """``skills [--repeats N] [--json]``."""
    parser.add_argument("suite", metavar="SUITE", help=f"what to benchmark: {', '.join(SUITES)}")
    parser.add_argument("--repeats", type=int, default=5, help="runs per skill (median taken)")
    parser.add_argument("--json", action="store_true", help="print a JSON list")


def run(args: argparse.Namespace) -> int:
    """Run the benchmark and print one row per skill."""
    if args.suite not in SUITES:
        raise UsageError(f"unknown benchmark {args.suite!r}; valid: {', '.join(SUITES)}")
    use_offscreen_gl()
    from scenes.arm_bench import bench_arm_skills
    from scenes.skill_bench import bench_skills

    rows = bench_skills(args.repeats) + bench_arm_skills(args.repeats)
    if args.json:
        print_json(rows)
        return 0
    print("| skill | sim seconds | wall seconds | overhead |")
    print("| --- | --- | --- | --- |")
    for row in rows:
        print(
            f"| {row['skill']} | {row['sim_seconds']:.2f} | {row['wall_seconds']:.3f} | "
            f"{row['overhead']:.2f} |"
        )
    return 0
