"""Run every published policy on the seed's full held-out test sets.

Usage: ``python -m benchmarks.reference_policies [--seed S]``. Prints a markdown table
(solved, mean and max physical actions, optimality ratio, wall seconds and instances
per second of the symbolic executor).
"""

from __future__ import annotations

import argparse

from deictic.commands.reproduce import format_rows, published_policy_rows


def main() -> None:
    """Evaluate and print."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rows = published_policy_rows(full=True, seed=args.seed)
    print(format_rows(rows), end="")
    print()
    print("| world | variant | test set | wall seconds | instances per second |")
    print("| --- | --- | --- | --- | --- |")
    for row in rows:
        rate = row["instances"] / row["wall_seconds"] if row["wall_seconds"] else float("inf")
        print(
            f"| {row['world']} | {row['variant']} | {row['test_set']} | "
            f"{row['wall_seconds']:.2f} | {rate:,.0f} |"
        )


if __name__ == "__main__":
    main()
