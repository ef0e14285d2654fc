"""binary_add on the MuJoCo backend: learning, held-out sums, random actions, digits read.

Usage: ``MUJOCO_GL=egl python -m benchmarks.binary_add_physics [--learn]
[--held-out N] [--random N] [--variants compound,carry] [--seed S]``.

* ``--learn``: learns with ``memory`` and ``reversing`` on both backends for each variant
  and prints whether policy, physical actions and episodes agree, and the wall time.
* ``--held-out N``: runs the policy learned by ``memory`` (learned symbolically; ``--learn``
  shows it is the one learned on physics) for each variant on ``N`` random sums of 5
  and 6 bits (alternately) on physics, every action cross-checked.
* ``--random N``: ``N`` random actions per variant (the world's actions) on random sums
  of 1 to 6 bits, a new sum every 20 actions; counts perception mismatches (the run
  carries on after one with a new sum), the digits and carry marks written and read back,
  and the recogniser's smallest margin per symbol.

Every part prints the wall time per physical action (perception included; median and
90th percentile) and the simulated seconds per written digit.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from learner.executor import execute
from scenes.errors import SceneError
from scenes.physical_env import PhysicalEnv
from scenes.registry import make_stage
from worlds.binary_add import BinaryAdd, BinaryAddConfig
from worlds.env import StepResult, SymbolicEnv

EPISODE_ACTIONS = 20
"""Random actions on one sum before the next."""


class MeasuredEnv(PhysicalEnv):
    """A PhysicalEnv that records the wall time of each action and what it wrote."""

    def __init__(self) -> None:
        super().__init__(make_stage("binary_add"))
        self.seconds: list[float] = []
        self.write_seconds: list[float] = []
        self.written = 0
        """Digits and carry marks written and read back as predicted."""

    def act(self, action: str) -> StepResult:
        """Time one action, skills and perception together; count the symbols written."""
        before: BinaryAddConfig = self.state()
        sim_before = self.counters.sim_seconds
        began = time.perf_counter()
        outcome = super().act(action)
        self.seconds.append(time.perf_counter() - began)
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


def timing(env: MeasuredEnv) -> str:
    """One line of the wall time per action and the simulated time per digit."""
    seconds = sorted(env.seconds)
    if not seconds:
        return "no actions"
    digit = statistics.median(env.write_seconds) if env.write_seconds else float("nan")
    return (
        f"{len(seconds)} actions, wall per action median {statistics.median(seconds):.2f} s, "
        f"p90 {seconds[int(0.9 * len(seconds))]:.2f} s; simulated per written symbol "
        f"median {digit:.2f} s; {env.written} digits and carry marks written and read back; "
        f"smallest margins {env.stage.margins}"
    )


def learn_variant(variant: str) -> None:
    """Learn with memory and reversing on both backends; print the comparison."""
    from learner.learn import learn
    from learner.options import LearnOptions

    for algo in ("memory", "reversing"):
        options = LearnOptions(algo=algo)
        symbolic = learn(BinaryAdd, variant, options)
        env = MeasuredEnv()
        began = time.perf_counter()
        physics = learn(BinaryAdd, variant, options, env=env)
        wall = time.perf_counter() - began
        same = (
            physics.policy.to_json() == symbolic.policy.to_json()
            and physics.physical_actions == symbolic.physical_actions
            and physics.episodes == symbolic.episodes
        )
        print(
            f"learn {variant} {algo}: physics {wall:.0f} s wall, {physics.physical_actions} "
            f"actions, {physics.episodes} episodes; symbolic {symbolic.physical_actions} "
            f"actions, {symbolic.episodes} episodes; same policy, actions and episodes: {same}",
            flush=True,
        )
        print(f"  {timing(env)}", flush=True)
        env.close()


def held_out(variant: str, count: int, rng: np.random.Generator) -> None:
    """Run the memory-learned policy on ``count`` random 5- and 6-bit sums on physics."""
    from learner.learn import learn
    from learner.options import LearnOptions

    policy = learn(BinaryAdd, variant, LearnOptions(algo="memory")).policy
    env = MeasuredEnv()
    solved = 0
    for index in range(count):
        world = BinaryAdd.random(rng, 5 + index % 2, variant)
        run = execute(policy, env, world)
        twin = execute(policy, SymbolicEnv(), world)
        solved += run.solved and run.physical_actions == twin.physical_actions
        print(f"  {world.addend1}+{world.addend2}: solved {run.solved}", flush=True)
    print(f"held-out {variant}: {solved}/{count} solved as on the symbolic backend", flush=True)
    print(f"  {timing(env)}", flush=True)
    env.close()


def random_actions(variant: str, count: int, rng: np.random.Generator) -> None:
    """``count`` random actions on random sums, cross-checked; print the counts."""
    env = MeasuredEnv()
    mismatches, done = [], 0
    while done < count:
        world = BinaryAdd.random(rng, int(rng.integers(1, 7)), variant)
        env.reset(world)
        names = [action.name for action in world.actions]
        for _ in range(min(EPISODE_ACTIONS, count - done)):
            action = names[int(rng.integers(len(names)))]
            done += 1
            try:
                env.act(action)
            except SceneError as error:
                mismatches.append(str(error))
                break
    print(f"random {variant}: {done} actions, {len(mismatches)} mismatches", flush=True)
    for mismatch in mismatches[:5]:
        print(f"  {mismatch}")
    print(f"  {timing(env)}", flush=True)
    env.close()


def main() -> None:
    """Run the parts asked for."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--learn", action="store_true")
    parser.add_argument("--held-out", type=int, default=0)
    parser.add_argument("--random", type=int, default=0)
    parser.add_argument("--variants", default="compound,carry")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    variants = args.variants.split(",")
    if args.learn:
        for variant in variants:
            learn_variant(variant)
    if args.held_out:
        for variant in variants:
            held_out(variant, args.held_out, rng)
    if args.random:
        for variant in variants:
            random_actions(variant, args.random, rng)


if __name__ == "__main__":
    main()
