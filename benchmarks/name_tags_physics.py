"""name_tags on the MuJoCo backend: learning, held-out rows, random actions.

Usage: ``MUJOCO_GL=egl python -m benchmarks.name_tags_physics [--learn] [--held-out N]
[--random N] [--seed S]``.

* ``--learn``: learns with ``memory`` and ``reversing`` on both backends and prints
  whether policy, physical actions and episodes agree, and the wall time.
* ``--held-out N``: runs the policy learned by ``memory`` on ``N`` random rows of 5 to 7
  tags on physics, every action cross-checked.
* ``--random N``: ``N`` random actions on random rows of 2 to 7 tags, a new row every 20
  actions; counts perception mismatches (the run carries on with a new row).

Every part prints the wall time per physical action (perception included).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from benchmarks.physics_runs import TimedEnv, held_out, learn_on_both, random_actions, wall_line
from worlds.name_tags import NameTags


def make() -> TimedEnv:
    """A timed env on a new name-tags stage."""
    return TimedEnv("name_tags")


def report(env: TimedEnv) -> None:
    """Print the wall times."""
    print(f"  {wall_line(env)}", flush=True)


def main() -> None:
    """Run the parts asked for."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--random", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    began = time.perf_counter()
    if args.learn:
        learn_on_both(NameTags, None, make, report)
    if args.held_out:
        sizes = [5 + index % 3 for index in range(args.held_out)]
        held_out(NameTags, None, sizes, rng, make, report)
    if args.random:
        random_actions(NameTags, None, args.random, (2, 7), rng, make, report)
    print(f"total wall {time.perf_counter() - began:.0f} s")


if __name__ == "__main__":
    main()
