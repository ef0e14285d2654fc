"""name_tags on the MuJoCo backend: learning, held-out rows, random actions.

Usage: ``MUJOCO_GL=egl python -m benchmarks.name_tags_physics [--learn] [--held-out N]
[--held-out-sizes LO,HI] [--random N] [--sizes LO,HI] [--episode-actions N] [--seed S]
[--noise on|off]``.

* ``--learn``: learns with ``memory`` and ``reversing`` on both backends and prints
  whether policy, physical actions and episodes agree, and the wall time.
* ``--held-out N``: runs the policy learned by ``memory`` on ``N`` random rows of
  ``--held-out-sizes`` tags (5 to 7 unless given; the sizes cycle) on physics, every action
  cross-checked.
* ``--random N``: ``N`` random actions on random rows of ``--sizes`` tags (2 to 7 unless
  given), a new row every 20 actions (``--episode-actions``); counts perception
  mismatches (the run carries on with a new row).

Every part also prints the wall time of the actions that drove the base (median, max).

The robot's sensors are noisy (:mod:`robot_model.noise`, as in ``deictic learn --backend
mujoco``) unless ``--noise off``. Every part prints the wall time per physical action
(perception included) and the CPU seconds of the process since the part's env was made.
"""

from __future__ import annotations

import argparse
import functools
import time

import numpy as np

from benchmarks.physics_runs import (
    TimedEnv,
    base_line,
    held_out,
    learn_on_both,
    random_actions,
    sizes_range,
    wall_line,
)
from scenes.name_tags_stage import MAX_TAGS
from worlds.env import StepResult
from worlds.name_tags import NameTags


class CpuTimedEnv(TimedEnv):
    """A timed env on a new name-tags stage that notes the process CPU time it was made at."""

    def __init__(self, noise: np.random.Generator | None = None) -> None:
        super().__init__("name_tags", noise)
        self.cpu_began = time.process_time()
        """Process CPU seconds when the env was made."""
        self.base_moving: list[float] = []
        """Wall seconds of the actions that drove the base to another station (``R``, ``L``)."""

    def act(self, action: str) -> StepResult:
        """Time the action; note it among the base's drives if it was one."""
        outcome = super().act(action)
        if action in ("R", "L") and outcome.changed:
            self.base_moving.append(self.seconds[-1])
        return outcome


def report(env: CpuTimedEnv) -> None:
    """Print the wall times and the CPU seconds since the env was made."""
    print(
        f"  {wall_line(env)}; {base_line(env.base_moving)}; "
        f"CPU {time.process_time() - env.cpu_began:.0f} s",
        flush=True,
    )


def tags_range(text: str) -> tuple[int, int]:
    """Parse ``LO,HI`` numbers of tags (rows of up to ``MAX_TAGS``)."""
    return sizes_range(text, 2, MAX_TAGS)


def main() -> None:
    """Run the parts asked for."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--held-out-sizes", type=tags_range, default=(5, 7))
    parser.add_argument("--random", type=int, default=0)
    parser.add_argument("--sizes", type=tags_range, default=(2, 7))
    parser.add_argument("--episode-actions", type=int, default=20, help="of --random")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    noise = np.random.default_rng(args.seed + 1) if args.noise == "on" else None
    make = functools.partial(CpuTimedEnv, noise)
    began = time.perf_counter()
    if args.learn:
        learn_on_both(NameTags, None, make, report)
    if args.held_out:
        low, high = args.held_out_sizes
        sizes = [low + index % (high - low + 1) for index in range(args.held_out)]
        held_out(NameTags, None, sizes, rng, make, report)
    if args.random:
        random_actions(
            NameTags, None, args.random, args.sizes, rng, make, report, args.episode_actions
        )
    print(f"total wall {time.perf_counter() - began:.0f} s")


if __name__ == "__main__":
    main()
