"""binary_add on the MuJoCo backend: learning, held-out sums, random actions, digits read.

Usage: ``MUJOCO_GL=egl python -m benchmarks.binary_add_physics [--learn]
[--held-out N] [--random N] [--variants compound,carry] [--algos memory,reversing]
[--seed S] [--noise on|off]``.

* ``--learn``: learns with ``memory`` and ``reversing`` on both backends for each variant
  and prints whether policy, physical actions and episodes agree, and the wall time.
* ``--held-out N``: runs the policy learned by ``memory`` (learned symbolically; ``--learn``
  shows it is the one learned on physics) on ``N`` random sums of 5 and 6 bits
  (alternately) on physics, every action cross-checked.
* ``--random N``: ``N`` random actions per variant (the world's actions) on random sums
  of 1 to 6 bits, a new sum every 20 actions; counts perception mismatches (the run
  carries on after one with a new sum).

The robot's sensors are noisy (:mod:`robot_model.noise`, as in ``deictic learn --backend
mujoco``) unless ``--noise off``. Every part prints the wall time per physical action
(perception included; median and 90th percentile), the simulated seconds per written
digit or carry mark, how many were written and read back as predicted, the recogniser's
smallest margin per symbol, and the CPU seconds of the process since the part's env was
made.
"""

from __future__ import annotations

import argparse
import functools
import statistics
import time

import numpy as np

from benchmarks.physics_runs import TimedEnv, held_out, learn_on_both, random_actions, wall_line
from worlds.binary_add import BinaryAdd, BinaryAddConfig
from worlds.env import StepResult


class WritingEnv(TimedEnv):
    """A timed PhysicalEnv that also counts the digits and carry marks written."""

    def __init__(self, noise: np.random.Generator | None = None) -> None:
        super().__init__("binary_add", noise)
        self.cpu_began = time.process_time()
        """Process CPU seconds when the env was made."""
        self.write_seconds: list[float] = []
        self.written = 0
        """Digits and carry marks written and read back as predicted."""

    def act(self, action: str) -> StepResult:
        """Act, then count the new symbols on the board (the cross-check read them)."""
        before: BinaryAddConfig = self.state()
        sim_before = self.counters.sim_seconds
        outcome = super().act(action)
        after: BinaryAddConfig = self.state()
        pairs = zip(after.result, before.result, strict=True)
        new = sum(digit is not None and digit != old for digit, old in pairs)
        new += sum(
            mark and not old for mark, old in zip(after.carries, before.carries, strict=True)
        )
        self.written += new
        if new:
            self.write_seconds.append((self.counters.sim_seconds - sim_before) / new)
        return outcome


def report(env: WritingEnv) -> None:
    """Print the wall times and the symbols written and read."""
    digit = statistics.median(env.write_seconds) if env.write_seconds else float("nan")
    print(
        f"  {wall_line(env)}; simulated per written symbol median {digit:.2f} s; "
        f"{env.written} digits and carry marks written and read back; smallest margins "
        f"{ {symbol: round(margin, 3) for symbol, margin in env.stage.margins.items()} }; "
        f"CPU {time.process_time() - env.cpu_began:.0f} s",
        flush=True,
    )


def main() -> None:
    """Run the parts asked for."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--random", type=int, default=0)
    parser.add_argument("--variants", default="compound,carry")
    parser.add_argument("--algos", default="memory,reversing", help="learners of --learn")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    noise = np.random.default_rng(args.seed + 1) if args.noise == "on" else None
    make = functools.partial(WritingEnv, noise)
    variants = args.variants.split(",")
    began = time.perf_counter()
    if args.learn:
        for variant in variants:
            learn_on_both(BinaryAdd, variant, make, report, tuple(args.algos.split(",")))
    if args.held_out:
        for variant in variants:
            sizes = [5 + index % 2 for index in range(args.held_out)]
            held_out(BinaryAdd, variant, sizes, rng, make, report)
    if args.random:
        for variant in variants:
            random_actions(BinaryAdd, variant, args.random, (1, 6), rng, make, report)
    print(f"total wall {time.perf_counter() - began:.0f} s")


if __name__ == "__main__":
    main()
