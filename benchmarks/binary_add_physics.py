"""binary_add on the MuJoCo backend: learning, held-out sums, random actions, digits read.

Usage: ``MUJOCO_GL=egl python -m benchmarks.binary_add_physics [--learn]
[--held-out N] [--held-out-bits LO,HI] [--random N] [--bits LO,HI]
[--episode-actions N] [--lean-left ODDS] [--variants compound,carry]
[--algos memory,reversing] [--seed S] [--noise on|off] [--replay ADDENDS:ACTIONS
[--replays N]]``.

* ``--learn``: learns with ``memory`` and ``reversing`` on both backends for each variant
  and prints whether policy, physical actions and episodes agree, and the wall time.
* ``--held-out N``: runs the policy learned by ``memory`` (learned symbolically; ``--learn``
  shows it is the one learned on physics) on ``N`` random sums of ``--held-out-bits``
  addend bits (5 and 6 unless given; the sizes cycle) on physics, every action
  cross-checked.
* ``--random N``: ``N`` random actions per variant (the world's actions) on random sums
  of ``--bits`` addend bits (1 to 6 unless given), a new sum every 20 actions
  (``--episode-actions``), ``L`` drawn ``--lean-left`` times as often as each other
  action (1 unless given: the hand then seldom gets far enough left on a wide sum for the
  base to move); counts perception mismatches (the run carries on after one with a new
  sum).
* ``--replay 0010,0000:W1,W0,W1C``: one episode (the addends, then the actions from the
  reset) on each variant, ``--replays N`` times, the n-th with sensor noise seeded
  ``seed + 1 + n`` (``--seed 5 --replays 1`` draws the noise of seed 6); prints each
  replay's outcome and how many failed. A random run's episode is found without physics
  by drawing its instances and actions from the ``--seed`` generator as the run does.

The robot's sensors are noisy (:mod:`robot_model.noise`, as in ``deictic learn --backend
mujoco``) unless ``--noise off``. Every part prints the wall time per physical action
(perception included; median and 90th percentile; and of the actions that drove the
base along the board, median and maximum), the simulated seconds per written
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

from benchmarks.physics_runs import (
    TimedEnv,
    base_line,
    held_out,
    learn_on_both,
    random_actions,
    sizes_range,
    wall_line,
)
from scenes.binary_add import MAX_SUM_DIGITS
from scenes.errors import SceneError
from skills.errors import SkillError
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
        self.base_moving: list[float] = []
        """Wall seconds of the actions that drove the base along the board."""

    def act(self, action: str) -> StepResult:
        """Act, then count the new symbols on the board (the cross-check read them)."""
        before: BinaryAddConfig = self.state()
        sim_before = self.counters.sim_seconds
        moves = self.stage.base_moves
        outcome = super().act(action)
        if self.stage.base_moves > moves:
            self.base_moving.append(self.seconds[-1])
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
        f"  {wall_line(env)}; {base_line(env.base_moving)}; simulated per written symbol "
        f"median {digit:.2f} s; "
        f"{env.written} digits and carry marks written and read back; smallest margins "
        f"{ {symbol: round(margin, 3) for symbol, margin in env.stage.margins.items()} }; "
        f"CPU {time.process_time() - env.cpu_began:.0f} s",
        flush=True,
    )


def replay(variant: str, episode: str, seeds: range, noisy: bool) -> None:
    """Replay one episode (``ADDENDS:ACTIONS``) with the sensor noise of each seed (ideal
    sensors unless ``noisy``)."""
    addends, actions = episode.split(":")
    failed = 0
    for seed in seeds:
        env = WritingEnv(np.random.default_rng(seed) if noisy else None)
        env.reset(BinaryAdd(*addends.split(","), variant))
        try:
            for action in actions.split(","):
                env.act(action)
            outcome = f"done, {env.state()}"
        except (SceneError, SkillError) as error:
            failed += 1
            outcome = f"{type(error).__name__}: {error}"
        print(
            f"  replay {variant} noise seed {seed}: {outcome}; CPU "
            f"{time.process_time() - env.cpu_began:.1f} s",
            flush=True,
        )
        env.close()
    print(f"replay {variant} {episode}: {failed} of {len(seeds)} failed")


def bits_range(text: str) -> tuple[int, int]:
    """Parse ``LO,HI`` addend bits (sums of up to ``MAX_SUM_DIGITS`` digits)."""
    return sizes_range(text, 1, MAX_SUM_DIGITS - 1)


def main() -> None:
    """Run the parts asked for."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--held-out-bits", type=bits_range, default=(5, 6))
    parser.add_argument("--random", type=int, default=0)
    parser.add_argument("--bits", type=bits_range, default=(1, 6))
    parser.add_argument("--variants", default="compound,carry")
    parser.add_argument("--algos", default="memory,reversing", help="learners of --learn")
    parser.add_argument("--episode-actions", type=int, default=20, help="of --random")
    parser.add_argument("--lean-left", type=float, default=1.0, help="odds of L in --random")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--noise", choices=("on", "off"), default="on")
    parser.add_argument("--replay", default="", help="ADDENDS:ACTIONS, e.g. 10,00:W1,W0C")
    parser.add_argument("--replays", type=int, default=1, help="noise seeds of --replay")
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
            low, high = args.held_out_bits
            sizes = [low + index % (high - low + 1) for index in range(args.held_out)]
            held_out(BinaryAdd, variant, sizes, rng, make, report)
    if args.random:
        for variant in variants:
            random_actions(
                BinaryAdd,
                variant,
                args.random,
                args.bits,
                rng,
                make,
                report,
                args.episode_actions,
                weights=None if args.lean_left == 1.0 else {"L": args.lean_left},
            )
    if args.replay:
        seeds = range(args.seed + 1, args.seed + 1 + args.replays)
        for variant in variants:
            replay(variant, args.replay, seeds, args.noise == "on")
    print(f"total wall {time.perf_counter() - began:.0f} s")


if __name__ == "__main__":
    main()
